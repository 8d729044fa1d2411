// CLI-level refusals: a malformed scenario (file or --set) ends `seahold run` with exit code 2
// and a message that names the offending key; hostile images and videos given to
// `seahold track` end with a clear message (exit 2) or a recorded end (exit 0 with outputs),
// never with a signal or a hang.
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include <sys/stat.h>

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
    // A law whose demand the vehicle's allocator does not take: the BlueROV2's takes a body
    // wrench, not the default 2.5d law's [u v w r]; ANGUS's takes [u v w r], not 2.5d-6dof's wrench.
    {"law_for_a_wrench_vehicle", "vehicle: bluerov2-heavy\ncamera: bluerov2-lowlight\n", "control.scheme"},
    {"wrench_law_for_angus", "control:\n  scheme: 2.5d-6dof\n", "control.scheme"},
    // The inner attitude loop replaces a body-wrench law's roll and pitch moments: not ANGUS's law.
    {"attitude_hold_without_a_wrench_law", "control:\n  attitude_hold: {rate_hz: 50, Kp: [1, 1], Kd: [1, 1]}\n",
     "control.attitude_hold"},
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

// ---- hostile files: every loader gives exit 2 naming the file and the key ------------------

/// exit 2 (not 4, not a signal, not a hang) and every `names` in stderr.
void expectRefused(const std::vector<std::string>& args, const std::vector<std::string>& names, const std::string& what,
                   double deadline_s = 60) {
  const auto r = runSeahold(args, CliOptions{.deadline_s = deadline_s});
  ASSERT_FALSE(r.timed_out) << what << ": " << describe(r);
  ASSERT_TRUE(r.exited) << what << ": " << describe(r);
  EXPECT_EQ(r.exit_code, 2) << what << ": " << describe(r);
  for (const auto& n : names)
    EXPECT_NE(r.err.find(n), std::string::npos) << what << ": the message should name " << n << "\n" << describe(r);
}

std::string pngHeader(std::uint32_t w, std::uint32_t h) {
  std::string b("\x89PNG\r\n\x1a\n", 8);
  b += std::string("\0\0\0\x0d", 4) + "IHDR";
  for (std::uint32_t v : {w, h})
    for (int s = 24; s >= 0; s -= 8) b += static_cast<char>((v >> s) & 0xFF);
  b += std::string("\x08\x00\x00\x00\x00", 5) + std::string(4, '\0');
  return b;
}

std::string camera(const std::string& width) {
  return "alpha_x: 800\nalpha_y: 800\nskew: 0\nx0: 64\ny0: 64\nwidth: " + width + "\nheight: 128\n";
}

TEST(HostileFiles, ScenarioFilesThatAreNotPlainYamlMaps) {
  const fs::path dir = freshTempDir("hostile-scenario");
  const std::string out = (dir / "out").string();
  auto file = [&](const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  };
  expectRefused({"run", file("dup.yaml", "duration: 30\ncontrol:\n  Ts: 0.1\n  Ts: 0.2\n"), "--out", out},
                {"dup.yaml", "control.Ts", "twice"}, "a duplicate key");
  expectRefused({"run", file("listkey.yaml", "[duration]: 30\n"), "--out", out}, {"listkey.yaml", "plain key"},
                "a list as a key");
  fs::create_directories(dir / "adir.yaml");
  expectRefused({"run", (dir / "adir.yaml").string(), "--out", out}, {"adir.yaml", "directory"}, "a directory");
  ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);
  expectRefused({"run", (dir / "fifo.yaml").string(), "--out", out}, {"fifo.yaml", "FIFO"}, "a FIFO", 20);
  const fs::path big = file("big.yaml", "# " + std::string(5u << 20, 'x') + "\nduration: 1\n");
  expectRefused({"run", big.string(), "--out", out}, {"big.yaml", "4 MiB"}, "a 5 MiB file");
  fs::create_symlink(dir / "loop.yaml", dir / "loop.yaml");
  expectRefused({"run", (dir / "loop.yaml").string(), "--out", out}, {"loop.yaml", "loop"}, "a symlink loop");
  // The same checks on a file the scenario names (the vehicle) and on the preset's camera.
  fs::create_symlink(dir / "vloop.yaml", dir / "vloop.yaml");
  expectRefused({"run", file("v.yaml", "vehicle: " + (dir / "vloop.yaml").string() + "\n"), "--out", out},
                {"vloop.yaml"}, "a vehicle file that is a symlink loop");
  fs::remove_all(dir);
}

