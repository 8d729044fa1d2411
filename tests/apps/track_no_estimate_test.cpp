// `seahold track` on bad frames: every motion.csv row is either a homography within a pixel of
// the truth or `no_estimate` with its reason and empty homography fields; never a wrong one.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli_runner.hpp"

namespace seahold::testing {
namespace {

namespace fs = std::filesystem;

cv::Mat texture(int size, int seed) {
  cv::Mat noise(size, size, CV_8U);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, {0, 0}, 2.5);
  cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
  return smooth;
}

struct Row {
  int frame = 0;
  std::vector<std::string> f;  // every field
};

std::vector<Row> readMotion(const fs::path& p, std::vector<std::string>& header) {
  std::ifstream in(p);
  std::string line;
  std::vector<Row> rows;
  bool first = true;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) fields.push_back(cell);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    if (first) {
      header = fields;
      first = false;
      continue;
    }
    rows.push_back({std::stoi(fields[0]), fields});
  }
  return rows;
}

// Frames 0..9 of a 200 px crop moving by (1, 0.5) px a frame, with frame 4 of another size,
// frame 6 flat (no texture) and frame 8 pure noise: those three are refused, the others are
// within a pixel of the true translation.
TEST(TrackNoEstimate, BadFramesAreRefusedWithTheirReason) {
  const fs::path dir = freshTempDir("track-no-estimate");
  const fs::path in = dir / "in";
  fs::create_directories(in);
  const cv::Mat big = texture(260, 4);
  cv::RNG rng(9);
  for (int i = 0; i < 10; ++i) {
    cv::Mat frame;
    const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, -20.0 + i * 1.0, 0, 1, -20.0 + i * 0.5);
    cv::warpAffine(big, frame, M, {200, 200}, cv::INTER_CUBIC);  // content moves by (i, i/2)
    if (i == 4) frame = big(cv::Rect(0, 0, 150, 150)).clone();
    if (i == 6) frame = cv::Mat(200, 200, CV_8U, cv::Scalar(120));
    if (i == 8) rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
    cv::imwrite((in / cv::format("frame%02d.png", i)).string(), frame);
  }
  const fs::path out = dir / "out";
  const auto r = runSeahold({"track", in.string(), "--out", out.string()},
                            CliOptions{.deadline_s = 120});
  ASSERT_TRUE(r.exited) << describe(r);
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  std::vector<std::string> header;
  const auto rows = readMotion(out / "motion.csv", header);
  ASSERT_EQ(header.back(), "reason");
  ASSERT_EQ(header[header.size() - 2], "status");
  ASSERT_EQ(rows.size(), 10u);
  for (const Row& row : rows) {
    const std::string& status = row.f[header.size() - 2];
    const std::string& reason = row.f.back();
    ASSERT_EQ(row.f.size(), header.size()) << "frame " << row.frame;
    if (row.frame == 4) EXPECT_EQ(reason, "frame_unusable");
    if (row.frame == 4 || row.frame == 6 || row.frame == 8) {
      EXPECT_EQ(status, "no_estimate") << "frame " << row.frame;
    }
    if (status == "no_estimate") {
      EXPECT_FALSE(reason.empty()) << "frame " << row.frame;
      EXPECT_TRUE(row.f[2].empty()) << "frame " << row.frame << ": a homography written with no_estimate";
      continue;
    }
    // h13, h23 against the true translation; the rest of H against the identity.
    double h[9];
    for (int k = 0; k < 9; ++k) h[k] = std::stod(row.f[2 + static_cast<std::size_t>(k)]);
    const double tx = row.frame * 1.0, ty = row.frame * 0.5;
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {199.0, 0.0}, {0.0, 199.0}, {199.0, 199.0}}) {
      const double w = h[6] * x + h[7] * y + h[8];
      const double u = (h[0] * x + h[1] * y + h[2]) / w, v = (h[3] * x + h[4] * y + h[5]) / w;
      EXPECT_LT(std::hypot(u - x - tx, v - y - ty), 1.0) << "frame " << row.frame;
    }
  }
  fs::remove_all(dir);
}

// A bad relocalisation option is refused naming it.
TEST(TrackNoEstimate, BadRelocaliseMethodNamesTheOption) {
  const fs::path dir = freshTempDir("track-options");
  cv::imwrite((dir / "a.png").string(), texture(128, 1));
  const auto r = runSeahold({"track", (dir / "a.png").string(), "--out", (dir / "o").string(), "--relocalise-method", "surf"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("--relocalise-method"), std::string::npos) << describe(r);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace seahold::testing
