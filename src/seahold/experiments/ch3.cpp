#include "seahold/experiments/ch3.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "seahold/io/csv_writer.hpp"
#include "seahold/io/data_paths.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/rig/emulation.hpp"
#include "seahold/io/rig_file.hpp"

namespace seahold::experiments {

namespace {

namespace fs = std::filesystem;

struct ThrustProgram {
  std::string name;
  double surge_switch_s;  ///< < 0: surge thrust off
  double sway_switch_s;   ///< < 0: sway thrust off
  double duration_s = 10.0;
  std::string thesis;     ///< T1 as the thesis reports it for this test

  Vec4 thrusters(double t) const {
    const double beta = surge_switch_s < 0.0 ? 0.0 : (t < surge_switch_s ? 1.0 : -1.0);
    const double gamma = sway_switch_s < 0.0 ? 0.0 : (t < sway_switch_s ? 1.0 : -1.0);
    return {beta, beta, gamma, 0.0};
  }
  /// Period boundaries: every T_vs, plus the reversal times.
  std::vector<double> boundaries(double T_vs) const {
    std::vector<double> b;
    const int n = static_cast<int>(std::llround(duration_s / T_vs));
    for (int k = 0; k <= n; ++k) b.push_back(k * T_vs);
    for (double s : {surge_switch_s, sway_switch_s})
      if (s > 0.0) b.push_back(s);
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end(), [](double a, double c) { return std::abs(a - c) < 1e-9; }), b.end());
    return b;
  }
};

const std::vector<ThrustProgram>& programs() {
  static const std::vector<ThrustProgram> p = {
      {"surge", 2.9, -1.0, 10.0,
       "X: error about 1 cm (fig. 3.4); Y: a few cm of coupled motion, no noticeable error (3.5); "
       "X velocity overshoots after the reversal (t = 4 s, fig. 3.6)"},
      {"sway", -1.0, 4.9, 10.0,
       "Y: position error close to zero (fig. 3.10), slight velocity overshoot at t = 5 s (3.11); "
       "X: small tracking error at small speeds (3.8, 3.9)"},
      {"combined", 3.9, 4.9, 10.0,
       "X and Y: position errors within a few cm, velocity errors within a few cm/s, X velocity "
       "overshoot (figs. 3.12-3.15)"},
  };
  return p;
}

/// Centres the model's excursion in the X and Y strokes (a dry run of the model alone).
Vec3 centredStart(const vehicle::VehicleModel& model, const rig::RigParams& params, const ThrustProgram& prog) {
  vehicle::VehicleState s;
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
  const double h = 0.005;
  for (double t = 0.0; t < prog.duration_s - 1e-9; t += h) {
    (void)vehicle::propagate(model, s, Vec3::Zero(), prog.thrusters(t + 0.5 * h), h, h);  // a dry run
    lo = lo.cwiseMin(s.eta.head<2>());
    hi = hi.cwiseMax(s.eta.head<2>());
  }
  Vec3 start = params.emulation.start_R;
  for (int i = 0; i < 2; ++i) start[i] = 0.5 * params.axis(i).stroke_m - 0.5 * (lo[i] + hi[i]);
  return start;
}

struct AxisAccumulator {
  double max_e = 0.0, sum_e2 = 0.0, max_ev = 0.0, overshoot = -std::numeric_limits<double>::infinity();
  double peak_v = 0.0, lo = 0.0, hi = 0.0;
  int n = 0;
};

std::string mm(double m) { return fmt::format("{:.1f}", 1e3 * m); }
std::string cms(double mps) { return fmt::format("{:.1f}", 1e2 * mps); }

}  // namespace