TEST(HostileFiles, ScenarioValuesRefusedAtLoad) {
  const fs::path dir = freshTempDir("hostile-values");
  const std::string out = (dir / "out").string();
  std::ofstream(dir / "cam10.yaml") << camera("10");
  std::ofstream(dir / "cam100000.yaml") << camera("100000");
  const std::vector<std::tuple<std::string, std::vector<std::string>, std::vector<std::string>>> cases = {
      {"a lamp fault on the points sensor", {"faults=[{type: lamp, start: 1, duration: 1, severity: 0.5}]"}, {"faults.0.type", "sensor: images"}},
      {"an occluder on the points sensor", {"faults=[{type: occluder, start: 1, duration: 1, severity: 0.5}]"}, {"faults.0.type"}},
      {"camera width 10", {"camera=" + (dir / "cam10.yaml").string()}, {"cam10.yaml", "width"}},
      {"camera width 100000", {"camera=" + (dir / "cam100000.yaml").string()}, {"cam100000.yaml", "width", "8192"}},
      {"duration < Ts", {"duration=0.1"}, {"duration", "control period"}},
      {"integration step 1e-6", {"duration=1", "integration_step=1e-6"}, {"integration_step", "1e-05"}},
      {"10^4+ RK4 steps a period", {"duration=1", "integration_step=1e-5"}, {"integration_step", "10^4"}},
      {"seabed distance 1e5 m", {"duration=1", "seabed.distance=1e5"}, {"seabed.distance"}},
      {"exposure gain 1e9", {"duration=1", "seabed.exposure_gain=1e9"}, {"seabed.exposure_gain"}},
      {"texture size 500 m", {"duration=1", "seabed.texture_size=500"}, {"seabed.texture_size"}},
  };
  for (const auto& [what, sets, names] : cases) {
    std::vector<std::string> args{"run", "--preset", "ch6-run1", "--out", out};
    for (const auto& s : sets) args.insert(args.end(), {"--set", s});
    expectRefused(args, names, what);
  }
  fs::remove_all(dir);
}

TEST(HostileFiles, TrackCameraFile) {
  const fs::path dir = freshTempDir("hostile-track-camera");
  const fs::path frame = dir / "frame.png";
  cv::imwrite(frame.string(), cv::Mat(128, 128, CV_8U, cv::Scalar(100)));
  const std::string out = (dir / "out").string();
  std::ofstream(dir / "listkey.yaml") << "[alpha_x]: 800\n";
  std::ofstream(dir / "dup.yaml") << camera("128") << "alpha_x: 700\n";
  std::ofstream(dir / "wide.yaml") << camera("100000");
  std::ofstream(dir / "narrow.yaml") << camera("10");
  std::ofstream(dir / "text.yaml") << camera("lots");
  fs::create_directories(dir / "adir");
  fs::create_symlink(dir / "loop.yaml", dir / "loop.yaml");
  for (const auto& [name, key] : std::vector<std::pair<std::string, std::string>>{
           {"listkey.yaml", "plain key"}, {"dup.yaml", "alpha_x"}, {"wide.yaml", "width"}, {"narrow.yaml", "width"},
           {"text.yaml", "width"}, {"adir", "directory"}, {"loop.yaml", "loop"}, {"missing.yaml", "no such file"}}) {
    expectRefused({"track", frame.string(), "--out", out, "--camera", (dir / name).string()}, {name, key},
                  "track --camera " + name);
  }
  fs::remove_all(dir);
}

