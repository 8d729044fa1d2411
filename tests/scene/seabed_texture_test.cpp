#include "seahold/scene/seabed_texture.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seahold/core/error.hpp"

namespace seahold::scene {
namespace {

TextureOptions small(SeabedType type, std::uint64_t seed = 1) {
  TextureOptions o;
  o.type = type;
  o.seed = seed;
  o.tile_texels_log2 = 9;
  return o;
}

TEST(SeabedTexture, MipLevelsKeepTheMean) {
  const auto tex = SeabedTexture::generate(small(SeabedType::Gravel));
  const double mean0 = cv::mean(tex.level(0))[0];
  for (int k = 1; k < tex.levels(); ++k) EXPECT_NEAR(cv::mean(tex.level(k))[0], mean0, 1e-5) << k;
  EXPECT_NEAR(tex.meanAlbedo(), mean0, 1e-5);
  EXPECT_EQ(tex.level(tex.levels() - 1).rows, 1);
}

TEST(SeabedTexture, TexelCentresAndPeriodicity) {
  const auto tex = SeabedTexture::generate(small(SeabedType::ConcreteBottom));
  const cv::Mat l0 = tex.level(0);
  const double h = tex.texelSize();
  for (int j : {0, 7, 300, 511})
    for (int i : {0, 13, 256, 511}) {
      EXPECT_NEAR(tex.sampleLevel(0, (i + 0.5) * h, (j + 0.5) * h), l0.at<float>(j, i), 1e-4);
      EXPECT_NEAR(tex.sampleLevel(0, (i + 0.5) * h - 3 * tex.tileSize(), (j + 0.5) * h + tex.tileSize()),
                  l0.at<float>(j, i), 1e-4);
    }
  // Between texels: bilinear.
  const float a = l0.at<float>(10, 10), b = l0.at<float>(10, 11);
  EXPECT_NEAR(tex.sampleLevel(0, 11.0 * h, 10.5 * h), 0.5f * a + 0.5f * b, 1e-5);
  EXPECT_NEAR(tex.sampleLevel(0, 10.75 * h, 10.5 * h), 0.75f * a + 0.25f * b, 1e-5);
}

TEST(SeabedTexture, SameSeedSameTextureOtherSeedOther) {
  const auto a = SeabedTexture::generate(small(SeabedType::Gravel, 4));
  const auto b = SeabedTexture::generate(small(SeabedType::Gravel, 4));
  const auto c = SeabedTexture::generate(small(SeabedType::Gravel, 5));
  EXPECT_EQ(cv::norm(a.level(0), b.level(0), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.level(0), c.level(0), cv::NORM_L1) / a.level(0).total(), 0.05);
}

TEST(SeabedTexture, ScenesHaveContrastAndThePipeIsBright) {
  double pipe = 0;
  for (auto type : {SeabedType::Gravel, SeabedType::ConcreteBottom, SeabedType::ConcreteBlock, SeabedType::HosePipe}) {
    TextureOptions o;
    o.type = type;
    o.seed = 2;
    o.tile_texels_log2 = 10;
    const auto tex = SeabedTexture::generate(o);
    cv::Scalar mean, sd;
    cv::meanStdDev(tex.level(0), mean, sd);
    EXPECT_GT(sd[0], 0.02) << seabedTypeName(type);
    EXPECT_GT(mean[0], 0.15);
    EXPECT_LT(mean[0], 0.8);
    if (type == SeabedType::HosePipe) pipe = tex.sample(0.05, 0.12 * std::sin(2 * M_PI * 0.05 / 1.024), 1e-3);
  }
  EXPECT_GT(pipe, 0.5);  // on the bright pipe
}

TEST(SeabedTexture, ImageTextureIsMirroredSeamless) {
  TextureOptions o{.type = SeabedType::Image, .image_path = std::string(SEAHOLD_DATA_DIR) + "/textures/gravel.png",
                   .image_size_m = 0.5};
  const auto tex = SeabedTexture::generate(o);
  EXPECT_EQ(tex.size(), 1024);
  EXPECT_NEAR(tex.texelSize(), 0.5 / 512, 1e-15);
  const cv::Mat l0 = tex.level(0);
  EXPECT_EQ(l0.at<float>(5, 511), l0.at<float>(5, 512));  // mirrored across the seam
  EXPECT_EQ(l0.at<float>(0, 3), l0.at<float>(1023, 3));
}

TEST(SeabedTexture, MissingImageIsAnInputError) {
  TextureOptions o{.type = SeabedType::Image, .image_path = "/nonexistent/gravel.png"};
  EXPECT_THROW(SeabedTexture::generate(o), InputError);
}

TEST(SeabedTexture, TypeNamesRoundTrip) {
  for (auto type : {SeabedType::Gravel, SeabedType::ConcreteBottom, SeabedType::ConcreteBlock, SeabedType::HosePipe,
                    SeabedType::Image})
    EXPECT_EQ(seabedTypeFromName(seabedTypeName(type)), type);
  EXPECT_FALSE(seabedTypeFromName("sand"));
}

}  // namespace
}  // namespace seahold::scene
