// The masked PSNR: OIIO's RMS rescaled to the mask, checked against a hand computation.
#include <cmath>

#include <gtest/gtest.h>

#include "core/reference/image_compare.hpp"

namespace twinlight::core {
namespace {

TEST(ImageCompare, masked_rms_counts_only_masked_pixels) {
  const int w = 4, h = 2;
  Aov a{1, std::vector<float>(w * h, 0.5f)}, b = a;
  std::vector<uint8_t> mask(w * h, 0);
  mask[0] = mask[1] = 1;
  b.data[0] += 0.1f;   // in the mask
  b.data[5] += 10.0f;  // outside: must not count
  const CompareStats s = compare_masked(a, b, w, h, mask);
  EXPECT_EQ(s.pixels, 2u);
  EXPECT_NEAR(s.rms, std::sqrt(0.01 / 2), 1e-6);
  EXPECT_NEAR(s.psnr_db, 20 * std::log10(0.5 / std::sqrt(0.005)), 1e-4);
  EXPECT_NEAR(s.max_error, 0.1, 1e-6);
}

TEST(ImageCompare, identical_images_have_infinite_psnr) {
  Aov a{3, std::vector<float>(2 * 2 * 3, 0.25f)};
  const CompareStats s = compare_masked(a, a, 2, 2, std::vector<uint8_t>(4, 1));
  EXPECT_TRUE(std::isinf(s.psnr_db));
}

}  // namespace
}  // namespace twinlight::core