Ch3Report reproduceCh3(const Ch3Options& options) {
  const fs::path vehicle_file = io::resolveDataFile("vehicles", options.vehicle, "vehicle", "");
  const fs::path rig_file = io::resolveDataFile("rigs", options.rig, "rig", "");
  const auto model = io::loadVehicleFile(vehicle_file);
  const rig::RigParams base = io::loadRigFile(rig_file);
  const fs::path csv_dir = options.out_dir / "ch3";
  fs::create_directories(csv_dir);

  Ch3Report report;
  for (const auto& prog : programs()) {
    rig::RigParams params = base;
    params.emulation.start_R = centredStart(*model, params, prog);
    rig::RigEmulation emu(*model, params, options.seed);
    emu.recordInnerSteps(true);

    Ch3Test test;
    test.name = prog.name;
    test.csv = csv_dir / (prog.name + ".csv");
    io::CsvWriter csv(test.csv, {"t_s", "model_x_m", "model_y_m", "model_u_mps", "model_v_mps", "robot_x_m",
                                 "robot_y_m", "robot_u_mps", "robot_v_mps"});
    const std::array<double, 9> first = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    csv.row(first);
    std::array<AxisAccumulator, 2> acc;
    const std::array<double, 2> reversal = {prog.surge_switch_s, prog.sway_switch_s};
    const auto b = prog.boundaries(params.emulation.T_vs_s);
    for (std::size_t k = 0; k + 1 < b.size() && test.ok; ++k) {
      const double T = b[k + 1] - b[k];
      const auto r = emu.period(prog.thrusters(b[k] + 0.5 * T), Vec3::Zero(), T);
      for (const auto& s : r.samples) {
        const std::array<double, 9> row = {s.t_s,
                                           s.model_xy_W.x(),
                                           s.model_xy_W.y(),
                                           s.model_uv.x(),
                                           s.model_uv.y(),
                                           s.robot_xy_W.x(),
                                           s.robot_xy_W.y(),
                                           s.robot_velocity_W.x(),
                                           s.robot_velocity_W.y()};
        csv.row(row);
        for (int i = 0; i < 2; ++i) {
          auto& a = acc[i];
          const double e = s.robot_xy_W[i] - s.model_xy_W[i];
          const double ev = s.robot_velocity_W[i] - s.model_xdot_W[i];
          a.max_e = std::max(a.max_e, std::abs(e));
          a.sum_e2 += e * e;
          a.max_ev = std::max(a.max_ev, std::abs(ev));
          a.peak_v = std::max(a.peak_v, std::abs(s.model_xdot_W[i]));
          a.lo = std::min(a.lo, s.model_xy_W[i]);
          a.hi = std::max(a.hi, s.model_xy_W[i]);
          ++a.n;
          // After the reversal the thrust is negative: an excess in the new direction is -ev.
          if (reversal[i] > 0.0 && s.t_s > reversal[i] && s.t_s <= reversal[i] + 2.0)
            a.overshoot = std::max(a.overshoot, -ev);
        }
      }
      if (!r.ok()) {
        test.ok = false;
        test.message = r.message;
      }
    }
    csv.close();
    for (int i = 0; i < 2; ++i) {
      auto& m = i == 0 ? test.x : test.y;
      const auto& a = acc[i];
      m.max_abs_position_error_m = a.max_e;
      m.rms_position_error_m = a.n > 0 ? std::sqrt(a.sum_e2 / a.n) : 0.0;
      m.max_abs_velocity_error_mps = a.max_ev;
      m.has_reversal = reversal[i] > 0.0;
      m.reversal_overshoot_mps = m.has_reversal ? a.overshoot : 0.0;
      m.peak_model_speed_mps = a.peak_v;
      m.model_excursion_m = a.hi - a.lo;
    }
    report.tests.push_back(test);
  }

  std::string md;
  md += "## Chapter 3: the vehicle model emulated on the Cartesian robot (T1)\n\n";
  md += fmt::format(
      "Vehicle `{}`, rig `{}` ({}), K_ix = {:g}, K_iy = {:g} 1/s, {} inner steps per {:g} ms period. "
      "Robot position from the encoders ({:g} mm per count), robot velocity of the carriage; errors are robot "
      "minus model over every inner step. Overshoot: the largest excess of the robot's velocity over the "
      "model's in the new thrust direction within 2 s after the reversal.\n\n",
      model->name(), base.name, rig_file.filename().string(), base.emulation.K_ix, base.emulation.K_iy,
      base.emulation.inner_steps, 1e3 * base.emulation.T_vs_s, 1e3 * base.x.encoderResolution());
  md += "| test | axis | thesis | model excursion (mm) | peak model speed (cm/s) | max abs position error (mm) | "
        "RMS position error (mm) | max abs velocity error (cm/s) | overshoot at reversal (cm/s) |\n";
  md += "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t t = 0; t < report.tests.size(); ++t) {
    const auto& test = report.tests[t];
    for (int i = 0; i < 2; ++i) {
      const auto& m = i == 0 ? test.x : test.y;
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", test.name, i == 0 ? "X" : "Y",
                        i == 0 ? programs()[t].thesis : "", mm(m.model_excursion_m), cms(m.peak_model_speed_mps),
                        mm(m.max_abs_position_error_m), mm(m.rms_position_error_m),
                        cms(m.max_abs_velocity_error_mps),
                        m.has_reversal ? cms(m.reversal_overshoot_mps) : std::string("-"));
    }
    if (!test.ok) md += fmt::format("\n**{}: {}**\n\n", test.name, test.message);
  }
  md += "\n";
  for (const auto& test : report.tests)
    md += fmt::format("![{0}: position](figures/ch3_{0}_position.png) ![{0}: velocity](figures/ch3_{0}_velocity.png)\n\n",
                      test.name);
  md += "Figures: `scripts/plot_ch3.py " + options.out_dir.string() + "` from the CSV files in `" +
        (options.out_dir / "ch3").string() + "`.\n";
  report.markdown = md;
  for (const auto& test : report.tests)
    report.brief += fmt::format("ch3 {}: max |e| X {} mm, Y {} mm{}\n", test.name, mm(test.x.max_abs_position_error_m),
                                mm(test.y.max_abs_position_error_m), test.ok ? "" : " (" + test.message + ")");
  return report;
}

}  // namespace seahold::experiments
