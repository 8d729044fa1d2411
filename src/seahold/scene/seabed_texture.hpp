#pragma once
// Seabed albedo as a periodic, mip-mapped texture in world units.
//
// Level 0 is an N x N tile (N a power of two) of texels of side texel_m metres, repeated over the
// whole plane; texel (i, j) (column i along u, row j along v) covers seabed co-ordinates
// [i, i+1) x [j, j+1) * texel_m, its value being the mean albedo (0..1) over that square. Level k
// is the 2^k x 2^k box average of level 0, down to 1 x 1 (the tile's mean albedo), so that a
// pixel whose footprint on the seabed is f metres reads the level k = log2(f / texel_m): the
// area average over its footprint, with no aliasing at any range (Williams, "Pyramidal
// parametrics", SIGGRAPH 1983). Between texels the value is bilinear, between levels linear
// (trilinear filtering), so the texture is continuous in u, v: a 1 mm camera move shifts the
// image by the corresponding sub-pixel amount.
//
// The four generated scenes are those of the thesis's tank (table 5.2): gravel (pebbles of
// varied size, albedo and shading on sand), a concrete bottom, a concrete block lying on gravel,
// and a marked hose pipe lying on gravel. The block and the pipe are painted on the plane (no
// relief). Each is a function of its seed only. A real photograph can be used instead
// (data/textures/gravel.png, CC0, scikit-image), mirrored into a seamless tile.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

namespace seahold::scene {

enum class SeabedType { Gravel, ConcreteBottom, ConcreteBlock, HosePipe, Image };

/// "gravel", "concrete_bottom", "concrete_block", "hose_pipe", "image".
std::string_view seabedTypeName(SeabedType type);
std::optional<SeabedType> seabedTypeFromName(std::string_view name);

struct TextureOptions {
  SeabedType type = SeabedType::Gravel;
  std::uint64_t seed = 1;
  int tile_texels_log2 = 11;  ///< procedural tile of 2^11 = 2048 texels a side
  double texel_m = 1.0e-3;    ///< procedural texel side: 1 mm (a pixel is 1.4 mm at 1.1 m)
  std::string image_path;     ///< for SeabedType::Image: a greyscale image, grey/255 = albedo
  double image_size_m = 0.6;  ///< ground size of the image's side, metres
  std::uint64_t max_image_pixels = 64'000'000;  ///< a larger image is refused before decoding

  /// Empty when valid, else a sentence naming what is wrong.
  std::optional<std::string> validate() const;
};

class SeabedTexture {
 public:
  /// Generates the procedural scene or loads the image of `options` (validated by the caller).
  /// Throws InputError if the image cannot be read, is not a PNG, JPEG, BMP or PNM, or its
  /// header claims more than max_image_pixels (checked before decoding, io::checkImageFile).
  static SeabedTexture generate(const TextureOptions& options);
  /// A tile from an albedo image: CV_32FC1, square, side a power of two >= 2, values in [0, 1],
  /// taken as periodic; each texel texel_m metres a side.
  static SeabedTexture fromAlbedo(const cv::Mat& albedo_f32, double texel_m);

  int size() const { return 1 << log2n_; }
  int levels() const { return log2n_ + 1; }
  double texelSize() const { return texel_m_; }
  double tileSize() const { return texel_m_ * size(); }
  double meanAlbedo() const { return data_.back(); }
  /// Level k as an image (a view of the texture's memory), (N >> k) x (N >> k).
  cv::Mat level(int k) const;

  /// Bilinear value of level k at seabed co-ordinates (u, v) metres.
  float sampleLevel(int k, double u_m, double v_m) const;
  /// Trilinear value at (u, v) for a pixel footprint of footprint_m metres on the seabed.
  float sample(double u_m, double v_m, double footprint_m) const;

  /// For the renderer's inner loop: level k's first texel (rows of (N >> k) + 1 texels, see
  /// bilinearFixed).
  const float* levelData(int k) const { return data_.data() + offset_[k]; }
  int log2Size() const { return log2n_; }

 private:
  SeabedTexture(std::vector<float> level0, int log2n, double texel_m);

  std::vector<float> data_;         ///< all levels, finest first
  std::vector<std::size_t> offset_;  ///< start of each level in data_
  int log2n_ = 0;
  double texel_m_ = 1.0;
};

/// Texel co-ordinates in 48.16 fixed point (truncated: the error is below 2^-16 texel).
inline std::int64_t toFixed(double s) { return static_cast<std::int64_t>(s * 65536.0); }

/// Bilinear, periodic lookup in a level of side n = 1 << log2n whose rows are padded to n + 1
/// texels with a copy of the first column, plus an extra row copying the first, at that level's
/// fixed-point texel co-ordinates (s_fx, t_fx) (texel centres at integer + 0.5).
inline float bilinearFixed(const float* tex, int log2n, std::int64_t s_fx, std::int64_t t_fx) {
  const std::int64_t s = s_fx - 32768, t = t_fx - 32768;
  const std::int64_t mask = (std::int64_t{1} << log2n) - 1;
  const std::int64_t i = (s >> 16) & mask, j = (t >> 16) & mask;
  constexpr float kInv = 1.0f / 65536.0f;
  const float fx = static_cast<float>(static_cast<std::int32_t>(s & 0xffff)) * kInv;
  const float fy = static_cast<float>(static_cast<std::int32_t>(t & 0xffff)) * kInv;
  const std::int64_t stride = mask + 2;
  const float* p = tex + j * stride + i;
  const float a = p[0] + fx * (p[1] - p[0]);
  const float b = p[stride] + fx * (p[stride + 1] - p[stride]);
  return a + fy * (b - a);
}

}  // namespace seahold::scene
