#pragma once
// Camera files: the pinhole intrinsics of thesis (4.8) and the image size, as YAML
// (data/cameras/table5.1.yaml ships). Keys, all required: alpha_x, alpha_y (px, > 0), skew,
// x0, y0 (px), width, height (whole pixels, kMinImageSide to kMaxImageSide).
#include <filesystem>

#include "seahold/camera/pinhole.hpp"

namespace seahold::io {

inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 8192;

/// Reads and validates a camera file (io::loadYamlFile). Throws InputError naming the file and key.
camera::Intrinsics loadCameraFile(const std::filesystem::path& file);

}  // namespace seahold::io
