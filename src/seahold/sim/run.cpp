#include "seahold/sim/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "seahold/geometry/homography.hpp"
#include "seahold/geometry/homography_quality.hpp"
#include "seahold/geometry/planar_motion_estimator.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/io/csv_writer.hpp"
#include "seahold/io/vehicle_file.hpp"
#include "seahold/sim/attitude_hold.hpp"
#include "seahold/sim/camera_video.hpp"
#include "seahold/sim/controller.hpp"
#include "seahold/sim/fault_schedule.hpp"
#include "seahold/sim/hold_policy.hpp"
#include "seahold/sim/mcap_log.hpp"
#include "seahold/sim/plant.hpp"
#include "seahold/sim/sensor.hpp"
#include "seahold/sim/station_displacement.hpp"
#include "seahold/sim/timeseries.hpp"
#include "seahold/core/error.hpp"
#include "seahold/vehicle/thruster_allocator.hpp"

namespace seahold::sim {

namespace {

constexpr double kDivergedDistanceM = 1e3;  // beyond any hold radius: the state is unbounded
constexpr double kDivergedSpeed = 50.0;     // m/s or rad/s, far beyond ANGUS's thrust

/// Run-folder writers; absent when the run keeps no folder.
struct RunFolder {
  io::CsvWriter timeseries;
  io::CsvWriter features;
  std::unique_ptr<CameraVideo> video;
  std::unique_ptr<McapLog> mcap;
  std::vector<double> row;
  RunFolder(const std::filesystem::path& dir, const std::vector<std::string>& columns)
      : timeseries(dir / "timeseries.csv", columns),
        features(dir / "features.csv", featuresColumns()),
        row(columns.size()) {}
};

/// The measurement of a period of tracked images, or why there is none.
struct ImageEstimate {
  std::optional<geometry::PlanarMotionEstimate> est;
  std::optional<Mat3> H_px;  ///< the accepted pixel homography
  geometry::NoEstimateReason reason = geometry::NoEstimateReason::None;
  std::string message;
  bool lost = false;  ///< fewer than 4 features: tracking is lost
};

std::optional<Mat3> pixelHomography(const camera::Intrinsics& K, const Mat3& H) {
  Mat3 Hp = K.A() * H * K.Ainv();
  if (!Hp.allFinite() || std::abs(Hp(2, 2)) < 1e-12) return std::nullopt;
  return Mat3(Hp / Hp(2, 2));
}

/// RANSAC on the visible features, the quality gate on its inliers in pixels
/// (geometry/homography_quality.hpp), then the decomposition (as PlanarMotionEstimator::estimate).
ImageEstimate estimateFromImages(const Correspondences& obs, const camera::Intrinsics& K, const Vec2& star,
                                 geometry::PlanarMotionEstimator& estimator, const geometry::HomographyQualityOptions& gate,
                                 const std::optional<Mat3>& H_prev, long periods_since, Rng& rng) {
  using geometry::NoEstimateReason;
  ImageEstimate out;
  if (obs.num_visible < 4) {
    out.lost = true;
    out.reason = NoEstimateReason::TooFewFeatures;
    out.message = fmt::format("{} features in view, fewer than 4", obs.num_visible);
    return out;
  }
  std::vector<Vec2> md, mc, pd, pc;
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (obs.visible[i]) {
      md.push_back(obs.m_star[i]), mc.push_back(obs.m[i]);
      pd.push_back(obs.pixel_star[i]), pc.push_back(obs.pixel[i]);
    }
  const auto fit = estimator.fitHomography(md, mc, rng);
  const auto Hp = fit ? pixelHomography(K, fit->H) : std::nullopt;
  if (!fit || !Hp) {
    out.reason = NoEstimateReason::FitFailed;
    out.message = fit ? "the pixel homography has h33 = 0" : std::string(fit.message());
    return out;
  }
  std::vector<Vec2> in_d, in_c;
  for (std::size_t i = 0; i < pd.size(); ++i)
    if (fit->inlier[i]) in_d.push_back(pd[i]), in_c.push_back(pc[i]);
  const int frames = static_cast<int>(std::clamp<long>(periods_since, 1, 1L << 20));
  const auto q = geometry::checkHomography(*Hp, in_d, in_c, K.width, K.height, gate, H_prev, frames);
  if (!q.ok()) {
    out.reason = q.reason;
    out.message = q.message;
    return out;
  }
  auto est = estimator.fromFit(*fit, md, star, std::nullopt);
  if (!est) {
    out.reason = NoEstimateReason::Decomposition;
    out.message = std::string(est.message());
    return out;
  }
  out.est = *est;
  out.H_px = Hp;
  return out;
}

/// The measurement from a relocalisation's homography H (desired pixels -> current pixels): H in
/// normalised co-ordinates, A^-1 H A (4.8), normalised as in homography.hpp, decomposed with the
/// desired positions of all the selected features as the points that must lie in front.
ImageEstimate fromRelocalisation(const tracking::Relocalisation& loc, const Correspondences& obs,
                                 const camera::Intrinsics& K, const Vec2& star, geometry::PlanarMotionEstimator& estimator) {
  ImageEstimate out;
  geometry::HomographyEstimate fit;
  fit.H = geometry::normaliseHomography(K.Ainv() * loc.H_cur_ref * K.A(), obs.m_star);
  fit.num_inliers = loc.inliers;
  fit.rms_transfer_error = loc.rms_px / K.alpha_x;
  Vec2 c = Vec2::Zero();
  for (const Vec2& m : obs.m_star) c += m / static_cast<double>(obs.m_star.size());
  double s2 = 0.0;
  for (const Vec2& m : obs.m_star) s2 += (m - c).squaredNorm() / static_cast<double>(obs.m_star.size());
  fit.spread = std::sqrt(s2);
  auto est = estimator.fromFit(fit, obs.m_star, star, std::nullopt);
  if (!est) {
    out.reason = geometry::NoEstimateReason::Decomposition;
    out.message = "relocalisation: " + std::string(est.message());
    return out;
  }
  out.est = *est;
  out.H_px = loc.H_cur_ref;
  return out;
}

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
  const auto model = io::loadScenarioVehicle(sc);
  const io::ControlConfig& ctl = sc.control;
  const auto allocator = vehicle::makeAllocator(*model, {.saturate = ctl.saturation});
  if (!allocator)
    throw InputError(sc.vehicle_file.string(), "model", model->kind(),
                     "a vehicle whose thrusters the loop's laws can command ([u v w r] demands: the ANGUS kinds)");
  const LawEntry* law_entry = options.law ? options.law : laws().find(io::toString(ctl.scheme));
  const vehicle::DemandKind law_output = law_entry ? law_entry->needs.output : vehicle::DemandKind::Uvwr;
  if (law_output != allocator->input())
    throw InputError(sc.name, "control.scheme", io::toString(ctl.scheme),
                     fmt::format("a law whose demand this vehicle's allocator takes ({} for {}; the law gives a {})",
                                 vehicle::toString(allocator->input()), model->name(), vehicle::toString(law_output)));
  const std::optional<io::AttitudeHold>& attitude_hold = ctl.attitude_hold;
  if (attitude_hold && law_output != vehicle::DemandKind::BodyWrench)
    throw InputError(sc.name, "control.attitude_hold", "(set)",
                     fmt::format("null for {}: the inner attitude loop replaces the roll and pitch moments of a "
                                 "body-wrench law (2.5d-6dof on a fossen vehicle)", io::toString(ctl.scheme)));
  std::optional<AttitudeHoldLoop> hold_loop;
  if (attitude_hold) hold_loop.emplace(*attitude_hold, sc.eta0.segment<2>(3));
  const Eigen::Index n_thrusters = static_cast<Eigen::Index>(model->thrusterNames().size());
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
    folder.emplace(*options.out_dir, timeseriesColumnsFor(model->thrusterNames()));
    if (sc.video && tracked)
      folder->video = std::make_unique<CameraVideo>(*options.out_dir / "camera.mp4", 1.0 / ctl.Ts,
                                                    cv::Size(sc.camera.width, sc.camera.height));
    if (options.mcap) folder->mcap = std::make_unique<McapLog>(*options.out_dir / "run.mcap", sc.video && tracked,
                                                                    model->thrusterNames());
  }

