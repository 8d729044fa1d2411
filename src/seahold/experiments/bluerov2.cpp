#include "seahold/experiments/bluerov2.hpp"

#include <fmt/format.h>

#include "seahold/core/error.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/io/scenario.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/sim/run.hpp"

namespace seahold::experiments {

namespace {

constexpr double kFractions[] = {0.25, 0.5, 0.75, 0.9, 1.1};
const char* const kAxes[] = {"surge", "sway", "heave"};

sim::Outcome run(const std::string& preset, std::vector<std::string> sets, bool quick) {
  if (quick) sets.insert(sets.end(), {"duration=150", "settle_window=50"});
  return sim::runScenario(io::loadScenario({.preset = preset, .sets = std::move(sets)}));
}

/// --set expressions that carry a scenario's gains and attitude hold onto another preset.
std::vector<std::string> controlSets(const io::ControlConfig& c) {
  auto list = [](const auto& v) { return fmt::format("[{}]", fmt::join(v.data(), v.data() + v.size(), ", ")); };
  const io::AttitudeHold& h = c.attitude_hold.value();
  return {"control.Kp=" + list(c.Kp), "control.Kd=" + list(c.Kd), "control.Ki=" + list(c.Ki),
          fmt::format("control.attitude_hold={{rate_hz: {}, Kp: {}, Kd: {}, Ki: {}}}", h.rate_hz, list(h.Kp),
                      list(h.Kd), list(h.Ki))};
}

/// A current of v m/s against the nose (along -x), as a --set expression.
std::string surgeCurrent(double v) { return fmt::format("current=[{:.4f},0,0]", -v); }

std::string residualMm(const sim::Outcome& o) {
  return o.final_position_error_m ? fmt::format("{:.1f}", 1000.0 * o.final_position_error_m->norm()) : "-";
}

std::string row(const Bluerov2Run& r) {
  const sim::Outcome& o = r.outcome;
  const bool surge_case = r.capacity_fraction > 0.0;
  return fmt::format("| {} | {} | {} | {} | {} | {} | {:.3f} | {:.0f} % |\n", r.vehicle, r.preset,
                     surge_case ? fmt::format("{:.3f}", r.current_mps) : "preset's",
                     surge_case ? fmt::format("{:.2f}", r.capacity_fraction) : "-", sim::toString(o.status),
                     residualMm(o), o.max_excursion_m, 100.0 * o.saturated_fraction);
}

}  // namespace

Bluerov2Report reproduceBluerov2(const Bluerov2Options& opt) {
  Bluerov2Report rep;
  const io::Scenario points = io::loadScenario({.preset = "bluerov2-points"});
  const auto model = io::loadScenarioVehicle(points);
  const auto* fossen = dynamic_cast<const vehicle::FossenModel*>(model.get());
  SEAHOLD_CHECK(fossen != nullptr, "bluerov2-points names a fossen vehicle");
  auto capacity = vehicle::fossenCurrentCapacity(fossen->params());
  SEAHOLD_CHECK(static_cast<bool>(capacity), "the BlueROV2 hovers: " + std::string(capacity.message()));
  rep.capacity = *capacity;
  const io::ControlConfig hold_control = io::loadScenario({.preset = "bluerov2-points-attitude-hold"}).control;
  double surge = 0.0;  // a current against the nose: along -x
  for (const auto& c : rep.capacity)
    if (c.dof == 0 && c.sign < 0) surge = c.speed_mps;

  for (double f : kFractions) {
    const double v = f * surge;
    const std::string current = surgeCurrent(v);
    rep.points.push_back({"BlueROV2 Heavy", "bluerov2-points", v, f, run("bluerov2-points", {current}, opt.quick)});
    rep.points.push_back({"BlueROV2 Heavy + attitude hold", "bluerov2-points-attitude-hold", v, f,
                          run("bluerov2-points-attitude-hold", {current}, opt.quick)});
    rep.points.push_back({"ANGUS 003", "ch6-run1", v, f, run("ch6-run1", {current}, opt.quick)});
  }
  if (!opt.quick) {
    rep.images.push_back({"BlueROV2 Heavy", "bluerov2-2.5d-images", 0, 0, run("bluerov2-2.5d-images", {}, false)});
    rep.images.push_back({"ANGUS 003", "angus-2.5d-images", 0, 0, run("angus-2.5d-images", {}, false)});
    // The BlueROV2 on images near its surge capacity, with bluerov2-points-attitude-hold's control.
    const double f = 0.9, v = f * surge;
    std::vector<std::string> sets = controlSets(hold_control);
    sets.push_back(surgeCurrent(v));
    rep.images.push_back({"BlueROV2 Heavy + attitude hold", "bluerov2-2.5d-images", v, f,
                          run("bluerov2-2.5d-images", std::move(sets), false)});
  }

  std::string md = "## BlueROV2 Heavy beside ANGUS 003\n\n";
  md += fmt::format("{}\n\n", opt.quick ? "Quick run: 150 s runs judged over their last 50 s, no image runs."
                                        : "Full runs of each preset's duration.");
  md += "Static current capacity of the BlueROV2 Heavy (level, at rest, hover held; vehicle/fossen_capacity.hpp):\n\n";
  md += "| axis | current | most thrust against it (N) | current held (m/s) |\n|---|---|---|---|\n";
  for (const auto& c : rep.capacity)
    md += fmt::format("| {} | {} | {:.1f} | {:.3f} |\n", kAxes[c.dof], c.sign > 0 ? "along +e" : "along -e",
                      c.max_force_N, c.speed_mps);
  // The preset's proportional attitude gains add stiffness against the Munk moment.
  const double hold_kp = hold_control.attitude_hold->Kp(1);
  rep.pitch_divergence_mps = vehicle::munkDivergenceSpeed(fossen->params(), 4);
  rep.pitch_divergence_with_law_mps = vehicle::munkDivergenceSpeed(fossen->params(), 4, points.control.Kp(4));
  md += fmt::format(
      "\nIn a relative flow U along x the added-mass (Munk) moment (m_A,33 - m_A,11) u_r w_r turns the "
      "level vehicle broadside to the flow against its hydrostatic pitch stiffness z_G W - z_B B "
      "(vehicle/fossen_capacity.hpp, munkDivergenceSpeed): the free BlueROV2 diverges in pitch above "
      "U = {:.3f} m/s, {:.2f} of its surge capacity, and with the preset's pitch K_P = {:g} N m/rad above "
      "{:.3f} m/s ({:.2f} of capacity). Attitude is controlled at the visual rate (one {:g} s period, "
      "one period of delay), where a stiffer K_P limit-cycles: above that speed the vehicle pitches until "
      "its features leave the view (0.75 of capacity below), and its soft translation gains (chosen so "
      "that the pitch does not ring) let a current near capacity carry it to the 2 m hold radius. A "
      "vehicle that stabilises roll and pitch from its IMU at a higher rate (ArduSub does, at 400 Hz) "
      "keeps its pitch stiffness: bluerov2-points-attitude-hold adds a 50 Hz roll/pitch PID hold from an "
      "ideal IMU (sim/attitude_hold.hpp, K_P = {:g} N m/rad: divergence above {:.3f} m/s) and three times "
      "stiffer translation gains.\n",
      rep.pitch_divergence_mps, rep.pitch_divergence_mps / surge, points.control.Kp(4),
      rep.pitch_divergence_with_law_mps, rep.pitch_divergence_with_law_mps / surge, points.control.Ts,
      hold_kp, vehicle::munkDivergenceSpeed(fossen->params(), 4, hold_kp));
  md += "\nIdeal points, a surge current against the nose at fractions of the BlueROV2's surge capacity "
        "(BlueROV2: 2.5d-6dof, the full task to a body wrench; ANGUS: the thesis's reduced 2.5d law):\n\n";
  const std::string header =
      "| vehicle | preset | current (m/s) | of capacity | status | residual (mm) | max excursion (m) | saturated |\n"
      "|---|---|---|---|---|---|---|---|\n";
  md += header;
  for (const auto& r : rep.points) md += row(r);
  if (!rep.images.empty()) {
    md += "\nRendered gravel 3 m below, tracker in the loop, each preset's current (-0.2, -0.1, -0.1) m/s, "
          "and the BlueROV2 with bluerov2-points-attitude-hold's gains and hold in a surge current at 0.9 of its "
          "capacity:\n\n" +
          header;
    for (const auto& r : rep.images) md += row(r);
  }
  md += "\nThe runs that are not held:\n\n";
  for (const auto* runs : {&rep.points, &rep.images})
    for (const auto& r : *runs)
      if (r.outcome.status != sim::Status::Held)
        md += fmt::format("- {}, {:.2f} of capacity: {}: {}\n", r.vehicle, r.capacity_fraction,
                          sim::toString(r.outcome.status), r.outcome.stop_reason);
  md += fmt::format("\n`seahold reproduce bluerov2{}`\n", opt.quick ? " --quick" : "");
  rep.markdown = md;
  io::writeFileAtomically(opt.out_dir / "reproduction-bluerov2.md", md);
  int held = 0, held_with_hold = 0;
  for (const auto& r : rep.points) {
    held += r.preset == "bluerov2-points" && r.outcome.status == sim::Status::Held;
    held_with_hold += r.preset == "bluerov2-points-attitude-hold" && r.outcome.status == sim::Status::Held;
  }
  rep.brief = fmt::format("bluerov2: surge capacity {:.3f} m/s; points held at {} of {} current levels, {} with the "
                          "attitude hold", surge, held, std::size(kFractions), held_with_hold);
  return rep;
}

}  // namespace seahold::experiments
