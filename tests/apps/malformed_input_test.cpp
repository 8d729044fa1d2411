// CLI-level refusals: a malformed scenario (file or --set) ends `seahold run` with exit code 2
// and a message that names the offending key; hostile images and videos given to
// `seahold track` end with a clear message (exit 2) or a recorded end (exit 0 with outputs),
// never with a signal or a hang.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using seahold::testing::CliOptions;
using seahold::testing::describe;
using seahold::testing::freshTempDir;
using seahold::testing::runSeahold;

namespace {

struct Malformed {
  const char* name;
  const char* yaml;  ///< the scenario file
  const char* key;   ///< must appear in the message
};

const Malformed kMalformed[] = {
    {"unknown_key", "curent: [-0.2, -0.1, -0.1]\n", "curent"},
    {"wrong_type", "duration: ten minutes\n", "duration"},
    {"nan", "control:\n  Ts: .nan\n", "control.Ts"},
    {"infinite", "current: [.inf, 0, 0]\n", "current"},
    {"negative_period", "control:\n  Ts: -0.2\n", "control.Ts"},
    {"missing_vehicle", "vehicle: /nonexistent/vehicle.yaml\n", "vehicle"},
    {"three_points", "target:\n  points: [[0, 0, 3], [1, 0, 3], [0, 1, 3]]\n", "target.points"},
    {"list_for_scalar", "control:\n  lambda: [1, 2]\n", "control.lambda"},
    {"map_for_list", "current: {x: 1}\n", "current"},
    {"unknown_preset", "preset: ch99\n", "preset"},
    {"bad_scheme", "control:\n  scheme: pid-of-doom\n", "control.scheme"},
};

class MalformedScenario : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedScenario, ExitCode2AndTheKeyIsNamed) {
  const Malformed& m = GetParam();
  const fs::path dir = freshTempDir(std::string("malformed-") + m.name);
  const fs::path file = dir / "scenario.yaml";
  std::ofstream(file) << m.yaml;
  const auto r = runSeahold({"run", file.string(), "--out", (dir / "out").string()});
  ASSERT_TRUE(r.exited) << describe(r);
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find(m.key), std::string::npos) << "the message should name " << m.key << "\n" << describe(r);
  EXPECT_FALSE(fs::exists(dir / "out" / "timeseries.csv"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cli, MalformedScenario, ::testing::ValuesIn(kMalformed),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(MalformedSet, ExitCode2AndTheKeyIsNamed) {
  const fs::path dir = freshTempDir("malformed-set");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"control.Ts", "control.Ts"},            // no '='
      {"current.7=1", "current.7"},            // index out of range
      {"control.Ts=-1", "control.Ts"},         // negative period
      {"noise.sigma_pix=.nan", "noise.sigma_pix"},
      {"nosuchkey=1", "nosuchkey"},
      {"current=[1, 2", "current"},            // YAML syntax
  };
  for (const auto& [set, key] : cases) {
    const auto r = runSeahold({"run", "--preset", "ch6-run1", "--set", set, "--out", (dir / "out").string()});
    ASSERT_TRUE(r.exited) << set << ": " << describe(r);
    EXPECT_EQ(r.exit_code, 2) << set << ": " << describe(r);
    EXPECT_NE(r.err.find(key), std::string::npos) << set << ": the message should name " << key << "\n" << describe(r);
  }
  fs::remove_all(dir);
}

// ---- seahold track on hostile images -------------------------------------------------------

cv::Mat texture(int size, int seed) {
  cv::Mat noise(size, size, CV_8U);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, {0, 0}, 2.0);
  cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
  return smooth;
}

void truncateFile(const fs::path& p, double fraction) {
  fs::resize_file(p, static_cast<std::uintmax_t>(static_cast<double>(fs::file_size(p)) * fraction));
}

