#include "seahold/sim/run.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <memory>

#include <fmt/format.h>

#include "seahold/geometry/planar_motion_estimator.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/io/csv_writer.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/sim/camera_video.hpp"
#include "seahold/sim/controller.hpp"
#include "seahold/sim/fault_schedule.hpp"
#include "seahold/sim/hold_policy.hpp"
#include "seahold/sim/plant.hpp"
#include "seahold/sim/sensor.hpp"
#include "seahold/sim/timeseries.hpp"
#include "seahold/vehicle/thrusters.hpp"

namespace seahold::sim {

namespace {

constexpr double kDivergedDistanceM = 1e3;  // beyond any hold radius: the state is unbounded
constexpr double kDivergedSpeed = 50.0;     // m/s or rad/s, far beyond ANGUS's thrust

/// Run-folder writers; absent when the run keeps no folder.
struct RunFolder {
  io::CsvWriter timeseries;
  io::CsvWriter features;
  std::unique_ptr<CameraVideo> video;
  std::vector<double> row = std::vector<double>(timeseriesColumns().size());
  explicit RunFolder(const std::filesystem::path& dir)
      : timeseries(dir / "timeseries.csv", timeseriesColumns()),
        features(dir / "features.csv", featuresColumns()) {}
};

}  // namespace

const std::vector<std::string>& featuresColumns() {
  static const std::vector<std::string> names{"t_s", "id", "u_px", "v_px", "u_star_px", "v_star_px", "visible"};
  return names;
}

std::array<double, 7> featuresValues(double t, const Correspondences& obs, std::size_t i) {
  return {t, double(i), obs.pixel[i].x(), obs.pixel[i].y(), obs.pixel_star[i].x(), obs.pixel_star[i].y(),
          double(obs.visible[i])};
}

Outcome runScenario(const io::Scenario& sc, const RunOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  const auto model = io::loadVehicleFile(sc.vehicle_file);
  const io::ControlConfig& ctl = sc.control;
  const bool tracked = sc.sensor == io::Sensor::Images;

  Plant plant(sc, *model);
  Sensor sensor(sc);
  Controller controller = options.law ? Controller(sc, *options.law) : Controller(sc);
  geometry::PlanarMotionEstimator estimator({.robust = tracked || ctl.estimator == io::Estimator::Ransac,
                                             .decompose = controller.needs().decomposition()});
  Rng noise_rng = Rng::stream(sc.seed, "sensor-noise");
  Rng ransac_rng = Rng::stream(sc.seed, "ransac");

  std::optional<RunFolder> folder;
  if (options.out_dir) {
    io::writeFileAtomically(*options.out_dir / "scenario.yaml", sc.resolved_yaml);
    folder.emplace(*options.out_dir);
    if (sc.video && tracked)
      folder->video = std::make_unique<CameraVideo>(*options.out_dir / "camera.mp4", 1.0 / ctl.Ts,
                                                    cv::Size(sc.camera.width, sc.camera.height));
  }

  std::deque<Vec4> pending(static_cast<std::size_t>(ctl.delay), Vec4::Zero());  // R5.6, A13
  OutcomeAccumulator outcome(sc.eta0, {.settle_window_s = sc.settle_window,
                                       .settle_dwell_s = sc.settle_dwell,
                                       .max_limit_cycle_m = sc.max_limit_cycle});
  Trajectory* traj = options.trajectory_out;  // kept only when asked for
  if (traj) *traj = {};
  auto record = [&](double time, const Vec6& eta) {
    outcome.add(time, eta);
    if (traj) traj->add(time, eta);
  };
  std::optional<StopEvent> stop;
  std::vector<Vec2> md, mc;
  double next_flush = 1.0, next_progress = 0.0;
  const std::size_t controlled = static_cast<std::size_t>(ctl.controlled_point);
  Vec2 ctrl_star = Vec2::Zero();  // images: the desired centroid of all selected features
  Vec2 ctrl_star_px = Vec2::Zero();
  double t = 0.0;

  const FaultSchedule faults(sc.faults);
  const bool check_repeats = tracked || !sc.noise.quantise_px;
  Correspondences previous, calibrated;  // the last observation; a re-normalised copy
  bool have_previous = false, have_desired = false;
  HoldPolicy hold(ctl.Ts);  // the command of a period without a fresh measurement
  const Correspondences none;
  // One law sample; a LawError (a caller's law that raised) stops the run with status error.
  auto updateLaw = [&](const LawInputs& in) -> std::optional<core::Result<ControlOutput>> {
    try {
      return controller.update(in);
    } catch (const LawError& e) {
      stop = StopEvent{Status::Error, fmt::format("the control law failed at t = {:.1f} s: {}", t, e.what())};
      return std::nullopt;
    }
  };

  for (long k = 0; !stop; ++k) {
    if (options.stop && options.stop->load()) {
      stop = StopEvent{Status::Interrupted, fmt::format("interrupted by the user at t = {:.1f} s", t)};
      break;
    }
    const vehicle::VehicleState& state = plant.state();
    record(t, state.eta);
    const ActiveFaults af = faults.at(t);

    // Sensor: the camera's view of the target at the true pose; nothing for a dropped frame.
    const Correspondences* seen = nullptr;
    if (!af.dropped_frame) {
      seen = &sensor.observe(plant.cameraPose(), t, noise_rng, af);
      if (af.calibration) {
        calibrated = *seen;
        recalibrate(calibrated, miscalibrated(sc.camera, *af.calibration));
        seen = &calibrated;
      }
    }
    bool fresh = seen != nullptr && !(check_repeats && have_previous && sameCorrespondences(*seen, previous));
    if (seen) {
      outcome.features(seen->num_visible);
      if (!have_desired && tracked) {
        for (std::size_t i = 0; i < seen->size(); ++i) {
          ctrl_star += seen->m_star[i] / static_cast<double>(seen->size());
          ctrl_star_px += seen->pixel_star[i] / static_cast<double>(seen->size());
        }
      }
      have_desired = true;
      previous = *seen;
      have_previous = true;
    }
    const Correspondences& obs = seen ? *seen : none;
    if (options.on_sense)
      options.on_sense({.t_s = t, .state = state, .obs = obs,
                        .image = seen && sensor.images() ? &sensor.images()->frame() : nullptr});

    // Estimator and law; a failure stops the run with its reason. Without a fresh measurement
    // the law is not run and its last command is held.
    ControlOutput control;
    const Vec2 position_error = state.eta.head<2>() - sc.eta0.head<2>();
    std::optional<std::string> no_command;  // why the law gave no command
    if (!controller.needs().image()) {
      const auto cmd =
          updateLaw({.obs = obs, .position_error_W = position_error, .velocity_W = plant.velocityW()});
      if (cmd && *cmd) control = **cmd;
      else if (cmd) no_command = std::string(cmd->message());
      fresh = true;
    } else if (!fresh) {
      control = hold.held();
    } else if (obs.num_visible < 4) {
      stop = StopEvent{Status::Lost, fmt::format("fewer than 4 features in view at t = {:.1f} s ({} left{})", t,
                                                 obs.num_visible, sensor.lossDetail())};
    } else if (!tracked && !obs.visible[controlled]) {
      stop = StopEvent{Status::Lost, fmt::format("the controlled point left the view at t = {:.1f} s", t)};
    } else {
      md.clear();
      mc.clear();
      for (std::size_t i = 0; i < obs.size(); ++i)
        if (obs.visible[i]) md.push_back(obs.m_star[i]), mc.push_back(obs.m[i]);
      const Vec2 star = af.calibration
                            ? camera::normalisedFromPixel(miscalibrated(sc.camera, *af.calibration), ctrl_star_px)
                            : ctrl_star;
      const auto est = tracked ? estimator.estimate(md, mc, star, std::nullopt, ransac_rng)
                               : estimator.estimate(md, mc, obs.m_star[controlled], obs.m[controlled], ransac_rng);
      if (!est) {
        stop = StopEvent{Status::Lost, fmt::format("homography estimation failed at t = {:.1f} s: {}", t, est.message())};
      } else {
        const auto cmd = updateLaw({.obs = obs,
                                    .est = &*est,
                                    .position_error_W = position_error,
                                    .velocity_W = plant.velocityW(),
                                    .dstar_factor = af.dstar_factor});
        if (cmd && !*cmd) no_command = std::string(cmd->message());
        if (cmd && *cmd) {
          control = **cmd;
          hold.fresh(control);
        }
      }
    }
    if (no_command) stop = StopEvent{Status::Lost, fmt::format("no command at t = {:.1f} s: {}", t, *no_command)};
    const vehicle::ThrusterCommand thrust = vehicle::thrusterMapping(control.demand, {.saturate = ctl.saturation});
    pending.push_back(thrust.U);
    Vec4 U = pending.front();  // the command of `delay` periods ago acts now
    pending.pop_front();
    if (af.thruster_stuck) U[0] = *af.thruster_stuck;  // the port thruster
    if (options.on_period)
      options.on_period({.t_s = t, .fault = af.any, .fresh_measurement = fresh, .e = control.e,
                         .integral = control.integral, .U = U});

    const TimeseriesRow row{.t_s = t,
                            .eta = state.eta,
                            .nu = state.nu,
                            .U = U,
                            .e = control.e,
                            .n_features = obs.num_visible,
                            .fault = af.any,
                            .fresh_measurement = fresh};
    if (options.on_row) options.on_row(row, obs);
    if (folder) {
      timeseriesValues(row, folder->row);
      folder->timeseries.row(folder->row);
      for (std::size_t i = 0; i < obs.size(); ++i) folder->features.row(featuresValues(t, obs, i));
      if (folder->video && seen) folder->video->add(sensor.images()->frame(), obs);
      if (t >= next_flush) {
        folder->timeseries.flush();
        folder->features.flush();
        next_flush += 1.0;
      }
    }
    const double T = plant.nextPeriod(af.jitter);
    // t is a sum of periods: allow its rounding (about n x eps x t, 1e-6 s after 10 h at 0.2 s).
    if (stop || t + T > sc.duration * (1.0 + 1e-9) + 1e-9) break;

    // Plant: one control period under the held thrust.
    if (auto failure = plant.advance(U, sc.current_W, T)) {
      stop = StopEvent{Status::Diverged, fmt::format("{} at t = {:.1f} s", *failure, t)};
    }
    t += T;
    const vehicle::VehicleState& next = plant.state();
    const double distance = (next.eta.head<3>() - sc.eta0.head<3>()).norm();
    if (!stop && (!(distance < kDivergedDistanceM) || !(next.nu.cwiseAbs().maxCoeff() < kDivergedSpeed))) {
      stop = StopEvent{Status::Diverged, fmt::format("the state is unbounded at t = {:.1f} s", t)};
    } else if (!stop && distance > sc.hold_radius) {
      stop = StopEvent{Status::Lost, fmt::format("carried beyond the hold radius of {:.2f} m at t = {:.1f} s",
                                                 sc.hold_radius, t)};
    }
    if (stop) record(t, next.eta);
    if (options.progress && t >= next_progress) {
      options.progress(t, sc.duration);
      next_progress += 1.0;
    }
  }

  Outcome o = outcome.finish(stop);
  if (traj) traj->min_features = o.min_features;
  o.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  o.realtime_factor = o.wall_time_s > 0 ? o.sim_time_s / o.wall_time_s : 0.0;
  if (folder) {
    folder->timeseries.close();
    folder->features.close();
    if (folder->video) folder->video->close();
    io::writeFileAtomically(*options.out_dir / "summary.json", summaryJson(o, sc.name));
  }
  return o;
}

}  // namespace seahold::sim
