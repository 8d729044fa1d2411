#include "seahold/rig/rig_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>

namespace seahold::rig {
namespace {

RigParams validRig() {
  RigParams p;
  for (AxisParams* a : {&p.x, &p.y, &p.z}) a->stroke_m = 3.0;
  p.x.name = "X";
  p.y.name = "Y";
  p.z.name = "Z";
  p.emulation.start_R = Vec3(1.5, 1.5, 0.1);
  return p;
}

TEST(RigParams, EncoderResolutionIsTravelPerCount) {
  AxisParams a;
  a.travel_per_rev_m = 0.1;
  a.encoder_counts_per_rev = 2000;  // 500 lines, 2 channels, x4 decoding
  EXPECT_DOUBLE_EQ(a.encoderResolution(), 5e-5);
}

TEST(RigParams, DefaultsPutTheStartOutsideTheOneMetreStrokes) {
  // The placeholders are neutral: a 1 m stroke cannot hold the portal's start (1.925, 1.385, 0.15).
  EXPECT_FALSE(AxisParams{}.validate());
  EXPECT_FALSE(EmulationParams{}.validate());
  const auto problem = RigParams{}.validate();
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->key, "emulation.start_m");
  EXPECT_EQ(problem->value, "1.925");
  EXPECT_EQ(problem->expected, "a position inside the X stroke [0, 1] m");
  EXPECT_FALSE(validRig().validate());
}

struct Case {
  const char* key;
  std::function<void(RigParams&)> spoil;
  const char* value;
  const char* expected;
};

TEST(RigParams, EachBadValueIsNamedByItsKey) {
  const Case cases[] = {
      {"axes.x.stroke_m", [](RigParams& p) { p.x.stroke_m = 0.0; }, "0", "a finite number > 0"},
      {"axes.y.step_m", [](RigParams& p) { p.y.step_m = -1e-4; }, "-0.0001", "a finite number > 0"},
      {"axes.z.travel_per_rev_m", [](RigParams& p) { p.z.travel_per_rev_m = NAN; }, "nan", "a finite number > 0"},
      {"axes.x.encoder_counts_per_rev", [](RigParams& p) { p.x.encoder_counts_per_rev = 0; }, "0", "an integer > 0"},
      {"axes.y.max_speed_mps", [](RigParams& p) { p.y.max_speed_mps = INFINITY; }, "inf", "a finite number > 0"},
      {"axes.z.acceleration_mps2", [](RigParams& p) { p.z.acceleration_mps2 = 0.0; }, "0", "a finite number > 0"},
      {"axes.x.deceleration_mps2", [](RigParams& p) { p.x.deceleration_mps2 = -2.0; }, "-2", "a finite number > 0"},
      {"axes.y.damping_ratio", [](RigParams& p) { p.y.damping_ratio = 0.0; }, "0", "a finite number > 0"},
      {"axes.z.slack_m", [](RigParams& p) { p.z.slack_m = -1e-3; }, "-0.001", "a finite number >= 0"},
      {"axes.x.free_damping_per_s", [](RigParams& p) { p.x.free_damping_per_s = -1; }, "-1", "a finite number >= 0"},
      {"axes.y.miss_probability", [](RigParams& p) { p.y.miss_probability = 1.5; }, "1.5", "a number in [0, 1]"},
      {"axes.z.max_missed_steps", [](RigParams& p) { p.z.max_missed_steps = -1; }, "-1", "an integer >= 0"},
      {"physics_step_s", [](RigParams& p) { p.physics_step_s = 0.0; }, "0", "a finite number > 0"},
      {"physics_step_s", [](RigParams& p) { p.physics_step_s = 2e-3; }, "0.002", "at most 0.001 s"},
      {"emulation.T_vs_s", [](RigParams& p) { p.emulation.T_vs_s = 0.0; }, "0", "a finite number > 0"},
      {"emulation.inner_steps", [](RigParams& p) { p.emulation.inner_steps = 0; }, "0", "an integer >= 1"},
      {"emulation.inner_step_s", [](RigParams& p) { p.emulation.inner_step_s = -1; }, "-1", "a finite number > 0"},
      {"emulation.K_ix", [](RigParams& p) { p.emulation.K_ix = -1; }, "-1", "a finite number >= 0"},
      {"emulation.K_iy", [](RigParams& p) { p.emulation.K_iy = NAN; }, "nan", "a finite number >= 0"},
      {"emulation.jitter.mean_s", [](RigParams& p) { p.emulation.jitter.mean_s = 0; }, "0", "a finite number > 0"},
      {"emulation.jitter.sd_s", [](RigParams& p) { p.emulation.jitter.sd_s = -0.1; }, "-0.1", "a finite number >= 0"},
      {"emulation.start_m", [](RigParams& p) { p.emulation.start_R.y() = -0.01; }, "-0.01",
       "a position inside the Y stroke [0, 3] m"},
      {"emulation.start_m", [](RigParams& p) { p.emulation.start_R.z() = 3.5; }, "3.5",
       "a position inside the Z stroke [0, 3] m"},
  };
  for (const Case& c : cases) {
    RigParams p = validRig();
    c.spoil(p);
    const auto problem = p.validate();
    ASSERT_TRUE(problem) << c.key;
    EXPECT_EQ(problem->key, c.key);
    EXPECT_EQ(problem->value, c.value) << c.key;
    EXPECT_EQ(problem->expected, c.expected) << c.key;
    std::ostringstream message;
    message << c.key << " = " << c.value << ": expected " << c.expected;
    EXPECT_EQ(problem->message(), message.str());
  }
}

TEST(RigParams, TheCouplingMustBeResolvedByThePhysicsStep) {
  // Semi-implicit Euler on x'' = -w^2 x is stable for w h < 2; accuracy asks w h <= 0.1.
  RigParams p = validRig();
  p.physics_step_s = 1e-3;
  p.y.natural_frequency_radps = 100.0;  // w h = 0.1: accepted
  EXPECT_FALSE(p.validate());
  p.y.natural_frequency_radps = 100.5;
  const auto problem = p.validate();
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->key, "axes.y.natural_frequency_radps");
  EXPECT_EQ(problem->expected, "omega_n * physics_step_s <= 0.1 (omega_n <= 100)");
}

}  // namespace
}  // namespace seahold::rig
