#include "seahold/sim/fault_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace seahold::sim {
namespace {

using io::Fault;
using io::FaultType;

TEST(FaultSchedule, WindowIsHalfOpenStartIncludedEndExcluded) {
  const FaultSchedule s({{.type = FaultType::Lamp, .start_s = 10.0, .duration_s = 2.5, .severity = 0.3}});
  EXPECT_FALSE(s.at(std::nextafter(10.0, 0.0)).any);
  EXPECT_TRUE(s.at(10.0).any);
  EXPECT_TRUE(s.at(std::nextafter(12.5, 0.0)).any);
  EXPECT_FALSE(s.at(12.5).any);
  EXPECT_FALSE(s.empty());
  EXPECT_TRUE(FaultSchedule({}).empty());
  EXPECT_FALSE(FaultSchedule({}).at(0.0).any);
  // A zero-length fault never acts.
  const FaultSchedule zero({{.type = FaultType::DroppedFrames, .start_s = 5.0, .duration_s = 0.0}});
  EXPECT_FALSE(zero.at(5.0).any);
}

TEST(FaultSchedule, EachTypeSetsOnlyItsOwnField) {
  const FaultType types[] = {FaultType::DroppedFrames, FaultType::FrozenCamera, FaultType::Jitter,
                             FaultType::Lamp,          FaultType::Occluder,     FaultType::MarineSnow,
                             FaultType::ThrusterStuck, FaultType::Calibration,  FaultType::Dstar};
  for (FaultType t : types) {
    const ActiveFaults a = FaultSchedule({{.type = t, .start_s = 0, .duration_s = 1, .severity = 0.4}}).at(0.5);
    EXPECT_TRUE(a.any);
    EXPECT_EQ(a.dropped_frame, t == FaultType::DroppedFrames);
    EXPECT_EQ(a.frozen_camera, t == FaultType::FrozenCamera);
    EXPECT_EQ(a.jitter.has_value(), t == FaultType::Jitter);
    EXPECT_EQ(a.lamp.has_value(), t == FaultType::Lamp);
    EXPECT_EQ(a.occluder_area.has_value(), t == FaultType::Occluder);
    EXPECT_EQ(a.marine_snow.has_value(), t == FaultType::MarineSnow);
    EXPECT_EQ(a.thruster_stuck.has_value(), t == FaultType::ThrusterStuck);
    EXPECT_EQ(a.calibration.has_value(), t == FaultType::Calibration);
    EXPECT_EQ(a.dstar_factor, t == FaultType::Dstar ? 0.4 : 1.0);
    for (const auto* v : {&a.jitter, &a.lamp, &a.occluder_area, &a.marine_snow, &a.thruster_stuck, &a.calibration}) {
      if (v->has_value()) {
        EXPECT_EQ(**v, 0.4);
      }
    }
  }
}

TEST(FaultSchedule, OverlappingFaultsOfOneTypeTheLaterInTheListWins) {
  const FaultSchedule s({{.type = FaultType::Lamp, .start_s = 0, .duration_s = 10, .severity = 0.5},
                         {.type = FaultType::Lamp, .start_s = 4, .duration_s = 2, .severity = 0.1},
                         {.type = FaultType::ThrusterStuck, .start_s = 5, .duration_s = 10, .severity = -1.0}});
  EXPECT_EQ(*s.at(3.0).lamp, 0.5);
  EXPECT_EQ(*s.at(4.0).lamp, 0.1);   // the second overrides while both are active
  EXPECT_EQ(*s.at(6.0).lamp, 0.5);   // and the first is back once it ends
  // Different types overlap freely.
  const ActiveFaults both = s.at(5.5);
  EXPECT_EQ(*both.lamp, 0.1);
  EXPECT_EQ(*both.thruster_stuck, -1.0);
  EXPECT_FALSE(s.at(12.0).lamp);
  EXPECT_EQ(*s.at(12.0).thruster_stuck, -1.0);
}

TEST(FaultSchedule, OccluderPhaseRunsLinearlyFromZeroToOne) {
  const FaultSchedule s({{.type = FaultType::Occluder, .start_s = 20, .duration_s = 8, .severity = 0.1}});
  for (double t : {20.0, 21.0, 24.0, 27.9}) EXPECT_NEAR(s.at(t).occluder_phase, (t - 20.0) / 8.0, 1e-15) << t;
  EXPECT_LT(s.at(std::nextafter(28.0, 0.0)).occluder_phase, 1.0);
}

TEST(Miscalibrated, ScalesEveryPixelAboutTheImageOrigin) {
  // With zero skew, alpha and x0 both x (1 + e) give p' = (1 + e) A m: the believed image is the
  // true one scaled about pixel (0, 0).
  camera::Intrinsics K;
  const double e = -0.07;
  const camera::Intrinsics E = miscalibrated(K, e);
  for (const Vec2& m : {Vec2(0, 0), Vec2(0.2, -0.1), Vec2(-0.3, 0.25)})
    EXPECT_LT((camera::pixelFromNormalised(E, m) - (1 + e) * camera::pixelFromNormalised(K, m)).norm(), 1e-12);
  EXPECT_EQ(E.width, K.width);
  EXPECT_EQ(E.height, K.height);
  // The skew is kept as it was, so with skew the image is no longer a pure scaling.
  K.skew = 5.0;
  const camera::Intrinsics S = miscalibrated(K, e);
  EXPECT_EQ(S.skew, 5.0);
  const Vec2 m(0.0, 0.2);
  EXPECT_NEAR((camera::pixelFromNormalised(S, m) - (1 + e) * camera::pixelFromNormalised(K, m)).x(),
              -e * 5.0 * 0.2, 1e-12);
  EXPECT_EQ(miscalibrated(K, 0.0).alpha_x, K.alpha_x);
}

}  // namespace
}  // namespace seahold::sim
