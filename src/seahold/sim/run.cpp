#include "seahold/sim/run.hpp"

#include <chrono>
#include <cmath>
#include <deque>

#include <fmt/format.h>

#include "seahold/core/rotation.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/io/csv_writer.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/servo/control_law.hpp"
#include "seahold/sim/plane_estimator.hpp"
#include "seahold/sim/point_sensor.hpp"
#include "seahold/vehicle/propagator.hpp"
#include "seahold/vehicle/thrusters.hpp"

namespace seahold::sim {

namespace {

constexpr double kDivergedDistanceM = 1e3;  // beyond any hold radius: the state is unbounded
constexpr double kDivergedSpeed = 50.0;     // m/s or rad/s, far beyond ANGUS's thrust

/// Target points in the desired camera frame, after the slope of (6.30) if any.
std::vector<Vec3> targetPointsDesired(const io::Scenario& sc) {
  if (sc.slope_deg == 0.0) return sc.target_points;
  const Mat3 R = Eigen::AngleAxisd(sc.slope_deg * M_PI / 180.0, Vec3::UnitY()).toRotationMatrix();
  std::vector<Vec3> out;
  for (const Vec3& p : sc.target_points) out.push_back(R * Vec3(p.x(), p.y(), 0.0) + Vec3(0, 0, sc.slope_centre_z));
  return out;
}

servo::ReducedLawOptions reducedOptions(const io::ControlConfig& c) {
  servo::ReducedLawOptions o;
  o.lambda = c.lambda;
  o.pid.K_P = c.Kp;
  o.pid.K_D = c.Kd;
  o.pid.K_I = c.Ki;
  o.pid.T_s = c.Ts;
  if (c.integral_limit) o.pid.integral_limit = Vec6::Constant(*c.integral_limit);
  return o;
}

/// The per-period columns of timeseries.csv.
std::vector<std::string> timeseriesColumns() {
  return {"t_s",     "x_m",       "y_m",       "z_m",      "roll_rad", "pitch_rad", "yaw_rad", "u_mps",
          "v_mps",   "w_mps",     "p_radps",   "q_radps",  "r_radps",  "port",      "starboard", "gamma",
          "alpha",   "e1_x",      "e2_y",      "e3_lnZ",   "e4_thetau_x_rad", "e5_thetau_y_rad",
          "e6_thetau_z_rad", "n_features"};
}

/// Run-folder writers; absent when the run keeps no folder.
struct RunFolder {
  io::CsvWriter timeseries;
  io::CsvWriter features;
  RunFolder(const std::filesystem::path& dir)
      : timeseries(dir / "timeseries.csv", timeseriesColumns()),
        features(dir / "features.csv", {"t_s", "id", "u_px", "v_px", "u_star_px", "v_star_px", "visible"}) {}
};

}  // namespace

Outcome runScenario(const io::Scenario& sc, const RunOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  const auto model = io::loadVehicleFile(sc.vehicle_file);
  const io::ControlConfig& ctl = sc.control;

  // Desired view: the camera (= body, A3) at the initial pose.
  const Pose wMd = poseFromEta(sc.eta0);
  std::vector<Vec3> points_W;
  for (const Vec3& p_d : targetPointsDesired(sc)) points_W.push_back(wMd * p_d);

  PointSensor sensor(sc.camera, points_W,
                     {.bounded = sc.image_bounded,
                      .margin_px = sc.image_margin_px,
                      .sigma_pix = sc.noise.sigma_pix,
                      .noise_depth_m = ctl.dstar,
                      .per_point = sc.noise.per_point,
                      .quantise_px = sc.noise.quantise_px});
  Rng noise_rng = Rng::stream(sc.seed, "tracking-noise");
  Rng ransac_rng = Rng::stream(sc.seed, "ransac");
  const PointObservation desired = sensor.observe(wMd, noise_rng);
  const std::vector<Vec2> m_star = desired.m;
  const std::vector<Vec2> px_star = desired.pixel;

  PlaneEstimator estimator({.robust = ctl.estimator == io::Estimator::Ransac});
  servo::ReducedTwoHalfDController reduced(reducedOptions(ctl));
  const servo::TaskOptions task_options{
      .variant = ctl.scheme == io::Scheme::TwoHalfDTiltCompensated ? servo::TaskVariant::tilt_compensated
                                                                   : servo::TaskVariant::thesis,
      .d_star = ctl.dstar};

  std::optional<RunFolder> folder;
  if (options.out_dir) {
    io::writeFileAtomically(*options.out_dir / "scenario.yaml", sc.resolved_yaml);
    folder.emplace(*options.out_dir);
  }

  vehicle::VehicleState state{sc.eta0, sc.nu0};
  std::deque<Vec4> pending(static_cast<std::size_t>(ctl.delay), Vec4::Zero());  // R5.6, A13
  Trajectory traj;
  traj.min_features = static_cast<int>(points_W.size());
  std::optional<StopEvent> stop;
  const long periods = std::lround(std::floor(sc.duration / ctl.Ts + 1e-9));
  std::vector<Vec2> md, mc;
  double next_flush = 1.0;
  const std::size_t controlled = static_cast<std::size_t>(ctl.controlled_point);

  for (long k = 0; k <= periods && !stop; ++k) {
    const double t = k * ctl.Ts;
    if (options.stop && options.stop->load()) {
      stop = StopEvent{Status::Interrupted, fmt::format("interrupted by the user at t = {:.1f} s", t)};
      break;
    }
    traj.add(t, state.eta);

    // Sensor: the camera image of the target at the true pose.
    const PointObservation& obs = sensor.observe(poseFromEta(state.eta), noise_rng);
    traj.min_features = std::min(traj.min_features, obs.num_visible);

    // Estimator and law; a failure stops the run with its reason.
    Vec6 e = Vec6::Zero();
    Vec4 demand = Vec4::Zero();
    md.clear();
    mc.clear();
    std::size_t controlled_in_set = 0;
    for (std::size_t i = 0; i < obs.m.size(); ++i) {
      if (!obs.visible[i]) continue;
      if (i == controlled) controlled_in_set = md.size();
      md.push_back(m_star[i]);
      mc.push_back(obs.m[i]);
    }
    if (obs.num_visible < 4) {
      stop = StopEvent{Status::Lost, fmt::format("fewer than 4 target points in view at t = {:.1f} s ({} left)", t,
                                                 obs.num_visible)};
    } else if (!obs.visible[controlled]) {
      stop = StopEvent{Status::Lost, fmt::format("the controlled point left the view at t = {:.1f} s", t)};
    } else if (auto est = estimator.estimate(md, mc, controlled_in_set, ransac_rng); !est) {
      stop = StopEvent{Status::Lost, fmt::format("homography estimation failed at t = {:.1f} s: {}", t, est.message())};
    } else if (auto task = servo::twoHalfDTask(est->measurement, task_options); !task.ok()) {
      stop = StopEvent{Status::Lost, fmt::format("task function undefined at t = {:.1f} s: {}", t, task.message)};
    } else {
      e = task.value->e;
      if (ctl.scheme == io::Scheme::TwoHalfDFull) {
        auto cmd = servo::proportionalLaw(*task.value, ctl.Kp, ctl.lambda);
        if (!cmd.ok()) stop = StopEvent{Status::Lost, fmt::format("6-d.o.f. law undefined at t = {:.1f} s: {}", t, cmd.message)};
        else demand = cmd.value->nu_r;
      } else {
        auto cmd = reduced.update(*task.value);
        if (!cmd.ok()) stop = StopEvent{Status::Lost, fmt::format("reduced law undefined at t = {:.1f} s: {}", t, cmd.message)};
        else demand = cmd.value->nu_r;
      }
    }
    const vehicle::ThrusterCommand thrust = vehicle::thrusterMapping(demand, {.saturate = ctl.saturation});
    pending.push_back(thrust.U);
    const Vec4 U = pending.front();  // the command of `delay` periods ago acts now
    pending.pop_front();

    if (folder) {
      std::array<double, 24> row{};
      row[0] = t;
      for (int i = 0; i < 6; ++i) row[1 + i] = state.eta[i], row[7 + i] = state.nu[i];
      for (int i = 0; i < 4; ++i) row[13 + i] = U[i];
      for (int i = 0; i < 6; ++i) row[17 + i] = e[i];
      row[23] = obs.num_visible;
      folder->timeseries.row(row);
      for (std::size_t i = 0; i < obs.m.size(); ++i) {
        const Vec2 px = obs.visible[i] ? obs.pixel[i] : px_star[i];
        const std::array<double, 7> f{t, double(i), px.x(), px.y(), px_star[i].x(), px_star[i].y(),
                                      double(obs.visible[i])};
        folder->features.row(f);
      }
      if (t >= next_flush) {
        folder->timeseries.flush();
        folder->features.flush();
        next_flush += 1.0;
      }
    }
    if (stop || k == periods) break;

    // Plant: one control period of the vehicle under the held thrust.
    const auto prop = vehicle::propagate(*model, state, sc.current_W, U, ctl.Ts, sc.integration_step);
    if (!prop.ok()) {
      stop = StopEvent{Status::Diverged, fmt::format("the vehicle state became non-finite or singular at t = {:.1f} s", t)};
    } else if ((state.eta.head<3>() - sc.eta0.head<3>()).norm() > kDivergedDistanceM ||
               state.nu.cwiseAbs().maxCoeff() > kDivergedSpeed) {
      stop = StopEvent{Status::Diverged, fmt::format("the state is unbounded at t = {:.1f} s", t + ctl.Ts)};
    } else if ((state.eta.head<3>() - sc.eta0.head<3>()).norm() > sc.hold_radius) {
      stop = StopEvent{Status::Lost, fmt::format("carried beyond the hold radius of {:.2f} m at t = {:.1f} s",
                                                 sc.hold_radius, t + ctl.Ts)};
    }
    if (stop && stop->status != Status::Interrupted) traj.add(t + ctl.Ts, state.eta);
    if (options.progress && std::fmod(t, 1.0) < ctl.Ts * 0.5) options.progress(t, sc.duration);
  }

  Outcome o = assessOutcome(traj, sc.eta0, stop,
                            {.settle_window_s = sc.settle_window});
  o.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  o.realtime_factor = o.wall_time_s > 0 ? o.sim_time_s / o.wall_time_s : 0.0;
  if (options.trajectory_out) *options.trajectory_out = traj;
  if (folder) {
    folder->timeseries.close();
    folder->features.close();
    io::writeFileAtomically(*options.out_dir / "summary.json", summaryJson(o, sc.name));
  }
  return o;
}

}  // namespace seahold::sim
