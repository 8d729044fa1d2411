// The BlueROV2 Heavy held by its camera: the fully actuated 2 1/2 D law (2.5d-6dof) through the
// wrench allocator, on ideal points and on rendered images.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "seahold/io/vehicle_file.hpp"
#include "seahold/sim/run.hpp"
#include "seahold/vehicle/fossen_capacity.hpp"

namespace seahold::sim {
namespace {

io::Scenario preset(const std::string& name, std::vector<std::string> sets = {}) {
  return io::loadScenario({.preset = name, .sets = std::move(sets)});
}

// Ideal points, the preset's current (-0.2, -0.1, -0.1) m/s: the integral holds the drag, and
// roll and pitch are controlled, so the station is held without the A9 offset: on station
// (A4: the final-window mean within 1 cm) and level.
TEST(FullyActuated, BlueRov2HoldsOnPointsUnderTheDefaultCurrent) {
  const Outcome o = runScenario(preset("bluerov2-points"));
  ASSERT_EQ(o.status, Status::Held) << o.stop_reason;
  EXPECT_TRUE(o.on_station);
  EXPECT_LT(o.final_position_error_m.value().norm(), 0.01);
  EXPECT_LT(o.final_orientation_error_deg.value().norm(), 0.5);
}

// Half the static surge capacity (vehicle/fossen_capacity.hpp), against the nose: held on station.
TEST(FullyActuated, BlueRov2HoldsOnPointsAtHalfItsSurgeCapacity) {
  const io::Scenario base = preset("bluerov2-points");
  const auto model = io::loadScenarioVehicle(base);
  const auto capacity = vehicle::fossenCurrentCapacity(dynamic_cast<const vehicle::FossenModel&>(*model).params());
  ASSERT_TRUE(capacity.has_value());
  double surge = 0.0;
  for (const auto& c : *capacity)
    if (c.dof == 0 && c.sign < 0) surge = c.speed_mps;
  ASSERT_GT(surge, 0.3);
  const Outcome o = runScenario(preset("bluerov2-points", {fmt::format("current=[{},0,0]", -0.5 * surge)}));
  ASSERT_EQ(o.status, Status::Held) << o.stop_reason;
  EXPECT_TRUE(o.on_station);
}

// Rendered gravel and the tracker in the loop, cut to 120 s and judged over its last 40 s
// (the settling takes about 45 s): held on station, the tracker keeping its features.
TEST(FullyActuated, BlueRov2HoldsOnImagesInAShortRun) {
  const Outcome o = runScenario(preset("bluerov2-2.5d-images", {"duration=120", "settle_window=40"}));
  ASSERT_EQ(o.status, Status::Held) << o.stop_reason;
  EXPECT_TRUE(o.on_station);
  EXPECT_GE(o.min_features, 20);
}

}  // namespace
}  // namespace seahold::sim