/// Writes every hostile input into dir; returns (name, path).
std::vector<std::pair<std::string, fs::path>> makeHostileInputs(const fs::path& dir) {
  std::vector<std::pair<std::string, fs::path>> in;
  fs::create_directories(dir);
  const cv::Mat base = texture(128, 1);

  cv::imwrite((dir / "good.png").string(), base);
  in.emplace_back("a good 128x128 PNG", dir / "good.png");

  cv::imwrite((dir / "truncated.png").string(), base);
  truncateFile(dir / "truncated.png", 0.5);
  in.emplace_back("a truncated PNG", dir / "truncated.png");

  cv::imwrite((dir / "truncated.jpg").string(), base);
  truncateFile(dir / "truncated.jpg", 0.5);
  in.emplace_back("a truncated JPEG", dir / "truncated.jpg");

  cv::imwrite((dir / "header_only.jpg").string(), base);
  truncateFile(dir / "header_only.jpg", 0.05);
  in.emplace_back("a JPEG cut inside its header", dir / "header_only.jpg");

  std::ofstream(dir / "empty.png").flush();
  in.emplace_back("a zero-length file", dir / "empty.png");

  std::ofstream(dir / "not_an_image.png") << "this is text, not a PNG\n";
  in.emplace_back("text named .png", dir / "not_an_image.png");

  cv::imwrite((dir / "one_pixel.png").string(), cv::Mat(1, 1, CV_8U, cv::Scalar(128)));
  in.emplace_back("a 1x1 image", dir / "one_pixel.png");

  cv::imwrite((dir / "flat.png").string(), cv::Mat(64, 64, CV_8U, cv::Scalar(90)));
  in.emplace_back("a flat image (no texture)", dir / "flat.png");

  cv::Mat wide;
  base.convertTo(wide, CV_16U, 256.0);
  cv::imwrite((dir / "sixteen_bit.png").string(), wide);
  in.emplace_back("a 16-bit PNG", dir / "sixteen_bit.png");

  cv::Mat colour;
  cv::merge(std::vector<cv::Mat>{base, 255 - base, base / 2}, colour);
  cv::imwrite((dir / "colour.png").string(), colour);
  in.emplace_back("a colour PNG", dir / "colour.png");

  cv::Mat rgba;
  cv::cvtColor(colour, rgba, cv::COLOR_BGR2BGRA);
  cv::imwrite((dir / "rgba.png").string(), rgba);
  in.emplace_back("a 4-channel PNG", dir / "rgba.png");

  const fs::path mixed = dir / "mixed_sizes";
  fs::create_directories(mixed);
  const cv::Mat big = texture(160, 2);
  for (int i = 0; i < 4; ++i) {
    cv::Mat shifted = big(cv::Rect(i, i, 128, 128)).clone();
    cv::imwrite((mixed / ("frame" + std::to_string(i) + ".png")).string(), shifted);
  }
  cv::imwrite((mixed / "frame4.png").string(), texture(96, 3));
  cv::imwrite((mixed / "frame5.png").string(), big(cv::Rect(5, 5, 128, 128)).clone());
  in.emplace_back("a folder with mixed sizes", mixed);

  const fs::path broken_folder = dir / "folder_with_broken_frame";
  fs::create_directories(broken_folder);
  for (int i = 0; i < 4; ++i)
    cv::imwrite((broken_folder / ("frame" + std::to_string(i) + ".png")).string(), big(cv::Rect(i, 0, 128, 128)).clone());
  truncateFile(broken_folder / "frame2.png", 0.3);
  in.emplace_back("a folder with a truncated frame", broken_folder);

  const fs::path no_images = dir / "no_images";
  fs::create_directories(no_images);
  std::ofstream(no_images / "readme.txt") << "nothing to see\n";
  in.emplace_back("a folder without images", no_images);

  const fs::path video = dir / "video.avi";
  {
    cv::VideoWriter w(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, {128, 128}, false);
    if (w.isOpened())
      for (int i = 0; i < 20; ++i) w.write(big(cv::Rect(i % 30, 0, 128, 128)).clone());
  }
  if (fs::exists(video) && fs::file_size(video) > 0) {
    fs::copy_file(video, dir / "corrupt.avi");
    {
      std::fstream f(dir / "corrupt.avi", std::ios::in | std::ios::out | std::ios::binary);
      const auto size = static_cast<std::streamoff>(fs::file_size(dir / "corrupt.avi"));
      cv::RNG rng(5);
      for (std::streamoff pos = size / 3; pos < size / 3 + 4000 && pos < size; ++pos) {
        f.seekp(pos);
        f.put(static_cast<char>(rng.uniform(0, 256)));
      }
    }
    in.emplace_back("an MJPEG video with corrupt frames", dir / "corrupt.avi");
    fs::copy_file(video, dir / "truncated.avi");
    truncateFile(dir / "truncated.avi", 0.6);
    in.emplace_back("a truncated video", dir / "truncated.avi");
  }
  std::ofstream(dir / "garbage.mp4") << std::string(5000, '\x5a');
  in.emplace_back("garbage named .mp4", dir / "garbage.mp4");
  return in;
}

TEST(TrackHostileInput, ClearMessageOrRecordedEndNeverACrash) {
  const fs::path dir = freshTempDir("track-hostile");
  const auto inputs = makeHostileInputs(dir / "in");
  int tried = 0;
  for (const auto& [what, path] : inputs) {
    const fs::path out = dir / ("out" + std::to_string(tried++));
    const auto r = runSeahold({"track", path.string(), "--out", out.string()}, CliOptions{.deadline_s = 60});
    ASSERT_FALSE(r.timed_out) << what << ": " << describe(r);
    ASSERT_TRUE(r.exited) << what << ": ended by a signal\n" << describe(r);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << what << ": " << describe(r);
    if (r.exit_code == 2) {
      EXPECT_NE(r.err.find("seahold: error:"), std::string::npos) << what << ": " << describe(r);
    } else if (r.exit_code == 0) {
      EXPECT_TRUE(fs::exists(out / "tracks.csv")) << what << ": " << describe(r);
      EXPECT_TRUE(fs::exists(out / "motion.csv")) << what << ": " << describe(r);
    }
    std::printf("[ track    ] %-36s exit %d  %s\n", what.c_str(), r.exit_code,
                r.exit_code == 2 ? r.err.substr(0, r.err.find('\n')).c_str() : "recorded");
  }
  std::printf("[ track    ] %d hostile inputs tried\n", tried);
  fs::remove_all(dir);
}

}  // namespace
