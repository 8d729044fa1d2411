#include "seahold/scene/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seahold/core/error.hpp"

namespace seahold::scene {

namespace {

constexpr int kGridStep = 16;          // lighting and mip level are interpolated on this grid, px
constexpr double kMinInverseDepth = 1e-6;  // 1/Z below this (Z > 1 km): the ray misses the seabed
// Mip level = log2(footprint / texel) + kLodBias. A bilinear texel grid holds detail up to its own
// Nyquist rate; half an octave of bias keeps what a pixel reads below the pixel's Nyquist rate,
// which lowers the aliasing of sub-pixel motion (and, at the ch. 5 range of 1.1 m, puts every
// pixel on a single level).
constexpr double kLodBias = 0.5;

bool finite3(const Vec3& v) { return v.allFinite(); }

}  // namespace

struct Renderer::Splat {
  double cx, cy, sigma, peak, value;
};

std::optional<std::string> SeabedOptions::validate() const {
  if (auto e = texture.validate()) return e;
  if (!(std::isfinite(distance_m) && std::abs(distance_m) < 1e4)) return "distance_m must be finite, |d| < 10 km";
  if (!(slope_rad >= 0.0 && slope_rad <= 80.0 * std::numbers::pi / 180.0)) return "slope must lie in [0, 80] deg";
  if (!std::isfinite(slope_azimuth_rad)) return "slope azimuth must be finite";
  return std::nullopt;
}

std::optional<std::string> WaterOptions::validate() const {
  if (!(attenuation_per_m >= 0.0 && attenuation_per_m < 20.0)) return "attenuation must lie in [0, 20) 1/m";
  if (!(veiling_fraction >= 0.0 && veiling_fraction <= 10.0)) return "veiling fraction must lie in [0, 10]";
  return std::nullopt;
}

std::optional<std::string> LampOptions::validate() const {
  if (!(power_w >= 0.0 && power_w <= 1e5)) return "lamp power must lie in [0, 100000] W";
  if (!(level_percent >= 0.0 && level_percent <= 100.0)) return "lamp level must lie in [0, 100] %";
  if (!finite3(position_c)) return "lamp position must be finite";
  if (!finite3(axis_c) || axis_c.norm() < 1e-9) return "lamp axis must be a non-zero vector";
  if (!(beam_exponent >= 0.0 && beam_exponent <= 100.0)) return "beam exponent must lie in [0, 100]";
  return std::nullopt;
}

std::optional<std::string> SensorOptions::validate() const {
  if (!(gain_dn > 0.0 && std::isfinite(gain_dn))) return "gain must be positive";
  if (!(electrons_per_dn > 0.0 && std::isfinite(electrons_per_dn))) return "electrons per DN must be positive";
  if (!(read_noise_dn >= 0.0 && read_noise_dn < 100.0)) return "read noise must lie in [0, 100) DN";
  if (!(vignetting_exponent >= 0.0 && vignetting_exponent <= 8.0)) return "vignetting exponent must lie in [0, 8]";
  return std::nullopt;
}

std::optional<std::string> MarineSnowOptions::validate() const {
  if (!(density_per_m3 >= 0.0 && density_per_m3 <= 1e4)) return "density must lie in [0, 10000] per m^3";
  if (!(radius_min_m > 0.0 && radius_max_m >= radius_min_m && radius_max_m < 0.05))
    return "radii must satisfy 0 < min <= max < 0.05 m";
  if (!(albedo >= 0.0 && albedo <= 1.0)) return "albedo must lie in [0, 1]";
  if (!finite3(drift_w) || !(drift_sd_m_s >= 0.0 && drift_sd_m_s < 10.0)) return "drift must be finite";
  if (!(box_m >= 0.5 && box_m <= 20.0)) return "box must lie in [0.5, 20] m";
  if (density_per_m3 * box_m * box_m * box_m > 1e6) return "density x box volume must stay under 1e6 particles";
  return std::nullopt;
}

std::optional<std::string> RenderOptions::validate() const {
  if (auto e = camera.validate()) return "camera: " + *e;
  if (auto e = seabed.validate()) return "seabed: " + *e;
  if (auto e = water.validate()) return "water: " + *e;
  if (auto e = lamp.validate()) return "lamp: " + *e;
  if (auto e = sensor.validate()) return "sensor: " + *e;
  if (auto e = snow.validate()) return "marine_snow: " + *e;
  return std::nullopt;
}

Renderer::Renderer(const RenderOptions& options) : Renderer(options, [&] {
  SEAHOLD_CHECK(!options.validate(), options.validate().value_or(""));
  return SeabedTexture::generate(options.seabed.texture);
}()) {}

Renderer::Renderer(const RenderOptions& options, SeabedTexture texture)
    : options_(options),
      plane_(SeabedPlane::fromSlope(options.seabed.distance_m, options.seabed.slope_rad,
                                    options.seabed.slope_azimuth_rad)),
      texture_(std::move(texture)) {
  SEAHOLD_CHECK(!options.validate(), options.validate().value_or(""));
  lamp_axis_c_ = options_.lamp.axis_c.normalized();
  lamp_intensity_w_sr_ = options_.lamp.power_w * options_.lamp.level_percent / 100.0 / (4.0 * std::numbers::pi);
  {
    Rng rng = Rng::stream(0x5e4504ull, "sensor noise table");
    noise_table_.resize(kNoiseTableSize);
    for (float& v : noise_table_) v = static_cast<float>(rng.normal());
    sigma_dn_.resize(kSigmaTableSize);
    for (int level = 0; level < kSigmaTableSize; ++level)
      sigma_dn_[level] = static_cast<float>(std::sqrt(noiseVariance(level + 0.5)));
  }
  const auto& s = options_.snow;
  if (s.enabled) {
    Rng rng = Rng::stream(s.seed, "marine snow");
    const int n = static_cast<int>(std::lround(s.density_per_m3 * s.box_m * s.box_m * s.box_m));
    for (int i = 0; i < n; ++i) {
      snow_p0_w_.emplace_back(rng.uniform(0, s.box_m), rng.uniform(0, s.box_m), rng.uniform(0, s.box_m));
      snow_v_w_.push_back(s.drift_w + s.drift_sd_m_s * Vec3(rng.normal(), rng.normal(), rng.normal()));
      snow_radius_m_.push_back(rng.uniform(s.radius_min_m, s.radius_max_m));
    }
  }
}

std::optional<Vec2> Renderer::project(const Pose& wMc, const Vec3& p_w) const {
  const auto m = camera::projectNormalised(wMc.inverse() * p_w);
  if (!m) return std::nullopt;
  return camera::pixelFromNormalised(options_.camera, *m);
}

std::optional<Vec2> Renderer::projectSeabed(const Pose& wMc, const Vec2& uv_s) const {
  if (plane_.heightAbove(wMc.t) <= 0.0) return std::nullopt;
  return project(wMc, plane_.pointWorld(uv_s));
}

std::optional<Vec3> Renderer::seabedPointAtPixel(const Pose& wMc, const Vec2& p) const {
  return plane_.pointAtPixel(options_.camera, wMc, p);
}

Mat3 Renderer::planeHomography(const Pose& wMc0, const Pose& wMc1) const {
  return plane_.homography(options_.camera, wMc0, wMc1);
}

double Renderer::noiseVariance(double signal_dn) const {
  const auto& s = options_.sensor;
  return std::max(signal_dn, 0.0) / s.electrons_per_dn + s.read_noise_dn * s.read_noise_dn;
}

void Renderer::snowSplats(const Pose& wMc, double t_s, std::vector<Splat>& splats) const {
  splats.clear();
  if (snow_p0_w_.empty()) return;
  const auto& K = options_.camera;
  const double box = options_.snow.box_m, c = options_.water.attenuation_per_m;
  const Mat3 cRw = wMc.R.transpose();
  const Mat3 Gi = plane_.pixelFromSeabed(K, wMc).inverse();
  const bool above = plane_.heightAbove(wMc.t) > 0.0;
  const double b_inf = options_.water.veiling_fraction * lamp_intensity_w_sr_ / std::numbers::pi;
  for (std::size_t i = 0; i < snow_p0_w_.size(); ++i) {
    Vec3 d = snow_p0_w_[i] + snow_v_w_[i] * t_s - wMc.t;
    for (int a = 0; a < 3; ++a) d[a] -= box * std::round(d[a] / box);
    const Vec3 p_c = cRw * d;
    if (p_c.z() < 0.05) continue;
    const Vec2 px = camera::pixelFromNormalised(K, {p_c.x() / p_c.z(), p_c.y() / p_c.z()});
    const double r_px = K.alpha_x * snow_radius_m_[i] / p_c.z();
    const double sigma = std::max(0.5, r_px / std::numbers::sqrt2);
    if (px.x() < -3 * sigma || px.y() < -3 * sigma || px.x() > K.width + 3 * sigma || px.y() > K.height + 3 * sigma)
      continue;
    if (above) {
      const Vec3 q = Gi * Vec3(px.x(), px.y(), 1.0);
      if (q.z() > kMinInverseDepth && p_c.z() >= 1.0 / q.z()) continue;  // behind the seabed
    }
    const double r_c = p_c.norm();
    const Vec3 to_lamp = options_.lamp.position_c - p_c;
    const double r_l = to_lamp.norm();
    const double cos_l = std::max(0.0, lamp_axis_c_.dot(-to_lamp / r_l));
    const double beam = std::pow(cos_l, options_.lamp.beam_exponent);
    const double vign = std::pow(p_c.z() / r_c, options_.sensor.vignetting_exponent);
    const double radiance = options_.snow.albedo * lamp_intensity_w_sr_ / std::numbers::pi * beam / (r_l * r_l) *
                                std::exp(-c * (r_l + r_c)) +
                            b_inf * (1.0 - std::exp(-c * r_c));
    splats.push_back({px.x(), px.y(), sigma, std::min(1.0, r_px * r_px / (2.0 * sigma * sigma)),
                      options_.sensor.gain_dn * vign * radiance});
  }
}

template <bool kNoise, typename Out>
void Renderer::renderRows(const Pose& wMc, double t_s, std::uint64_t noise_seed, cv::Mat& out) const {
  const auto& K = options_.camera;
  const int width = K.width, height = K.height;
  const double c = options_.water.attenuation_per_m;
  const double g = options_.sensor.gain_dn;
  const double i0_pi = lamp_intensity_w_sr_ / std::numbers::pi;
  const double b_inf = options_.water.veiling_fraction * i0_pi;
  const int log2n = texture_.log2Size();
  const int top_level = texture_.levels() - 1;
  const float mean_albedo = static_cast<float>(texture_.meanAlbedo());

  // Pixel -> seabed texel co-ordinates of level 0: q = Gi p = (s, t, 1) / Z.
  const Mat3 G = plane_.pixelFromSeabed(K, wMc);
  const Mat3 Gi = Eigen::DiagonalMatrix<double, 3>(1.0 / texture_.texelSize(), 1.0 / texture_.texelSize(), 1.0) *
                  G.inverse();
  const bool above = plane_.heightAbove(wMc.t) > 0.0;
  const Mat3 Ai = K.Ainv();
  const Vec3 n_up_c = wMc.R.transpose() * plane_.upNormalWorld();

  // Lighting (gain, offset) and mip level on a coarse grid; smooth, so interpolated bilinearly.
  const int nx = (width - 1) / kGridStep + 2, ny = (height - 1) / kGridStep + 2;
  std::vector<float> grid(static_cast<std::size_t>(nx) * ny * 3);
  for (int gj = 0; gj < ny; ++gj)
    for (int gi = 0; gi < nx; ++gi) {
      const Vec3 p(gi * kGridStep, gj * kGridStep, 1.0);
      const Vec3 m = Ai * p;
      const double vign = std::pow(1.0 / m.norm(), options_.sensor.vignetting_exponent);
      const Vec3 q = Gi * p;
      float* node = &grid[(static_cast<std::size_t>(gj) * nx + gi) * 3];
      if (!above || q.z() <= kMinInverseDepth) {
        node[0] = 0.0f;
        node[1] = static_cast<float>(g * vign * b_inf);
        node[2] = static_cast<float>(top_level);
        continue;
      }
      const double Z = 1.0 / q.z();
      const Vec3 p_c = Z * m;
      const double r_c = p_c.norm();
      const Vec3 to_lamp = options_.lamp.position_c - p_c;
      const double r_l = to_lamp.norm();
      const double cos_i = std::max(0.0, n_up_c.dot(to_lamp) / r_l);
      const double beam = std::pow(std::max(0.0, lamp_axis_c_.dot(-to_lamp / r_l)), options_.lamp.beam_exponent);
      node[0] = static_cast<float>(g * vign * i0_pi * beam * cos_i / (r_l * r_l) * std::exp(-c * (r_l + r_c)));
      node[1] = static_cast<float>(g * vign * b_inf * (1.0 - std::exp(-c * r_c)));
      // Footprint: the longer column of d(s,t)/d(x,y), texels per pixel.
      const double s = q.x() * Z, t = q.y() * Z;
      const double j00 = (Gi(0, 0) - s * Gi(2, 0)) * Z, j10 = (Gi(1, 0) - t * Gi(2, 0)) * Z;
      const double j01 = (Gi(0, 1) - s * Gi(2, 1)) * Z, j11 = (Gi(1, 1) - t * Gi(2, 1)) * Z;
      const double fp = std::sqrt(std::max(j00 * j00 + j10 * j10, j01 * j01 + j11 * j11));
      node[2] = static_cast<float>(std::clamp(std::log2(fp) + kLodBias, -1.0, static_cast<double>(top_level)));
    }

  std::vector<Splat> splats;
  snowSplats(wMc, t_s, splats);
  std::vector<float> row(static_cast<std::size_t>(width)), gain(row.size()), offset(row.size()), lod(row.size());
  std::vector<float> grid_row(static_cast<std::size_t>(nx) * 3);
  const float* levels[32];
  double level_scale[32];
  for (int k = 0; k <= top_level; ++k) {
    levels[k] = texture_.levelData(k);
    level_scale[k] = std::ldexp(65536.0, -k);
  }
  // Sensor noise: per frame a random offset, small odd stride (1..15, cache friendly) and sign
  // into a table of 2^18 Gaussian draws; idx -> offset + idx * stride (mod 2^18) is a
  // permutation, so no two pixels of one frame share a draw. Sigma is tabulated per DN.
  constexpr std::uint32_t kNoiseMask = kNoiseTableSize - 1;
  const std::uint32_t noise_offset = static_cast<std::uint32_t>(noise_seed) & kNoiseMask;
  const std::uint32_t noise_stride = ((static_cast<std::uint32_t>(noise_seed >> 32) & 7u) << 1) | 1u;
  const float noise_sign = ((noise_seed >> 40) & 1u) ? -1.0f : 1.0f;
  constexpr float kInvStep = 1.0f / kGridStep;

  for (int y = 0; y < height; ++y) {
    {  // bilinear interpolation of the grid for this row
      const int gj = y / kGridStep;
      const float fy = static_cast<float>(y - gj * kGridStep) * kInvStep;
      const float* r0 = &grid[static_cast<std::size_t>(gj) * nx * 3];
      const float* r1 = r0 + static_cast<std::size_t>(nx) * 3;
      for (int k = 0; k < nx * 3; ++k) grid_row[k] = r0[k] + fy * (r1[k] - r0[k]);
      for (int gi = 0; gi * kGridStep < width; ++gi) {
        const float* n0 = &grid_row[static_cast<std::size_t>(gi) * 3];
        const float g0 = n0[0], dg = (n0[3] - n0[0]) * kInvStep;
        const float o0 = n0[1], dof = (n0[4] - n0[1]) * kInvStep;
        const float l0 = n0[2], dl = (n0[5] - n0[2]) * kInvStep;
        const int xe = std::min(width, (gi + 1) * kGridStep) - gi * kGridStep;
        float* gp = &gain[static_cast<std::size_t>(gi) * kGridStep];
        float* op = &offset[static_cast<std::size_t>(gi) * kGridStep];
        float* lp = &lod[static_cast<std::size_t>(gi) * kGridStep];
        for (int k = 0; k < xe; ++k) {
          gp[k] = g0 + dg * static_cast<float>(k);
          op[k] = o0 + dof * static_cast<float>(k);
          lp[k] = l0 + dl * static_cast<float>(k);
        }
      }
    }
    const double qx0 = Gi(0, 1) * y + Gi(0, 2), qy0 = Gi(1, 1) * y + Gi(1, 2), qz0 = Gi(2, 1) * y + Gi(2, 2);
    const double dqx = Gi(0, 0), dqy = Gi(1, 0), dqz = Gi(2, 0);
    for (int x = 0; x < width; ++x) {
      float albedo = 0.0f;
      const double qz = qz0 + dqz * x;
      if (qz > kMinInverseDepth && gain[x] > 0.0f) {
        const double iz = 1.0 / qz;
        const double s = (qx0 + dqx * x) * iz, t = (qy0 + dqy * x) * iz;
        const float l = lod[x];
        if (l <= 0.0f) {
          albedo = bilinearFixed(levels[0], log2n, toFixed(s), toFixed(t));
        } else {
          const int k = static_cast<int>(l);
          // Blend two levels only over the middle half of each octave ("brilinear"): the
          // weight stays continuous in the footprint and most pixels read a single level.
          const float f = std::clamp(2.0f * (l - static_cast<float>(k)) - 0.5f, 0.0f, 1.0f);
          const int kk = f >= 1.0f ? k + 1 : k;
          if (kk >= top_level) {
            albedo = mean_albedo;
          } else {
            const double sc = level_scale[kk];
            albedo = bilinearFixed(levels[kk], log2n - kk, static_cast<std::int64_t>(s * sc),
                                   static_cast<std::int64_t>(t * sc));
            if (f > 0.0f && f < 1.0f) {
              const float b = k + 1 >= top_level
                                  ? mean_albedo
                                  : bilinearFixed(levels[k + 1], log2n - k - 1, static_cast<std::int64_t>(s * sc * 0.5),
                                                  static_cast<std::int64_t>(t * sc * 0.5));
              albedo += f * (b - albedo);
            }
          }
        }
      }
      row[x] = albedo * gain[x] + offset[x];
    }
    for (const Splat& sp : splats) {
      const double dy = y - sp.cy, reach = 3.0 * sp.sigma;
      if (std::abs(dy) > reach) continue;
      const int x0 = std::max(0, static_cast<int>(std::ceil(sp.cx - reach)));
      const int x1 = std::min(width - 1, static_cast<int>(std::floor(sp.cx + reach)));
      const double inv2s2 = 1.0 / (2.0 * sp.sigma * sp.sigma);
      for (int x = x0; x <= x1; ++x) {
        const double dx = x - sp.cx;
        const float w = static_cast<float>(sp.peak * std::exp(-(dx * dx + dy * dy) * inv2s2));
        row[x] += w * (static_cast<float>(sp.value) - row[x]);
      }
    }
    Out* dst = out.ptr<Out>(y);
    if constexpr (std::is_same_v<Out, float>) {
      std::copy(row.begin(), row.end(), dst);
    } else {
      std::uint32_t idx = noise_offset + static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(width) * noise_stride;
      for (int x = 0; x < width; ++x) {
        float v = row[x];
        if constexpr (kNoise) {
          const int level = std::clamp(static_cast<int>(v), 0, kSigmaTableSize - 1);
          v += noise_sign * sigma_dn_[level] * noise_table_[idx & kNoiseMask];
          idx += noise_stride;
        }
        v = std::clamp(v, 0.0f, 255.0f);
        dst[x] = static_cast<Out>(static_cast<int>(v + 0.5f));
      }
    }
  }
}

void Renderer::render(const Pose& wMc, cv::Mat& out_u8, Rng* noise, double t_s) const {
  out_u8.create(options_.camera.height, options_.camera.width, CV_8UC1);
  if (noise) {
    const std::uint64_t seed = noise->engine()();
    renderRows<true, std::uint8_t>(wMc, t_s, seed, out_u8);
  } else {
    renderRows<false, std::uint8_t>(wMc, t_s, 0, out_u8);
  }
}

void Renderer::renderSignal(const Pose& wMc, cv::Mat& out_f32, double t_s) const {
  out_f32.create(options_.camera.height, options_.camera.width, CV_32FC1);
  renderRows<false, float>(wMc, t_s, 0, out_f32);
}

}  // namespace seahold::scene
