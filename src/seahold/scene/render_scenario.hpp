#pragma once
// A rendering scenario: the renderer's options and a camera trajectory, read from YAML.
//
//   seabed:      {type: gravel|concrete_bottom|concrete_block|hose_pipe|image, seed, distance_m,
//                 slope_deg, slope_azimuth_deg, image, image_size_m, texel_m, tile_texels_log2,
//                 max_image_mpixel (64: a larger picture is refused from its header)}
//   lamp:        {level_percent, power_w, position_m: [x, y, z], beam_exponent}
//   water:       {attenuation_per_m, veiling_fraction}
//   sensor:      {noise: true|false, seed, gain_dn, electrons_per_dn, read_noise_dn,
//                 vignetting_exponent}
//   marine_snow: {enabled, seed, density_per_m3, radius_min_m, radius_max_m, drift_m_s: [x, y, z]}
//   trajectory:  {start: {x_m, y_m, z_m, roll_deg, pitch_deg, yaw_deg}, speed_m_s, angle_deg,
//                 amplitude_m, frames, frame_rate_hz}
//
// Every key is optional (defaults: RenderOptions, the ch. 5 set-up: gravel 1.1 m below a level
// camera, 50 % lamp, 5 frames/s); unknown keys and bad values are refused with InputError. A
// relative image path is looked up beside the scenario file, then in the data folder.
//
// Trajectory (ch. 5.3.2): the camera keeps its start attitude wRc = Rz(yaw) Ry(pitch) Rx(roll)
// and moves in the world's x-y plane along [cos(angle), sin(angle), 0] at speed_m_s; with
// amplitude_m > 0 it goes back and forth between the start and amplitude_m away from it (a
// triangle wave), as the Cartesian robot did.
#include <cstdint>
#include <string>
#include <string_view>

#include "seahold/core/pose.hpp"
#include "seahold/scene/renderer.hpp"

namespace seahold::scene {

struct CameraTrajectory {
  Pose wMc_start;
  double speed_m_s = 0.0;
  double angle_rad = 0.0;
  double amplitude_m = 0.0;  ///< 0: one way; > 0: back and forth
  int frames = 1;
  double frame_rate_hz = 5.0;

  std::optional<std::string> validate() const;
  double timeAt(int frame) const { return frame / frame_rate_hz; }
  Pose poseAt(int frame) const;
};

struct RenderScenario {
  RenderOptions options;
  CameraTrajectory trajectory;
  bool noise = true;           ///< sensor noise on
  std::uint64_t noise_seed = 1;
};

/// Parses YAML text; `file` names the source in error messages and anchors relative paths.
RenderScenario parseRenderScenario(std::string_view yaml_text, const std::string& file);
/// Reads and parses a scenario file. Throws InputError (unreadable file, bad key or value).
RenderScenario loadRenderScenario(const std::string& path);

/// The data folder: $SEAHOLD_DATA_DIR if set, else the source tree's data/.
std::string dataDirectory();

}  // namespace seahold::scene