TEST(HostileFiles, TrackImagesRefusedFromTheirHeader) {
  const fs::path dir = freshTempDir("hostile-track-images");
  const std::string out = (dir / "out").string();
  std::ofstream(dir / "huge.png", std::ios::binary) << pngHeader(100000, 100000);
  // Refused from the header: no decoder ran, so nothing near 10^10 bytes was allocated (the
  // process would need > 10 GB, and the message names the claimed size).
  expectRefused({"track", (dir / "huge.png").string(), "--out", out}, {"huge.png", "100000 x 100000"}, "a 10^10 px PNG");
  fs::create_directories(dir / "folder");
  cv::imwrite((dir / "folder" / "a.png").string(), texture(128, 1));
  std::ofstream(dir / "folder" / "b.png", std::ios::binary) << pngHeader(100000, 100000);
  expectRefused({"track", (dir / "folder").string(), "--out", out}, {"b.png", "100000 x 100000"},
                "a folder with one huge frame");
  // A limit of its own: a 128 x 128 frame is over 0.01 Mpixel.
  cv::imwrite((dir / "small.png").string(), texture(128, 1));
  expectRefused({"track", (dir / "small.png").string(), "--out", out, "--max-mpixel", "0.01"}, {"small.png", "128 x 128", "10000 pixels"},
                "--max-mpixel 0.01");
  // A corrupt PNG: a good header, garbage after it.
  std::ofstream(dir / "corrupt.png", std::ios::binary) << pngHeader(64, 64) << std::string(300, '\x33');
  expectRefused({"track", (dir / "corrupt.png").string(), "--out", out}, {"corrupt.png"}, "a corrupt PNG");
  ASSERT_EQ(::mkfifo((dir / "fifo.png").c_str(), 0600), 0);
  expectRefused({"track", (dir / "fifo.png").string(), "--out", out}, {"fifo.png", "regular file"}, "a FIFO", 20);
  fs::create_symlink(dir / "loop.png", dir / "loop.png");
  expectRefused({"track", (dir / "loop.png").string(), "--out", out}, {"loop.png", "loop"}, "a symlink loop");
  fs::remove_all(dir);
}

TEST(HostileFiles, RenderScenarios) {
  const fs::path dir = freshTempDir("hostile-render");
  const std::string out = (dir / "out").string();
  std::ofstream(dir / "huge.png", std::ios::binary) << pngHeader(100000, 100000);
  std::ofstream(dir / "corrupt.png", std::ios::binary) << pngHeader(64, 64) << std::string(300, '\x33');
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> cases = {
      // On a 30 deg slope, 10 m/s for 50 frames at 5 Hz runs the camera into the seabed.
      {"into_seabed.yaml", "seabed: {slope_deg: 30}\ntrajectory: {speed_m_s: 10, angle_deg: 180, frames: 50}\n",
       {"into_seabed.yaml", "trajectory", "below the seabed"}},
      {"dup.yaml", "lamp: {level_percent: 50, level_percent: 60}\n", {"dup.yaml", "lamp.level_percent"}},
      {"listkey.yaml", "[lamp]: 1\n", {"listkey.yaml", "plain key"}},
      {"lamp.yaml", "lamp: {level_percent: 150}\n", {"lamp.yaml", "lamp"}},
      {"gain.yaml", "sensor: {gain_dn: -1}\n", {"gain.yaml", "sensor"}},
      {"tile.yaml", "seabed: {tile_texels_log2: 30}\n", {"tile.yaml", "seabed"}},
      {"nanlamp.yaml", "lamp: {position_m: [.nan, 0, 0]}\n", {"nanlamp.yaml", "lamp.position_m"}},
      {"huge_image.yaml", "seabed: {type: image, image: huge.png}\n", {"huge.png", "100000 x 100000"}},
      {"corrupt_image.yaml", "seabed: {type: image, image: corrupt.png}\n", {"corrupt.png"}},
      {"pixels.yaml", "seabed: {max_image_mpixel: -1}\n", {"seabed.max_image_mpixel"}},
  };
  for (const auto& [name, yaml, names] : cases) {
    std::ofstream(dir / name) << yaml;
    expectRefused({"render", (dir / name).string(), "--out", out}, names, "render " + name);
  }
  fs::create_symlink(dir / "loop.yaml", dir / "loop.yaml");
  expectRefused({"render", (dir / "loop.yaml").string(), "--out", out}, {"loop.yaml", "loop"}, "render: a symlink loop");
  ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);
  expectRefused({"render", (dir / "fifo.yaml").string(), "--out", out}, {"fifo.yaml", "FIFO"}, "render: a FIFO", 20);
  fs::remove_all(dir);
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
