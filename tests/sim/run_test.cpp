#include "seahold/sim/run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace seahold::sim {
namespace {

namespace fs = std::filesystem;

io::Scenario preset(const std::string& name, std::vector<std::string> sets = {}) {
  return io::loadScenario({.preset = name, .sets = std::move(sets)});
}

TEST(ClosedLoop, Run1IsHeld) {
  const Outcome o = runScenario(preset("ch6-run1"));
  EXPECT_EQ(o.status, Status::Held) << o.stop_reason;
  EXPECT_LT(o.max_excursion_m, 0.5);
  EXPECT_EQ(o.min_features, 5);
  // A9: the station offset is d* tan(tilt): a few centimetres under this current, not metres.
  EXPECT_LT(o.final_position_error_m.value().norm(), 0.06);
}

TEST(ClosedLoop, CurrentBeyondThrustCapacityIsNotHeld) {
  const Outcome o = runScenario(preset("ch6-overpowered"));
  EXPECT_TRUE(o.status == Status::Lost || o.status == Status::Diverged) << toString(o.status);
  EXPECT_FALSE(o.on_station);
}

TEST(ClosedLoop, TiltCompensatedTaskRemovesTheStationOffsetOfRun2) {
  const Outcome thesis = runScenario(preset("ch6-run2"));
  const Outcome comp = runScenario(preset("ch6-run2-tilt-compensated"));
  ASSERT_EQ(comp.status, Status::Held) << comp.stop_reason;
  EXPECT_LT(comp.final_position_error_m.value().norm(), 0.01);  // mean over the last 100 s
  // The thesis task settles about d* tan(pitch) behind the start (A9: about -14 cm in X).
  const double pitch = thesis.final_orientation_error_deg.value().y() * M_PI / 180.0;
  EXPECT_NEAR(thesis.final_position_error_m.value().x(), -3.0 * std::tan(pitch), 0.02);
  EXPECT_LT(thesis.final_position_error_m.value().x(), -0.1);
}

TEST(ClosedLoop, NoCurrentMeansNoMotion) {
  const Outcome o = runScenario(preset("ch6-run1", {"current=[0,0,0]", "duration=100"}));
  EXPECT_EQ(o.status, Status::Held);
  EXPECT_LT(o.max_excursion_m, 0.02);  // only the 4 N net buoyancy acts
}

TEST(ClosedLoop, BoundedImageWithSlowGainsLosesFeatures) {
  // T8: with the slow surge gains the vehicle drifts ~0.6 m back and features leave a
  // 512 x 512 image; the fast gains keep all five in view.
  const Outcome slow = runScenario(preset("ch6-slow-pid-bounded"));
  EXPECT_LT(slow.min_features, 5);
  const Outcome fast = runScenario(preset("ch6-run1", {"image.bounded=true"}));
  EXPECT_EQ(fast.min_features, 5);
}

TEST(ClosedLoop, SameSeedGivesIdenticalFiles) {
  const fs::path a = fs::temp_directory_path() / "seahold-det-a", b = fs::temp_directory_path() / "seahold-det-b";
  for (const auto& d : {a, b}) {
    fs::remove_all(d);
    fs::create_directories(d);
    runScenario(preset("ch6-run2", {"noise.sigma_pix=2", "duration=60"}), {.out_dir = d});
  }
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string ta = slurp(a / "timeseries.csv");
  EXPECT_GT(ta.size(), 1000u);
  const std::string header = ta.substr(0, ta.find('\n'));
  EXPECT_TRUE(header.ends_with(",n_features,fault,fresh_measurement,no_estimate,no_estimate_reason,features_reacquired,"
                               "relocalised,current_x_mps,current_y_mps,current_z_mps")) << header;
  // No fault, a fresh measurement every period, no refusal; run 2's current (-0.6, -0.2, -0.2).
  EXPECT_NE(ta.find(",0,1,0,0,0,0,-0.6,-0.2,-0.2\n"), std::string::npos);
  EXPECT_EQ(ta, slurp(b / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(a / "summary.json"));
  EXPECT_TRUE(fs::exists(a / "scenario.yaml"));
  EXPECT_FALSE(fs::exists(a / "timeseries.csv.partial"));
}

TEST(ClosedLoop, InterruptedRunSaysSoAndKeepsItsRows) {
  const fs::path d = fs::temp_directory_path() / "seahold-interrupt";
  fs::remove_all(d);
  fs::create_directories(d);
  std::atomic<bool> stop{false};
  RunOptions opt{.out_dir = d, .stop = &stop};
  opt.progress = [&](double t, double) {
    if (t >= 10.0) stop = true;
  };
  const Outcome o = runScenario(preset("ch6-run1"), opt);
  EXPECT_EQ(o.status, Status::Interrupted);
  EXPECT_NEAR(o.sim_time_s, 10.0, 1.0);
  std::ifstream in(d / "summary.json");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("\"interrupted\""), std::string::npos);
}

// RunOptions::law replaces the scenario's law; a LawError from it ends the run with status error
// and its message, after exactly the periods that ran; on_row and on_sense see every period.
TEST(ClosedLoop, CallersLawThatFailsEndsTheRunWithStatusError) {
  struct Failing final : ControlLaw {
    int calls = 0;
    core::Result<ControlOutput> update(const LawInputs&) override {
      if (++calls == 3) throw LawError("no thrust table");
      return ControlOutput{};
    }
  };
  const LawEntry law{"failing", {.input = LawInput::DecomposedHomography},
                     [](const io::Scenario&) { return std::make_unique<Failing>(); }};
  RunOptions opt;
  opt.law = &law;
  int rows = 0, sensed = 0;
  opt.on_row = [&](const TimeseriesRow& r, const Correspondences& obs) {
    EXPECT_DOUBLE_EQ(r.t_s, 0.2 * rows);
    EXPECT_EQ(r.n_features, obs.num_visible);
    ++rows;
  };
  opt.on_sense = [&](const SensedPeriod& p) {
    EXPECT_DOUBLE_EQ(p.t_s, 0.2 * sensed);
    EXPECT_EQ(p.image, nullptr);  // ideal points: no image
    ++sensed;
  };
  const Outcome o = runScenario(preset("ch6-run1"), opt);
  EXPECT_EQ(o.status, Status::Error);
  EXPECT_EQ(toString(o.status), "error");
  EXPECT_NE(o.stop_reason.find("no thrust table"), std::string::npos) << o.stop_reason;
  EXPECT_FALSE(o.settling_time_s.has_value());
  EXPECT_EQ(o.steps, 3);
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(sensed, 3);
}

}  // namespace
}  // namespace seahold::sim
