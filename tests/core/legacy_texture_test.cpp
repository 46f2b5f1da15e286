// core::legacy_texture: the Wii-class path's base-colour texels are linear 8-bit (GL 1.4 has no
// sRGB format) and no side exceeds 1024; a reduction keeps the image's mean in linear light.
#include "core/scene_io/legacy_texture.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/sh/tone_map.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

core::Texture solid(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
  core::Texture t;
  t.width = w;
  t.height = h;
  t.rgba.resize(size_t(w) * h * 4);
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    t.rgba[4 * i] = r;
    t.rgba[4 * i + 1] = g;
    t.rgba[4 * i + 2] = b;
    t.rgba[4 * i + 3] = 200;
  }
  return t;
}

TEST(LegacyTexture, srgb_bytes_become_linear_bytes_and_alpha_stays) {
  const core::Texture t = core::legacy_texture(solid(8, 4, 128, 255, 0));
  ASSERT_EQ(t.width, 8);
  ASSERT_EQ(t.height, 4);
  const int expect = int(std::lround(core::srgb_eotf(128 / 255.0f) * 255.0f));  // 55
  std::printf("sRGB 128 -> linear byte %d (expected %d)\n", t.rgba[0], expect);
  EXPECT_EQ(t.rgba[0], expect);
  EXPECT_EQ(t.rgba[1], 255);
  EXPECT_EQ(t.rgba[2], 0);
  EXPECT_EQ(t.rgba[3], 200);
}

TEST(LegacyTexture, a_side_over_1024_is_reduced_keeping_aspect_and_linear_mean) {
  // 2048x512 stripes of sRGB 0 and 255: the linear mean is 0.5, the sRGB-byte mean would be too,
  // but an sRGB-space filter would give byte 128 -> linear 0.216 instead.
  core::Texture t = solid(2048, 512, 0, 0, 0);
  for (int y = 0; y < 512; ++y) {
    for (int x = 1; x < 2048; x += 2) {
      for (int c = 0; c < 3; ++c) t.rgba[4 * (size_t(y) * 2048 + x) + c] = 255;
    }
  }
  const core::Texture r = core::legacy_texture(t);
  EXPECT_EQ(r.width, 1024);
  EXPECT_EQ(r.height, 256);
  double mean = 0.0;
  for (size_t i = 0; i < size_t(r.width) * r.height; ++i) mean += r.rgba[4 * i] / 255.0;
  mean /= double(r.width) * r.height;
  std::printf("reduced %dx%d -> %dx%d, linear mean %.4f (exact 0.5)\n", t.width, t.height, r.width,
              r.height, mean);
  EXPECT_NEAR(mean, 0.5, 0.01);
}

TEST(LegacyTexture, sides_within_the_limit_are_kept) {
  const core::Texture r = core::legacy_texture(solid(1024, 1000, 10, 20, 30));
  EXPECT_EQ(r.width, 1024);
  EXPECT_EQ(r.height, 1000);
}

}  // namespace
