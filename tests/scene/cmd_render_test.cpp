#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include "seahold/core/error.hpp"

namespace seahold::app {
void registerRenderCommand(CLI::App& app);
}
using seahold::app::registerRenderCommand;

namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("seahold_cmd_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void runCli(const std::vector<std::string>& args) {
  CLI::App app("seahold");
  registerRenderCommand(app);
  std::vector<std::string> rev(args.rbegin(), args.rend());
  app.parse(rev);
}

TEST(CmdRender, WritesFramesAndTruth) {
  const fs::path dir = tempDir("ok");
  const fs::path scenario = dir / "scene.yaml";
  std::ofstream(scenario) << "seabed: {type: concrete_bottom, tile_texels_log2: 9}\n"
                             "trajectory: {speed_m_s: 0.05, angle_deg: 90, frames: 3, frame_rate_hz: 5}\n";
  runCli({"render", scenario.string(), "--out", (dir / "out").string()});
  for (int k = 0; k < 3; ++k) {
    const cv::Mat img = cv::imread((dir / "out" / ("frame_000" + std::to_string(k) + ".png")).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(img.type(), CV_8UC1);
    EXPECT_EQ(img.cols, 512);
  }
  std::ifstream truth(dir / "out" / "truth.csv");
  std::string header, line;
  std::getline(truth, header);
  EXPECT_EQ(header.rfind("frame,t_s,x_m", 0), 0u);
  std::vector<std::vector<double>> rows;
  while (std::getline(truth, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    rows.push_back(v);
  }
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NEAR(rows[0][8], 1.0, 1e-12);   // h11 of frame 0: identity
  EXPECT_NEAR(rows[0][10], 0.0, 1e-12);  // h13
  // Frame 2: 0.02 m along +y at 1.1 m: the image moves up by 787 * 0.02 / 1.1 px.
  EXPECT_NEAR(rows[2][3], 0.02, 1e-12);
  EXPECT_NEAR(rows[2][13], -787.0 * 0.02 / 1.1, 1e-6);  // h23
  EXPECT_FALSE(fs::exists(dir / "out" / "truth.csv.partial"));
  fs::remove_all(dir);
}

TEST(CmdRender, RefusesUnknownKey) {
  const fs::path dir = tempDir("bad");
  const fs::path scenario = dir / "scene.yaml";
  std::ofstream(scenario) << "seabed: {type: gravel, colour: red}\n";
  EXPECT_THROW(runCli({"render", scenario.string(), "--out", (dir / "out").string()}), seahold::InputError);
  EXPECT_THROW(runCli({"render", (dir / "missing.yaml").string(), "--out", (dir / "out").string()}), seahold::InputError);
  fs::remove_all(dir);
}

TEST(CmdRender, PlantedLinksAreNotWrittenThrough) {
  const fs::path dir = tempDir("links");
  const fs::path scenario = dir / "scene.yaml";
  std::ofstream(scenario) << "seabed: {type: concrete_bottom, tile_texels_log2: 9}\n"
                             "trajectory: {speed_m_s: 0.05, angle_deg: 90, frames: 2, frame_rate_hz: 5}\n";
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::ofstream(dir / "victim.txt") << "keep me\n";
  // A link under a frame's temporary name is replaced by a fresh file; one under a final name is refused.
  fs::create_symlink(dir / "victim.txt", out / "frame_0000.png.partial.png");
  runCli({"render", scenario.string(), "--out", out.string()});
  EXPECT_FALSE(fs::is_symlink(out / "frame_0000.png"));
  fs::create_symlink(dir / "victim.txt", out / "truth.csv.partial");
  fs::remove(out / "truth.csv");
  fs::create_symlink(dir / "victim.txt", out / "truth.csv");
  EXPECT_ANY_THROW(runCli({"render", scenario.string(), "--out", out.string()}));
  std::ifstream victim(dir / "victim.txt");
  std::string content;
  std::getline(victim, content);
  EXPECT_EQ(content, "keep me");
  EXPECT_EQ(fs::file_size(dir / "victim.txt"), 8u);
  fs::remove_all(dir);
}

}  // namespace
