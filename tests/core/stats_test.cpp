// core::median and core::rmse_covered (core/reference/stats.hpp): the one median and the one
// covered-pixel RMSE shared by report and bench; NaN on an empty set.
#include "core/reference/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace twinlight;

TEST(Stats, MedianIsTheUpperMiddleAndNanWhenEmpty) {
  EXPECT_TRUE(std::isnan(core::median({})));
  EXPECT_DOUBLE_EQ(core::median({3.0}), 3.0);
  EXPECT_DOUBLE_EQ(core::median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_DOUBLE_EQ(core::median({4.0, 1.0, 2.0, 3.0}), 3.0);  // v[n / 2] of the sorted sample
}

TEST(Stats, RmseCoveredCountsOnlyPixelsWithDepth) {
  const core::Aov a{1, {1.0f, 0.5f, 9.0f, 0.0f}};
  const core::Aov t{1, {0.0f, 0.5f, 0.0f, 1.0f}};
  const core::Aov d{1, {2.0f, 1.0f, 0.0f, 3.0f}};  // pixel 2 uncovered: its error of 9 is ignored
  EXPECT_NEAR(core::rmse_covered(a, t, d), std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(core::rmse_covered(a, a, d), 0.0);
}

TEST(Stats, RmseCoveredIsNanWithNoCoveredPixel) {
  const core::Aov a{1, {1.0f, 0.5f}}, t{1, {0.0f, 0.0f}};
  EXPECT_TRUE(std::isnan(core::rmse_covered(a, t, core::Aov{1, {0.0f, 0.0f}})));
  EXPECT_TRUE(std::isnan(core::rmse_covered(core::Aov{}, core::Aov{}, core::Aov{})));
  EXPECT_TRUE(std::isnan(core::rmse_covered(a, t, core::Aov{1, {1.0f}})));  // sizes differ
}
