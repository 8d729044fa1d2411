// Chapter 5 reproduction, quick mode: files written, a static camera measures no motion, and a
// slow camera is tracked longer than a fast one (T2, T4).
#include "seahold/experiments/ch5.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

namespace seahold::experiments {
namespace {

namespace fs = std::filesystem;

class Ch5Quick : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = new fs::path(fs::temp_directory_path() / fs::path("seahold_ch5_test_" + std::to_string(::getpid())));
    fs::remove_all(*out_);
    report_ = new Ch5Report(reproduceCh5(Ch5Options{.out_dir = *out_, .quick = true}));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*out_);
    delete report_;
    delete out_;
  }
  static fs::path* out_;
  static Ch5Report* report_;
};

fs::path* Ch5Quick::out_ = nullptr;
Ch5Report* Ch5Quick::report_ = nullptr;

TEST_F(Ch5Quick, WritesItsFiles) {
  for (const char* name : {"interframe.csv", "interframe_summary.csv", "window_size.csv", "window_size_summary.csv",
                           "static_consistency.csv", "illumination.csv", "timing.csv"})
    EXPECT_TRUE(fs::exists(*out_ / "ch5" / name)) << name;
  const fs::path md = *out_ / "reproduction-ch5.md";
  ASSERT_TRUE(fs::exists(md));
  std::ifstream in(md);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), report_->markdown);
  EXPECT_EQ(report_->markdown.rfind("## Chapter 5: ", 0), 0u);
  EXPECT_NE(report_->markdown.find("figures/ch5_features_vs_time.png"), std::string::npos);
  EXPECT_NE(report_->markdown.find("figures/ch5_window_size.png"), std::string::npos);
  EXPECT_FALSE(report_->brief.empty());
}

TEST_F(Ch5Quick, StaticCameraMeasuresNoMotion) {
  ASSERT_FALSE(report_->consistency.empty());
  for (const auto& r : report_->consistency) {
    EXPECT_GT(r.samples, 0) << r.scene;
    EXPECT_LT(std::abs(r.mean_u_px), 0.05) << r.scene;
    EXPECT_LT(std::abs(r.mean_v_px), 0.05) << r.scene;
    EXPECT_GT(r.sd_u_px, 0.0) << r.scene;  // sensor noise moves the estimate a little
  }
  for (const auto& r : report_->illumination) EXPECT_LT(std::abs(r.mean_u_px), 0.05) << r.lamp_percent;
}

TEST_F(Ch5Quick, SlowCameraTrackedLongerThanFastOne) {
  const Ch5MotionRun* slow = nullptr;
  const Ch5MotionRun* fast = nullptr;
  const Ch5MotionRun* fastest = nullptr;
  for (const auto& r : report_->motion) {
    if (r.levels != 1) continue;
    if (std::abs(r.speed_m_s - 0.01) < 1e-12) slow = &r;
    if (std::abs(r.speed_m_s - 0.05) < 1e-12) fast = &r;
    if (std::abs(r.speed_m_s - 0.10) < 1e-12) fastest = &r;
  }
  ASSERT_NE(slow, nullptr);
  ASSERT_NE(fast, nullptr);
  ASSERT_NE(fastest, nullptr);
  // d = v / 5 Hz * 801.6 px / 1.1 m
  EXPECT_NEAR(slow->expected_displacement_px, 0.01 / 5.0 * 801.6 / 1.1, 1e-9);
  EXPECT_NEAR(fast->expected_displacement_px, 5.0 * slow->expected_displacement_px, 1e-9);
  // The tracked displacement of the slow run matches the seabed's motion in the image.
  EXPECT_NEAR(slow->measured_displacement_px, slow->expected_displacement_px, 0.1 * slow->expected_displacement_px);
  // 1 cm/s keeps at least 4 features to the end, at least as long as 5 cm/s, which loses more
  // features to tracking and keeps fewer; 10 cm/s (14.6 px a frame) falls below 4 features first.
  EXPECT_TRUE(slow->held_to_end);
  EXPECT_GE(slow->held_s, fast->held_s);
  EXPECT_GT(fast->lost_tracking, slow->lost_tracking);
  EXPECT_GT(slow->n_final, fast->n_final);
  EXPECT_GT(slow->held_s, fastest->held_s);
}

TEST_F(Ch5Quick, WindowRunsMeasureSmallErrorsAtLowSpeed) {
  ASSERT_EQ(report_->windows.size(), 10u);
  for (const auto& r : report_->windows) {
    EXPECT_GE(r.n_final, 4) << r.window;
    EXPECT_LT(r.rms_error_px, 1.0) << r.window;
    EXPECT_GT(r.integral_normalised, 0.0);
    EXPECT_LE(r.integral_normalised, 1.0 + 1e-12);
  }
}

}  // namespace
}  // namespace seahold::experiments
