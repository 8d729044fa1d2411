// seahold render SCENARIO --out DIR: renders the camera trajectory of a render scenario into
// DIR/frame_NNNN.png and DIR/truth.csv (per frame: time, camera pose wMc as position and ZYX
// angles, and the pixel homography 1H0 from frame 0 to that frame induced by the seabed, h33 = 1).
// Files are written under a temporary name and renamed once complete.
#include <filesystem>
#include <numbers>
#include <string>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "seahold/core/error.hpp"
#include "seahold/core/rotation.hpp"
#include "seahold/io/atomic_file.hpp"
#include "seahold/scene/render_scenario.hpp"
#include "commands.hpp"
#include "seahold/scene/renderer.hpp"

namespace seahold::app {

namespace {

namespace fs = std::filesystem;

void renderScenario(const std::string& scenario_path, const std::string& out_dir) {
  using namespace seahold;
  const scene::RenderScenario sc = scene::loadRenderScenario(scenario_path);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir)) throw InputError("", "--out", out_dir, "a folder that can be created");
  const scene::Renderer renderer(sc.options);
  Rng noise = Rng::stream(sc.noise_seed, "sensor noise");

  const fs::path dir(out_dir);
  // Nothing is written through a link planted in the folder: truth.csv is an AtomicFile, and each
  // frame's temporary file is created afresh (O_EXCL | O_NOFOLLOW) before OpenCV writes it.
  io::AtomicFile truth(dir / "truth.csv");
  truth.write("frame,t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,h11,h12,h13,h21,h22,h23,h31,h32,h33\n");
  const Pose wMc0 = sc.trajectory.poseAt(0);
  cv::Mat frame;
  for (int k = 0; k < sc.trajectory.frames; ++k) {
    const Pose wMc = sc.trajectory.poseAt(k);
    const double t = sc.trajectory.timeAt(k);
    renderer.render(wMc, frame, sc.noise ? &noise : nullptr, t);
    const std::string name = fmt::format("frame_{:04d}.png", k);
    const fs::path tmp = dir / (name + ".partial.png");
    ::close(io::createExclusive(tmp));
    if (!cv::imwrite(tmp.string(), frame)) throw InputError("", "--out", out_dir, "a writable folder");
    io::refuseSymlink(dir / name);
    fs::rename(tmp, dir / name);
    const Vec3 rpy = rpyFromRotation(wMc.R) * 180.0 / std::numbers::pi;
    const Mat3 H = renderer.planeHomography(wMc0, wMc);
    std::string row = fmt::format("{},{:.6f},{:.9f},{:.9f},{:.9f},{:.9f},{:.9f},{:.9f}", k, t, wMc.t.x(), wMc.t.y(),
                                  wMc.t.z(), rpy.x(), rpy.y(), rpy.z());
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) row += fmt::format(",{:.12g}", H(i, j));
    truth.write(row + "\n");
  }
  truth.commit();
}

}  // namespace

void registerRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render underwater seabed frames and their truth for a camera trajectory");
  auto scenario = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("SCENARIO", *scenario, "render scenario (YAML: seabed, lamp, water, sensor, marine_snow, trajectory)")
      ->required();
  cmd->add_option("--out", *out, "output folder for frame_NNNN.png and truth.csv")->required();
  cmd->callback([scenario, out] {
    // OpenCV's assertions and allocation failures on this input are input errors, not bugs.
    try {
      renderScenario(*scenario, *out);
    } catch (const cv::Exception& e) {
      throw InputError(*scenario, "", e.msg, "a scenario OpenCV can render");
    } catch (const std::bad_alloc&) {
      throw InputError(*scenario, "", "out of memory", "smaller images or textures");
    }
  });
}

}  // namespace seahold::app
