#pragma once
// Chapter 3 reproduced (SPEC R6.1, target T1): the three full-thrust tests of 3.3.2 on the
// emulated portal robot (seahold::rig), the vehicle model driving the robot through the PI
// velocity loop of fig. 3.3.
//   surge:    port = starboard = +100 % for 2.9 s, then -100 % (10 s in all)
//   sway:     lateral +100 % for 4.9 s, then -100 %
//   combined: back thrusters +100 % for 3.9 s then -100 %, lateral +100 % for 4.9 s then -100 %
// Thruster values are held per visual-servo period (200 ms); a period that contains a thrust
// reversal is split at it, so the reversal happens at the thesis's time. Each run starts at
// rest, with the rig placed so that the model's excursion is centred in the X and Y strokes.
// Writes <out>/ch3/<test>.csv (t_s, model_x_m, model_y_m, model_u_mps, model_v_mps, robot_x_m,
// robot_y_m, robot_u_mps, robot_v_mps; every inner step; robot position from the encoders,
// robot velocity of the carriage) and returns the chapter 3 section of reproduction.md, which
// refers to <out>/figures/ch3_<test>_{position,velocity}.png drawn by scripts/plot_ch3.py.
#include <filesystem>
#include <string>
#include <vector>

namespace seahold::experiments {

struct Ch3Options {
  std::filesystem::path out_dir = "docs";
  std::string vehicle = "angus003-reduced";  ///< name in data/vehicles/ or a path
  std::string rig = "portal";                ///< name in data/rigs/ or a path
  unsigned long long seed = 1;
};

/// Figures of one test and axis (positions in m, velocities in m/s; robot minus model).
struct Ch3AxisMetrics {
  double max_abs_position_error_m = 0.0;
  double rms_position_error_m = 0.0;
  double max_abs_velocity_error_mps = 0.0;
  bool has_reversal = false;
  /// Largest excess of the robot's velocity over the model's in the new thrust direction,
  /// within 2 s after the reversal (>0: the robot overcompensates, figs. 3.6, 3.11).
  double reversal_overshoot_mps = 0.0;
  double peak_model_speed_mps = 0.0;
  double model_excursion_m = 0.0;  ///< max - min of the model's position on this axis
};

struct Ch3Test {
  std::string name;  ///< surge, sway, combined
  Ch3AxisMetrics x, y;
  std::filesystem::path csv;
  bool ok = true;
  std::string message;  ///< why not ok (an end limit reached, the model failed)
};

struct Ch3Report {
  std::vector<Ch3Test> tests;
  std::string markdown;  ///< the chapter 3 section
  std::string brief;     ///< a few lines for the terminal
};

Ch3Report reproduceCh3(const Ch3Options& options);
inline Ch3Report reproduceCh3(const std::filesystem::path& out_dir) {
  return reproduceCh3(Ch3Options{.out_dir = out_dir});
}

}  // namespace seahold::experiments
