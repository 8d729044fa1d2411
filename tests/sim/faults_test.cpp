#include "seahold/sim/fault_schedule.hpp"
#include "seahold/sim/run.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "seahold/core/error.hpp"

namespace seahold::sim {
namespace {

io::Scenario preset(const std::string& name, std::vector<std::string> sets = {}) {
  return io::loadScenario({.preset = name, .sets = std::move(sets)});
}

std::vector<PeriodRecord> recordRun(const io::Scenario& sc, Outcome* outcome = nullptr) {
  std::vector<PeriodRecord> records;
  const Outcome o = runScenario(sc, {.on_period = [&](const PeriodRecord& r) { records.push_back(r); }});
  if (outcome) *outcome = o;
  return records;
}

TEST(FaultSchedule, ActiveOnlyInsideItsWindow) {
  const FaultSchedule s({{.type = io::FaultType::Occluder, .start_s = 10, .duration_s = 4, .severity = 0.2},
                         {.type = io::FaultType::Dstar, .start_s = 12, .duration_s = 1, .severity = 1.5}});
  EXPECT_FALSE(s.at(9.99).any);
  const ActiveFaults a = s.at(11.0);
  EXPECT_TRUE(a.any);
  EXPECT_DOUBLE_EQ(*a.occluder_area, 0.2);
  EXPECT_DOUBLE_EQ(a.occluder_phase, 0.25);
  EXPECT_DOUBLE_EQ(a.dstar_factor, 1.0);
  EXPECT_DOUBLE_EQ(s.at(12.5).dstar_factor, 1.5);
  EXPECT_FALSE(s.at(14.0).any);
}

TEST(FaultSchedule, MiscalibratedScalesFocalLengthsAndPrincipalPoint) {
  const camera::Intrinsics K;
  const camera::Intrinsics E = miscalibrated(K, 0.05);
  EXPECT_DOUBLE_EQ(E.alpha_x, 1.05 * K.alpha_x);
  EXPECT_DOUBLE_EQ(E.alpha_y, 1.05 * K.alpha_y);
  EXPECT_DOUBLE_EQ(E.x0, 1.05 * K.x0);
  EXPECT_DOUBLE_EQ(E.y0, 1.05 * K.y0);
  EXPECT_EQ(E.width, K.width);
}

TEST(Faults, DroppedFramesHoldTheCommandAndLeaveThePidAlone) {
  Outcome o;
  const auto rec = recordRun(preset("ch6-run1", {"faults=[{type: dropped_frames, start: 60, duration: 10}]"}), &o);
  EXPECT_EQ(o.status, Status::Held) << o.stop_reason;
  int dropped = 0;
  for (std::size_t k = 1; k < rec.size(); ++k) {
    EXPECT_EQ(rec[k].fault, rec[k].t_s >= 60.0 - 1e-9 && rec[k].t_s < 70.0 - 1e-9) << rec[k].t_s;
    if (rec[k].fresh_measurement) continue;
    ++dropped;
    EXPECT_TRUE(rec[k].fault) << rec[k].t_s;
    // No garbage integrated: the integral and the task are those of the last fresh period.
    EXPECT_EQ(rec[k].integral, rec[k - 1].integral) << rec[k].t_s;
    EXPECT_EQ(rec[k].e, rec[k - 1].e) << rec[k].t_s;
  }
  EXPECT_EQ(dropped, 50);  // 10 s at T_s = 0.2 s
  // The PID moves again once images return.
  const auto after = std::find_if(rec.begin(), rec.end(), [](const PeriodRecord& r) { return r.t_s > 70.1; });
  ASSERT_NE(after, rec.end());
  EXPECT_TRUE(after->fresh_measurement);
  EXPECT_NE(after->integral, (after - 1)->integral);
  EXPECT_LT(o.final_position_error_m.value().norm(), 0.06);
}

TEST(Faults, FrozenCameraIsNoticedAsNoNewMeasurement) {
  Outcome o;
  const auto rec = recordRun(preset("ch6-run1", {"faults=[{type: frozen_camera, start: 60, duration: 10}]",
                                                  "duration=200"}),
                             &o);
  int stale = 0;
  for (std::size_t k = 1; k < rec.size(); ++k)
    if (!rec[k].fresh_measurement) {
      ++stale;
      EXPECT_EQ(rec[k].integral, rec[k - 1].integral);
    }
  // The camera repeats the frame of t = 59.8 s from t = 60 s on: 50 periods without news.
  EXPECT_EQ(stale, 50);
  EXPECT_NE(o.status, Status::Diverged) << o.stop_reason;
}

TEST(Faults, PortThrusterStuckAtZeroOnRun1IsReported) {
  Outcome o;
  const auto rec = recordRun(preset("ch6-run1", {"faults=[{type: thruster_stuck, start: 0, duration: 600, severity: 0}]"}), &o);
  for (const PeriodRecord& r : rec) EXPECT_EQ(r.U[0], 0.0) << r.t_s;
  const Outcome nominal = runScenario(preset("ch6-run1"));
  // The starboard thruster and the vertical ones still hold it (run 1's current is weak), but
  // off station: the outcome reports the loss of a thruster as a larger residual and excursion.
  EXPECT_EQ(o.status, Status::Held) << o.stop_reason;
  EXPECT_GT(o.final_position_error_m.value().norm(), 2.0 * nominal.final_position_error_m.value().norm());
  EXPECT_GT(o.max_excursion_m, nominal.max_excursion_m);
}

TEST(Faults, CalibrationErrorOfFivePercentStillHoldsRun1) {
  const Outcome o = runScenario(preset("ch6-run1", {"faults=[{type: calibration, start: 0, duration: 600, severity: 0.05}]"}));
  EXPECT_EQ(o.status, Status::Held) << o.stop_reason;
  EXPECT_LT(o.max_excursion_m, 0.5);
}

TEST(Faults, JitterChangesThePeriodOfTheVehiclePlant) {
  const auto rec = recordRun(preset("ch6-run1", {"faults=[{type: jitter, start: 0, duration: 50}]", "duration=100"}));
  double longest = 0.0, shortest = 1.0;
  for (std::size_t k = 1; k < rec.size(); ++k) {
    const double T = rec[k].t_s - rec[k - 1].t_s;
    if (rec[k - 1].t_s < 50.0) longest = std::max(longest, T), shortest = std::min(shortest, T);
    else EXPECT_NEAR(T, 0.2, 1e-9);
  }
  EXPECT_GT(longest, 0.35);   // mean 213 ms, s.d. 115 ms over 230 periods
  EXPECT_LT(shortest, 0.1);
}

TEST(Faults, MalformedFaultsAreRefusedWithTheKey) {
  auto key = [](const std::string& set) {
    try {
      io::loadScenario({.preset = "ch6-run1", .sets = {set}});
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(key("faults=[{type: gremlin, start: 0, duration: 1}]"), "faults.0.type");
  EXPECT_EQ(key("faults=[{type: jitter, start: 0, duration: -1}]"), "faults.0.duration");
  EXPECT_EQ(key("faults=[{type: jitter, start: 0, duration: 1, severity: .nan}]"), "faults.0.severity");
}

}  // namespace
}  // namespace seahold::sim