  // The law's commands wait `delay` periods (R5.6, A13); the wrench too, for the attitude hold.
  struct Command {
    vehicle::ThrusterVector U;
    Vec6 wrench = Vec6::Zero();
  };
  std::deque<Command> pending(static_cast<std::size_t>(ctl.delay), {vehicle::ThrusterVector::Zero(n_thrusters)});
  OutcomeAccumulator outcome(sc.eta0, {.settle_window_s = sc.settle_window,
                                       .settle_dwell_s = sc.settle_dwell,
                                       .max_limit_cycle_m = sc.max_limit_cycle,
                                       .hold_radius_m = sc.hold_radius});
  Trajectory* traj = options.trajectory_out;  // kept only when asked for
  if (traj) *traj = {};
  auto record = [&](double time, const Vec6& eta, const Vec3& current_W) {
    outcome.add(time, eta, current_W);
    if (traj) traj->add(time, eta, current_W);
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
  environment::Current current(sc.current, Rng::stream(sc.seed, "current"));
  long saturated_periods = 0, periods = 0;
  // The homography quality gate of tracked images; its motion test allows the tracker's basin,
  // about a window at the finest level, doubled per pyramid level (R4.5), per period since the
  // last estimate.
  const geometry::HomographyQualityOptions gate{
      .min_inliers = sc.tracker.min_inliers,
      .min_hull_fraction = sc.tracker.min_hull_fraction,
      .max_condition = sc.tracker.max_condition,
      .basin_px = sc.tracker.window * std::pow(2.0, sc.tracker.levels - 1)};
  std::optional<Mat3> H_last = Mat3::Identity();  // the last accepted pixel homography (the first frame's)
  long k_last = 0;
  // The time of the last accepted estimate and of the last relocalisation tried for a stale one
  // (tracker.relocalise_after).
  double t_last = 0.0, t_relocalise_tried = -1e300;
  int no_estimate_periods = 0, relocalisations = 0, features_reacquired = 0;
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

  PeriodProfile profile;  // this run's; added to options.profile at the end
  PeriodProfile* prof = options.profile ? &profile : nullptr;
  sensor.profileInto(prof);
  const auto loop0 = prof ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
  for (long k = 0; !stop; ++k) {
    if (options.stop && options.stop->load()) {
      stop = StopEvent{Status::Interrupted, fmt::format("interrupted by the user at t = {:.1f} s", t)};
      break;
    }
    const vehicle::VehicleState& state = plant.state();
    const Vec3 current_W = [&] {
      const StageTimer timer(prof, Stage::Integrate);
      return current.at(t, state.eta(2));  // held over the period (A13)
    }();
    record(t, state.eta, current_W);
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
    std::optional<Pose> wMc_estimated;  // the homography's pose of the vehicle (run.mcap)
    const Vec2 position_error = state.eta.head<2>() - sc.eta0.head<2>();
    std::optional<std::string> no_command;  // why the law gave no command
    geometry::NoEstimateReason no_estimate = geometry::NoEstimateReason::None;
    bool relocalised = false;
    int reacquired = 0;
    if (!controller.needs().image()) {
      const StageTimer timer(prof, Stage::Control);
      const auto cmd =
          updateLaw({.obs = obs, .position_error_W = position_error, .velocity_W = plant.velocityW()});
      if (cmd && *cmd) control = **cmd;
      else if (cmd) no_command = std::string(cmd->message());
      fresh = true;
    } else if (!fresh) {
      control = hold.held();
    } else if (tracked) {
      // Images: the gated homography of the tracked features, or relocalisation when tracking is
      // lost; a refused period holds the last command as a dropped frame does.
      const camera::Intrinsics K_est = af.calibration ? miscalibrated(sc.camera, *af.calibration) : sc.camera;
      const Vec2 star = af.calibration ? camera::normalisedFromPixel(K_est, ctrl_star_px) : ctrl_star;
      std::optional<StageTimer> timer(std::in_place, prof, Stage::Estimate);
      ImageEstimate ie = estimateFromImages(obs, K_est, star, estimator, gate, H_last, k - k_last, ransac_rng);
      // Relocalisation when tracking is lost, and when the last accepted estimate is stale: after
      // a long drop-out the vehicle may have moved beyond the tracker's basin, and features
      // tracked from the stale frame lock onto the wrong texture without losing track (and, when
      // most do, pass X84 and the gate, whose motion test grows with the periods missed). The
      // tracked estimate is kept when the relocaliser finds none.
      const double stale_after = sc.tracker.relocalise_after;
      const bool stale = stale_after > 0 && t - t_last >= stale_after && t - t_relocalise_tried >= stale_after;
      if ((ie.lost || stale) && sensor.images()->canRelocalise()) {
        t_relocalise_tried = t;
        timer.emplace(prof, Stage::Track);
        const auto loc = sensor.relocalise();
        timer.emplace(prof, Stage::Estimate);
        if (loc) {
          ImageEstimate located = fromRelocalisation(*loc, obs, K_est, star, estimator);
          if (located.est || ie.lost) {
            ie = std::move(located);
            relocalised = ie.est.has_value();
          }
        } else if (ie.lost) {
          ie.message += "; relocalisation: " + std::string(loc.message());
        }
      }
      timer.emplace(prof, Stage::Control);
      if (ie.est) {
        const auto cmd = updateLaw({.obs = obs,
                                    .est = &*ie.est,
                                    .position_error_W = position_error,
                                    .velocity_W = plant.velocityW(),
                                    .dstar_factor = af.dstar_factor});
        if (controller.needs().decomposition())
          wMc_estimated = poseFromEta(sc.eta0) * stationDisplacement(ie.est->motion, ctl.dstar);
        if (!cmd) {
          // The law raised (LawError): updateLaw recorded the stop.
        } else if (*cmd) {
          control = **cmd;
          hold.fresh(control);
        } else if (relocalised && obs.num_visible < 4) {
          // Relocalised, but the tracker could not restart its features: a law that needs them
          // (the 2-D laws' centroid) has no measurement; the period is held.
          control = hold.held();
          no_estimate = geometry::NoEstimateReason::TooFewFeatures;
          ++no_estimate_periods;
          relocalised = false;
        } else {
          no_command = std::string(cmd->message());
        }
        H_last = ie.H_px;
        k_last = k;
        t_last = t;
        if (relocalised) ++relocalisations;
        // Re-acquisition when the tracker asks for it, from this period's accepted homography;
        // the new features are seen from the next period on.
        timer.emplace(prof, Stage::Track);
        reacquired = sensor.reacquire(*ie.H_px);
        features_reacquired += reacquired;
      } else if (ie.lost && !sensor.images()->canRelocalise()) {
        stop = StopEvent{Status::Lost, fmt::format("fewer than 4 features in view at t = {:.1f} s ({} left{})", t,
                                                   obs.num_visible, sensor.lossDetail())};
      } else {
        control = hold.held();
        no_estimate = ie.reason;
        ++no_estimate_periods;
      }
    } else if (obs.num_visible < 4) {
      stop = StopEvent{Status::Lost, fmt::format("fewer than 4 features in view at t = {:.1f} s ({} left{})", t,
                                                 obs.num_visible, sensor.lossDetail())};
    } else if (!tracked && !obs.visible[controlled]) {
      stop = StopEvent{Status::Lost, fmt::format("the controlled point left the view at t = {:.1f} s", t)};
    } else {
      std::optional<StageTimer> timer(std::in_place, prof, Stage::Estimate);
      md.clear();
      mc.clear();
      for (std::size_t i = 0; i < obs.size(); ++i)
        if (obs.visible[i]) md.push_back(obs.m_star[i]), mc.push_back(obs.m[i]);
      const auto est = estimator.estimate(md, mc, obs.m_star[controlled], obs.m[controlled], ransac_rng);
      timer.emplace(prof, Stage::Control);
      if (!est) {
        stop = StopEvent{Status::Lost, fmt::format("homography estimation failed at t = {:.1f} s: {}", t, est.message())};
      } else {
        const auto cmd = updateLaw({.obs = obs,
                                    .est = &*est,
                                    .position_error_W = position_error,
                                    .velocity_W = plant.velocityW(),
                                    .dstar_factor = af.dstar_factor});
        if (cmd && !*cmd) no_command = std::string(cmd->message());
        if (controller.needs().decomposition())
          wMc_estimated = poseFromEta(sc.eta0) * stationDisplacement(est->motion, ctl.dstar);
        if (cmd && *cmd) {
          control = **cmd;
          hold.fresh(control);
        }
      }
    }
    if (no_command) stop = StopEvent{Status::Lost, fmt::format("no command at t = {:.1f} s: {}", t, *no_command)};
    std::optional<StageTimer> timer(std::in_place, prof, Stage::Control);
    const vehicle::AllocatedCommand thrust = law_output == vehicle::DemandKind::BodyWrench
                                                 ? allocator->commandWrench(control.wrench)
                                                 : allocator->command(control.demand);
    ++periods;
    pending.push_back({thrust.U, control.wrench});
    const Command acting = pending.front();  // the command of `delay` periods ago acts now
    pending.pop_front();
    // The thrusters' commands for the next h seconds: the law's, or its wrench with the inner
    // loop's roll and pitch (one call per inner step).
    const double T = plant.nextPeriod(af.jitter);
    const int steps = hold_loop ? hold_loop->steps(T) : 1;
    auto commandNow = [&] {
      vehicle::ThrusterVector U =
          hold_loop ? allocator->commandWrench(hold_loop->apply(acting.wrench, plant.state(), T / steps)).U : acting.U;
      if (af.thruster_stuck) U[0] = *af.thruster_stuck;  // the port thruster
      return U;
    };
    vehicle::ThrusterVector U = commandNow();
    saturated_periods += allocator->atLimit(hold_loop ? U : thrust.U);
    if (options.on_period)
      options.on_period({.t_s = t, .fault = af.any, .fresh_measurement = fresh, .e = control.e,
                         .integral = control.integral, .U = U});

    timer.emplace(prof, Stage::Write);
    const TimeseriesRow row{.t_s = t,
                            .eta = state.eta,
                            .nu = state.nu,
                            .U = U,
                            .e = control.e,
                            .n_features = obs.num_visible,
                            .fault = af.any,
                            .fresh_measurement = fresh,
                            .current_W = current_W,
                            .no_estimate = no_estimate != geometry::NoEstimateReason::None,
                            .no_estimate_reason = static_cast<int>(no_estimate),
                            .features_reacquired = reacquired,
                            .relocalised = relocalised};
    if (options.on_row) options.on_row(row, obs);
    if (folder) {
      timeseriesValues(row, folder->row);
      folder->timeseries.row(folder->row);
      for (std::size_t i = 0; i < obs.size(); ++i) folder->features.row(featuresValues(t, obs, i));
      if (folder->video && seen) folder->video->add(sensor.images()->frame(), obs);
      if (folder->mcap)
        folder->mcap->add({.row = &row, .obs = seen ? &obs : nullptr, .wMc_estimated = wMc_estimated,
                           .image = seen && sensor.images() ? &sensor.images()->frame() : nullptr});
      if (t >= next_flush) {
        folder->timeseries.flush();
        folder->features.flush();
        next_flush += 1.0;
      }
    }
    timer.emplace(prof, Stage::Integrate);
    // t is a sum of periods: allow its rounding (about n x eps x t, 1e-6 s after 10 h at 0.2 s).
    if (stop || t + T > sc.duration * (1.0 + 1e-9) + 1e-9) break;

    // Plant: one control period under the held thrust, or its inner steps under the attitude hold.
    for (int k = 0; k < steps && !stop; ++k) {
      if (k > 0) U = commandNow();
      if (auto failure = plant.advance(U, current_W, T / steps))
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
    if (stop) record(t, next.eta, current_W);
    timer.reset();
    if (options.progress && t >= next_progress) {
      options.progress(t, sc.duration);
      next_progress += 1.0;
    }
  }

  if (prof) {
    profile.periods = periods;
    profile.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop0).count();
    double staged = 0.0;
    for (double s : profile.seconds) staged += s;
    profile.seconds[static_cast<std::size_t>(Stage::Other)] = std::max(0.0, profile.total_s - staged);
    options.profile->add(profile);
  }
  Outcome o = outcome.finish(stop);
  o.saturated_fraction = periods > 0 ? static_cast<double>(saturated_periods) / static_cast<double>(periods) : 0.0;
  o.no_estimate_periods = no_estimate_periods;
  o.relocalisations = relocalisations;
  o.features_reacquired = features_reacquired;
  if (traj) traj->min_features = o.min_features;
  o.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  o.realtime_factor = o.wall_time_s > 0 ? o.sim_time_s / o.wall_time_s : 0.0;
  if (folder) {
    folder->timeseries.close();
    folder->features.close();
    if (folder->video) folder->video->close();
    if (folder->mcap) folder->mcap->close();
    io::writeFileAtomically(*options.out_dir / "summary.json", summaryJson(o, sc.name));
  }
  return o;
}

}  // namespace seahold::sim
