#include "seahold/scene/seabed_texture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "seahold/core/error.hpp"
#include "seahold/io/image_file.hpp"
#include "seahold/core/random.hpp"

namespace seahold::scene {

namespace {

constexpr std::array<std::pair<SeabedType, std::string_view>, 5> kTypeNames{{
    {SeabedType::Gravel, "gravel"},
    {SeabedType::ConcreteBottom, "concrete_bottom"},
    {SeabedType::ConcreteBlock, "concrete_block"},
    {SeabedType::HosePipe, "hose_pipe"},
    {SeabedType::Image, "image"},
}};

// ---- seeded, periodic value noise -------------------------------------------------------------

std::uint64_t mix64(std::uint64_t h) {
  h += 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

double latticeValue(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  const std::uint64_t h = mix64(seed ^ mix64(static_cast<std::uint64_t>(i) * 0x632be59bd9b4e019ull +
                                             static_cast<std::uint64_t>(j)));
  return static_cast<double>(h >> 11) * 0x1.0p-53 * 2.0 - 1.0;  // [-1, 1)
}

double smooth(double f) { return f * f * f * (f * (f * 6.0 - 15.0) + 10.0); }

/// Value noise in [-1, 1], periodic with `period` (a power of two) lattice cells over the tile
/// co-ordinates x, y in [0, 1); the lattice values are tabulated once.
class NoiseLayer {
 public:
  NoiseLayer(std::uint64_t seed, int period) : period_(period), table_(static_cast<std::size_t>(period) * period) {
    for (int j = 0; j < period; ++j)
      for (int i = 0; i < period; ++i) table_[static_cast<std::size_t>(j) * period + i] = static_cast<float>(latticeValue(seed, i, j));
  }
  double operator()(double x, double y) const {
    const double X = x * period_, Y = y * period_;
    const double fx0 = std::floor(X), fy0 = std::floor(Y);
    const auto i = static_cast<std::int64_t>(fx0), j = static_cast<std::int64_t>(fy0);
    const double fx = smooth(X - fx0), fy = smooth(Y - fy0);
    const std::int64_t m = period_ - 1;
    auto at = [&](std::int64_t a, std::int64_t b) { return table_[static_cast<std::size_t>(((b & m) * period_) + (a & m))]; };
    const double v00 = at(i, j), v10 = at(i + 1, j), v01 = at(i, j + 1), v11 = at(i + 1, j + 1);
    const double a = v00 + fx * (v10 - v00), b = v01 + fx * (v11 - v01);
    return a + fy * (b - a);
  }

 private:
  int period_;
  std::vector<float> table_;
};

/// Fractal sum of `octaves` noise layers, base period `period` cells a tile, each octave twice as
/// fine and `gain` times as strong; about [-1, 1].
class Fbm {
 public:
  Fbm(std::uint64_t seed, int period, int octaves, double gain = 0.5) {
    double amp = 1.0;
    for (int o = 0; o < octaves; ++o) {
      layers_.emplace_back(mix64(seed + o), period << o);
      amps_.push_back(amp);
      norm_ += amp;
      amp *= gain;
    }
  }
  double operator()(double x, double y) const {
    double sum = 0.0;
    for (std::size_t o = 0; o < layers_.size(); ++o) sum += amps_[o] * layers_[o](x, y);
    return sum / norm_;
  }

 private:
  std::vector<NoiseLayer> layers_;
  std::vector<double> amps_;
  double norm_ = 0.0;
};

// ---- painting helpers ------------------------------------------------------------------------

struct Canvas {
  int n;
  double texel_m;
  std::vector<float> a;
  float& at(std::int64_t i, std::int64_t j) {
    const std::int64_t m = n - 1;
    return a[static_cast<std::size_t>(((j & m) * n) + (i & m))];
  }
  /// Visits every texel centre within radius_m of (cu, cv) metres with the offset (du, dv) metres.
  template <typename F>
  void around(double cu, double cv, double radius_m, F&& f) {
    const double ci = cu / texel_m - 0.5, cj = cv / texel_m - 0.5, r = radius_m / texel_m;
    const auto i0 = static_cast<std::int64_t>(std::floor(ci - r)), i1 = static_cast<std::int64_t>(std::ceil(ci + r));
    const auto j0 = static_cast<std::int64_t>(std::floor(cj - r)), j1 = static_cast<std::int64_t>(std::ceil(cj + r));
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t i = i0; i <= i1; ++i) f(at(i, j), (i - ci) * texel_m, (j - cj) * texel_m);
  }
};

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

/// Sand: fine grain and broad patches, albedo about 0.45.
void paintSand(Canvas& c, std::uint64_t seed) {
  const double inv = 1.0 / c.n;
  const Fbm fbm(seed, 4, 3);
  const NoiseLayer grain_noise(mix64(seed + 99), c.n / 2);
  for (int j = 0; j < c.n; ++j)
    for (int i = 0; i < c.n; ++i) {
      const double x = (i + 0.5) * inv, y = (j + 0.5) * inv;
      const double broad = fbm(x, y);
      const double grain = grain_noise(x, y);
      c.a[static_cast<std::size_t>(j) * c.n + i] = static_cast<float>(0.45 + 0.08 * broad + 0.07 * grain);
    }
}

/// Gravel: pebbles with log-normal sizes (median 8 mm), random albedo and elongation, shaded as
/// domes lit from above, with a contact shadow on the sand; painted in random order.
void paintPebbles(Canvas& c, Rng& rng, double coverage) {
  const double tile = c.n * c.texel_m;
  const NoiseLayer speckle_noise(rng.engine()(), c.n / 4);
  double area = 0.0;
  while (area < coverage * tile * tile) {
    const double r = std::clamp(std::exp(rng.normal(std::log(0.008), 0.45)), 0.003, 0.03);
    const double elong = rng.uniform(0.6, 1.0);
    const double theta = rng.uniform(0.0, std::numbers::pi);
    const double cu = rng.uniform(0.0, tile), cv = rng.uniform(0.0, tile);
    const double albedo = 0.12 + 0.6 * std::pow(rng.uniform(), 1.3);
    const double speckle_du = rng.uniform(0.0, tile), speckle_dv = rng.uniform(0.0, tile);
    const double ca = std::cos(theta), sa = std::sin(theta);
    const double a = r, b = r * elong;
    area += std::numbers::pi * a * b;
    // Contact shadow on what lies below.
    c.around(cu, cv, 1.35 * a, [&](float& px, double du, double dv) {
      const double x = (ca * du + sa * dv) / a, y = (-sa * du + ca * dv) / b;
      const double rho = std::sqrt(x * x + y * y);
      if (rho < 1.35) px *= static_cast<float>(0.55 + 0.45 * clamp01((rho - 0.95) / 0.4));
    });
    c.around(cu, cv, a + c.texel_m, [&](float& px, double du, double dv) {
      const double x = (ca * du + sa * dv) / a, y = (-sa * du + ca * dv) / b;
      const double rho2 = x * x + y * y;
      const double rho = std::sqrt(rho2);
      const double edge = (1.0 - rho) * b / c.texel_m;  // texels inside the rim
      const double cover = clamp01(edge + 0.5);
      if (cover <= 0.0) return;
      const double nz = std::sqrt(std::max(0.0, 1.0 - std::min(rho2, 1.0)));
      // Dome normal lit from slightly off the vertical (the lamp beside the camera).
      const double nx = x * (1.0 - nz), ny = y * (1.0 - nz);
      const double lit = std::clamp(0.3 + 0.7 * (0.93 * nz + 0.25 * nx + 0.15 * ny), 0.15, 1.1);
      const double speck = speckle_noise((cu + du + speckle_du) / tile, (cv + dv + speckle_dv) / tile);
      const double value = albedo * lit * (1.0 + 0.12 * speck);
      px = static_cast<float>(px + cover * (value - px));
    });
  }
}

/// Concrete: grey with stains, roughness, aggregate specks and dark pores.
void paintConcrete(Canvas& c, Rng& rng, std::uint64_t seed, double base) {
  const double inv = 1.0 / c.n;
  const Fbm stain_noise(seed, 4, 4, 0.6);
  const Fbm rough_noise(mix64(seed + 7), c.n / 16, 3, 0.7);
  for (int j = 0; j < c.n; ++j)
    for (int i = 0; i < c.n; ++i) {
      const double x = (i + 0.5) * inv, y = (j + 0.5) * inv;
      const double stain = stain_noise(x, y);
      const double rough = rough_noise(x, y);
      c.a[static_cast<std::size_t>(j) * c.n + i] = static_cast<float>(base + 0.07 * stain + 0.05 * rough);
    }
  const double tile = c.n * c.texel_m;
  const int specks = static_cast<int>(tile * tile * 6000.0);
  for (int k = 0; k < specks; ++k) {
    const double r = rng.uniform(0.0008, 0.003);
    const double cu = rng.uniform(0.0, tile), cv = rng.uniform(0.0, tile);
    const double delta = rng.uniform() < 0.3 ? -rng.uniform(0.1, 0.25) : rng.uniform(-0.08, 0.12);
    c.around(cu, cv, r + c.texel_m, [&](float& px, double du, double dv) {
      const double cover = clamp01((r - std::sqrt(du * du + dv * dv)) / c.texel_m + 0.5);
      px = static_cast<float>(px + cover * delta);
    });
  }
}

void paintConcreteBlock(Canvas& c, Rng& rng, std::uint64_t seed) {
  Canvas block{c.n, c.texel_m, std::vector<float>(c.a.size())};
  paintConcrete(block, rng, mix64(seed + 11), 0.62);
  // A 0.5 m x 0.3 m block centred under the world origin, with a bevelled rim and a shadow.
  const double half_u = 0.25, half_v = 0.15, bevel = 0.012, shadow = 0.03;
  for (std::int64_t j = -c.n / 2; j < c.n / 2; ++j)
    for (std::int64_t i = -c.n / 2; i < c.n / 2; ++i) {
      const double u = (i + 0.5) * c.texel_m, v = (j + 0.5) * c.texel_m;
      const double du = std::abs(u) - half_u, dv = std::abs(v) - half_v;
      const double inside = std::max(du, dv);  // < 0 inside the block
      float& px = c.at(i, j);
      if (inside < 0.0) {
        const double rim = clamp01(-inside / bevel);
        const double side = (u > 0 ? 1.0 : 0.85) * (v > 0 ? 1.0 : 0.9);
        const double lit = rim + (1.0 - rim) * 0.6 * side;
        const double cover = clamp01(-inside / c.texel_m + 0.5);
        px = static_cast<float>(px + cover * (block.at(i, j) * lit - px));
      } else {
        // Shadow cast towards +u, +v (lamp beside the camera, on the -u side).
        const double su = u - shadow, sv = v - shadow;
        const double in_shadow = std::max(std::abs(su) - half_u, std::abs(sv) - half_v);
        if (in_shadow < 0.0) px *= static_cast<float>(0.45 + 0.55 * clamp01(inside / shadow));
        else px = static_cast<float>(px * (1.0 - 0.5 * clamp01(0.5 - in_shadow / c.texel_m)));
      }
    }
}

/// A hose pipe (bright, 5 cm wide, dark bands every 10 cm) lying in a gentle curve through the
/// origin across the tile (periodic), with cylindrical shading and a shadow on one side.
void paintHosePipe(Canvas& c) {
  const double tile = c.n * c.texel_m, R = 0.025, amp = 0.12;
  const double k = 2.0 * std::numbers::pi / tile;
  for (std::int64_t j = -c.n / 2; j < c.n / 2; ++j)
    for (std::int64_t i = 0; i < c.n; ++i) {
      const double u = (i + 0.5) * c.texel_m, v = (j + 0.5) * c.texel_m;
      const double vc = amp * std::sin(k * u), slope = amp * k * std::cos(k * u);
      const double d = (v - vc) / std::sqrt(1.0 + slope * slope);  // signed distance across
      float& px = c.at(i, j);
      if (std::abs(d) < R + c.texel_m) {
        const double x = std::clamp(d / R, -1.0, 1.0);
        const double nz = std::sqrt(1.0 - x * x);
        const double lit = 0.35 + 0.65 * (0.95 * nz - 0.3 * x);
        const double phase = std::fmod(u / 0.10, 1.0);
        const double mark = phase < 0.1 ? 0.18 : 0.85;
        const double cover = clamp01((R - std::abs(d)) / c.texel_m + 0.5);
        px = static_cast<float>(px + cover * (mark * std::max(lit, 0.1) - px));
      } else if (d > 0.0 && d < R + 0.025) {
        px *= static_cast<float>(0.5 + 0.5 * clamp01((d - R) / 0.025));
      }
    }
}

cv::Mat mirroredPowerOfTwo(const cv::Mat& grey_u8) {
  cv::Mat f;
  grey_u8.convertTo(f, CV_32F, 1.0 / 255.0);
  int n = 1;
  while (n < std::max(f.cols, f.rows)) n <<= 1;
  if (n != f.cols || n != f.rows) cv::resize(f, f, cv::Size(n, n), 0, 0, cv::INTER_AREA);
  cv::Mat flipped_x, flipped_y, flipped_xy, top, bottom, tile;
  cv::flip(f, flipped_x, 1);
  cv::flip(f, flipped_y, 0);
  cv::flip(f, flipped_xy, -1);
  cv::hconcat(f, flipped_x, top);
  cv::hconcat(flipped_y, flipped_xy, bottom);
  cv::vconcat(top, bottom, tile);
  return tile;
}

}  // namespace

std::string_view seabedTypeName(SeabedType type) {
  for (const auto& [t, name] : kTypeNames)
    if (t == type) return name;
  return "unknown";
}

std::optional<SeabedType> seabedTypeFromName(std::string_view name) {
  for (const auto& [t, n] : kTypeNames)
    if (n == name) return t;
  return std::nullopt;
}

std::optional<std::string> TextureOptions::validate() const {
  if (tile_texels_log2 < 4 || tile_texels_log2 > 13)
    return "tile_texels_log2 must lie in [4, 13] (16 to 8192 texels a side)";
  if (!(texel_m > 0.0 && texel_m < 0.1)) return "texel_m must lie in (0, 0.1) metres";
  if (type == SeabedType::Image) {
    if (image_path.empty()) return "an image seabed needs image_path";
    if (!(image_size_m > 0.0 && image_size_m < 100.0)) return "image_size_m must lie in (0, 100) metres";
    if (max_image_pixels < 1) return "max_image_pixels must be at least 1";
  }
  return std::nullopt;
}

SeabedTexture::SeabedTexture(std::vector<float> level0, int log2n, double texel_m)
    : log2n_(log2n), texel_m_(texel_m) {
  const std::size_t n = std::size_t{1} << log2n;
  std::size_t total = 0;
  for (int k = 0; k <= log2n; ++k) total += ((n >> k) + 1) * ((n >> k) + 1);
  data_.resize(total);
  offset_.push_back(0);
  for (int k = 0; k <= log2n; ++k) {
    const std::size_t nk = n >> k, stride = nk + 1;
    if (k > 0) offset_.push_back(offset_.back() + (2 * nk + 1) * (2 * nk + 1));
    float* dst = data_.data() + offset_[k];
    if (k == 0) {
      for (std::size_t j = 0; j < n; ++j) std::copy_n(level0.data() + j * n, n, dst + j * stride);
    } else {
      const std::size_t src_stride = 2 * nk + 1;
      const float* src = data_.data() + offset_[k - 1];
      for (std::size_t j = 0; j < nk; ++j)
        for (std::size_t i = 0; i < nk; ++i) {
          const float* s = src + 2 * j * src_stride + 2 * i;
          dst[j * stride + i] = 0.25f * (s[0] + s[1] + s[src_stride] + s[src_stride + 1]);
        }
    }
    for (std::size_t j = 0; j < nk; ++j) dst[j * stride + nk] = dst[j * stride];
    std::copy_n(dst, stride, dst + nk * stride);
  }
}

SeabedTexture SeabedTexture::fromAlbedo(const cv::Mat& albedo_f32, double texel_m) {
  SEAHOLD_CHECK(albedo_f32.type() == CV_32FC1 && albedo_f32.rows == albedo_f32.cols,
                "albedo tile must be square CV_32FC1");
  int log2n = 0;
  while ((1 << log2n) < albedo_f32.cols) ++log2n;
  SEAHOLD_CHECK((1 << log2n) == albedo_f32.cols && log2n >= 1, "albedo tile side must be a power of two >= 2");
  SEAHOLD_CHECK(texel_m > 0.0, "texel size must be positive");
  std::vector<float> level0(static_cast<std::size_t>(albedo_f32.total()));
  for (int j = 0; j < albedo_f32.rows; ++j) {
    const float* row = albedo_f32.ptr<float>(j);
    for (int i = 0; i < albedo_f32.cols; ++i)
      level0[static_cast<std::size_t>(j) * albedo_f32.cols + i] = std::clamp(row[i], 0.0f, 1.0f);
  }
  return SeabedTexture(std::move(level0), log2n, texel_m);
}

SeabedTexture SeabedTexture::generate(const TextureOptions& options) {
  if (options.type == SeabedType::Image) {
    io::checkImageFile(options.image_path, "seabed.image", options.max_image_pixels);
    try {
      const cv::Mat grey = cv::imread(options.image_path, cv::IMREAD_GRAYSCALE);
      if (grey.empty())
        throw InputError(options.image_path, "seabed.image", options.image_path, "a readable image file");
      const cv::Mat tile = mirroredPowerOfTwo(grey);
      return fromAlbedo(tile, options.image_size_m / (tile.cols / 2));
    } catch (const cv::Exception& e) {
      throw InputError(options.image_path, "seabed.image", e.msg, "an image OpenCV can decode");
    } catch (const std::bad_alloc&) {
      throw InputError(options.image_path, "seabed.image", "out of memory while decoding", "a smaller image");
    }
  }
  const int n = 1 << options.tile_texels_log2;
  Canvas c{n, options.texel_m, std::vector<float>(static_cast<std::size_t>(n) * n)};
  Rng rng = Rng::stream(options.seed, "seabed texture");
  const std::uint64_t noise_seed = mix64(options.seed ^ 0x5eab5eabull);
  switch (options.type) {
    case SeabedType::Gravel:
      paintSand(c, noise_seed);
      paintPebbles(c, rng, 1.1);
      break;
    case SeabedType::ConcreteBottom:
      paintConcrete(c, rng, noise_seed, 0.5);
      break;
    case SeabedType::ConcreteBlock:
      paintSand(c, noise_seed);
      paintPebbles(c, rng, 1.1);
      paintConcreteBlock(c, rng, noise_seed);
      break;
    case SeabedType::HosePipe:
      paintSand(c, noise_seed);
      paintPebbles(c, rng, 1.1);
      paintHosePipe(c);
      break;
    case SeabedType::Image:
      break;
  }
  for (float& v : c.a) v = std::clamp(v, 0.0f, 1.0f);
  return SeabedTexture(std::move(c.a), options.tile_texels_log2, options.texel_m);
}

cv::Mat SeabedTexture::level(int k) const {
  SEAHOLD_CHECK(k >= 0 && k < levels(), "mip level out of range");
  const int nk = size() >> k;
  return cv::Mat(nk, nk, CV_32FC1, const_cast<float*>(levelData(k)), (nk + 1) * sizeof(float));
}

float SeabedTexture::sampleLevel(int k, double u_m, double v_m) const {
  SEAHOLD_CHECK(k >= 0 && k < levels(), "mip level out of range");
  const double scale = 1.0 / (texel_m_ * static_cast<double>(std::int64_t{1} << k));
  return bilinearFixed(levelData(k), log2n_ - k, toFixed(u_m * scale), toFixed(v_m * scale));
}

float SeabedTexture::sample(double u_m, double v_m, double footprint_m) const {
  const double lod = std::log2(std::max(footprint_m, 1e-12) / texel_m_);
  if (lod <= 0.0) return sampleLevel(0, u_m, v_m);
  if (lod >= levels() - 1) return meanAlbedo();
  const int k = static_cast<int>(lod);
  const float f = static_cast<float>(lod - k);
  const float a = sampleLevel(k, u_m, v_m), b = sampleLevel(k + 1, u_m, v_m);
  return a + f * (b - a);
}

}  // namespace seahold::scene
