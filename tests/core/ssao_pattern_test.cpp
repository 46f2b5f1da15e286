// The line-integral SSAO pattern (core/ssao/ssao_pattern.hpp) against its definition: exact pairs,
// brute-force volumes that are the sphere's and converge, equal shares, several rings, and a
// rotation tile that spaces its angles evenly and keeps neighbouring pixels apart in angle.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/scene_io/image_io.hpp"
#include "core/ssao/ssao_pattern.hpp"

namespace twinlight::core {
namespace {

constexpr double kSphere = 4.0 * std::numbers::pi / 3.0;

double sum(const std::vector<float>& v) {
  double s = 0;
  for (float x : v) s += x;
  return s;
}

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The patterns of 1, 2 and 3 pairs, each generated once for the whole suite.
const SsaoPattern& pattern_of(int pairs) {
  static const SsaoPattern one = make_ssao_pattern(1).value(), two = make_ssao_pattern(2).value();
  return pairs == 1 ? one : pairs == 2 ? two : default_ssao_pattern();
}

void print_pattern(const SsaoPattern& p) {
  for (size_t k = 0; k < p.points.size(); ++k)
    std::printf("  sample %zu (%+.4f, %+.4f) r %.4f share %.5f\n", k, p.points[k].x, p.points[k].y,
                std::hypot(p.points[k].x, p.points[k].y), p.volume[k]);
  std::printf("  spread %.5f at raster %d\n", p.spread, p.raster);
}

TEST(SsaoPattern, first_sample_is_the_centre_and_pairs_are_bitwise_mirrors) {
  for (int pairs : {1, 2, 3}) {
    const SsaoPattern& p = pattern_of(pairs);
    ASSERT_EQ(p.pairs, pairs);
    ASSERT_EQ(p.points.size(), size_t(2 * pairs + 1));
    ASSERT_EQ(p.volume.size(), p.points.size());
    EXPECT_EQ(p.points[0], glm::vec2(0.0f));
    for (int i = 0; i < pairs; ++i) {
      const glm::vec2 a = p.points[1 + 2 * i], b = p.points[2 + 2 * i];
      EXPECT_TRUE(same_bits(a.x, -b.x) && same_bits(a.y, -b.y)) << pairs << " pair " << i;
      EXPECT_LT(glm::length(a), 1.0f);
    }
    std::printf("pairs %d: spread %.5f\n", pairs, p.spread);
  }
}

TEST(SsaoPattern, shares_sum_to_one) {
  for (int pairs : {1, 2, 3}) {
    const SsaoPattern& p = pattern_of(pairs);
    std::printf("pairs %d: sum of shares %.7f\n", pairs, sum(p.volume));
    EXPECT_NEAR(sum(p.volume), 1.0, 1e-6);
  }
}

TEST(SsaoVolumes, a_single_centre_sample_holds_the_whole_sphere) {
  const std::vector<float> v = ssao_sample_volumes({{0.0f, 0.0f}}, 512);
  ASSERT_EQ(v.size(), 1u);
  std::printf("raster 512: %.6f, sphere 4pi/3 = %.6f (rel. error %.2e)\n", v[0], kSphere,
              v[0] / kSphere - 1);
  EXPECT_NEAR(v[0] / kSphere, 1.0, 1e-3);
}

TEST(SsaoVolumes, two_mirrored_samples_without_a_centre_split_the_sphere_in_halves) {
  for (float a : {0.1f, 0.5f, 0.9f}) {
    const std::vector<float> v = ssao_sample_volumes({{a, 0.0f}, {-a, 0.0f}}, 512);
    ASSERT_EQ(v.size(), 2u);
    std::printf("a %.1f: %.6f %.6f, half sphere %.6f\n", a, v[0], v[1], kSphere / 2);
    EXPECT_NEAR(v[0] / (kSphere / 2), 1.0, 1e-3);
    EXPECT_NEAR(v[0] / v[1], 1.0, 1e-6);
  }
}

TEST(SsaoVolumes, brute_force_estimate_converges_from_raster_256_to_1024) {
  const SsaoPattern& p = default_ssao_pattern();
  const std::vector<float> coarse = ssao_sample_volumes(p.points, 256);
  const std::vector<float> fine = ssao_sample_volumes(p.points, 1024);
  const double sc = sum(coarse), sf = sum(fine);
  double worst = 0;
  for (size_t k = 0; k < p.points.size(); ++k) {
    const double rel = std::abs((coarse[k] / sc) / (fine[k] / sf) - 1);
    std::printf("sample %zu: share %.6f at 256, %.6f at 1024 (%.3f%%)\n", k, coarse[k] / sc,
                fine[k] / sf, 100 * rel);
    worst = std::max(worst, rel);
  }
  EXPECT_LT(worst, 0.005);
}

TEST(SsaoPattern, default_spread_is_what_it_reports_and_at_most_1_01) {
  const SsaoPattern& p = default_ssao_pattern();
  print_pattern(p);
  const std::vector<float> v = ssao_sample_volumes(p.points, p.raster);
  const double total = sum(v);
  for (size_t k = 0; k < v.size(); ++k) EXPECT_NEAR(p.volume[k], v[k] / total, 1e-6) << k;
  const auto [lo, hi] = std::minmax_element(p.volume.begin(), p.volume.end());
  EXPECT_FLOAT_EQ(p.spread, *hi / *lo);
  for (float s : p.volume) EXPECT_NEAR(s * 7.0f, 1.0f, 0.01f);
  // The goal is <= 1.10; the search reaches about 1.001 (raster noise at 512), so a
  // tighter bound guards against a regression of the search.
  EXPECT_LE(p.spread, 1.01f);
}

TEST(SsaoPattern, default_has_three_rings_at_least_0_1_apart) {
  const SsaoPattern& p = default_ssao_pattern();
  std::vector<float> r;
  for (int i = 0; i < p.pairs; ++i) r.push_back(glm::length(p.points[1 + 2 * i]));
  std::sort(r.begin(), r.end());
  std::printf("radii %.4f %.4f %.4f\n", r[0], r[1], r[2]);
  EXPECT_GE(r[1] - r[0], 0.1f);
  EXPECT_GE(r[2] - r[1], 0.1f);
}

TEST(SsaoPattern, generation_is_deterministic_and_timed) {
  const auto t0 = std::chrono::steady_clock::now();
  const SsaoPattern a = make_ssao_pattern(3).value();
  const auto t1 = std::chrono::steady_clock::now();
  std::printf("make_ssao_pattern(3): %.1f ms\n",
              std::chrono::duration<double, std::milli>(t1 - t0).count());
  const SsaoPattern& b = default_ssao_pattern();
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t k = 0; k < a.points.size(); ++k) {
    EXPECT_TRUE(same_bits(a.points[k].x, b.points[k].x) && same_bits(a.points[k].y, b.points[k].y));
    EXPECT_TRUE(same_bits(a.volume[k], b.volume[k]));
  }
  EXPECT_TRUE(same_bits(a.spread, b.spread));
  const SsaoPattern c = make_ssao_pattern(3, 512, 2).value();
  std::printf("seed 2: spread %.5f\n", c.spread);
  EXPECT_NE(c.points[1], a.points[1]);
}

TEST(SsaoPattern, pairs_outside_1_to_8_and_absurd_rasters_are_errors) {
  for (int pairs : {0, -1, 9}) {
    auto p = make_ssao_pattern(pairs);
    ASSERT_FALSE(p.ok()) << pairs;
    std::printf("%s\n", p.error().message.c_str());
    EXPECT_EQ(p.error().kind, ErrorKind::kBadInput);
  }
  EXPECT_FALSE(make_ssao_pattern(3, 8).ok());
  EXPECT_FALSE(make_ssao_pattern(3, 100000).ok());
}

TEST(SsaoPattern, json_holds_pairs_points_volume_spread_and_raster) {
  const SsaoPattern& p = default_ssao_pattern();
  const nlohmann::json j = nlohmann::json::parse(pattern_json(p));
  EXPECT_EQ(j.at("pairs").get<int>(), 3);
  EXPECT_EQ(j.at("raster").get<int>(), 512);
  ASSERT_EQ(j.at("points").size(), 7u);
  for (size_t k = 0; k < 7; ++k) {
    EXPECT_EQ(j["points"][k][0].get<float>(), p.points[k].x);
    EXPECT_EQ(j["points"][k][1].get<float>(), p.points[k].y);
    EXPECT_EQ(j["volume"][k].get<float>(), p.volume[k]);
  }
  EXPECT_EQ(j.at("spread").get<float>(), p.spread);
}

TEST(SsaoPattern, picture_has_its_size_black_corners_and_one_colour_per_cell) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "twinlight_ssao_pattern_test.png").string();
  auto rgba = pattern_picture(default_ssao_pattern(), 256);
  ASSERT_TRUE(rgba.ok());
  ASSERT_TRUE(write_png_rgba8(path, 256, 256, *rgba).ok());
  int w = 0, h = 0;
  auto img = read_image_float(path, &w, &h);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(w, 256);
  EXPECT_EQ(h, 256);
  EXPECT_EQ(img->data[0] + img->data[1] + img->data[2], 0.0f);  // top-left: outside the disk
  // The hue of each sample's cell, taken half-way between the sample and the centre's side.
  const auto hue_at = [&](glm::vec2 q) {
    const int x = int((q.x + 1) / 2 * w), y = int((1 - q.y) / 2 * h);
    const float* px = &img->data[(size_t(y) * w + x) * img->channels];
    const float m = std::max({px[0], px[1], px[2]});
    return glm::vec3(px[0], px[1], px[2]) / m;
  };
  const SsaoPattern& p = default_ssao_pattern();
  std::vector<glm::vec3> hues{hue_at({0.03f, 0.03f})};
  for (size_t k = 1; k < p.points.size(); ++k) hues.push_back(hue_at(p.points[k] * 1.08f));
  for (size_t a = 0; a < hues.size(); ++a)
    for (size_t b = 0; b < a; ++b)
      EXPECT_GT(glm::length(hues[a] - hues[b]), 0.05f) << a << " vs " << b;
  std::filesystem::remove(path);
}

// Angle order (rank) of each tile entry, for adjacency in angle.
std::vector<int> ranks(const std::vector<float>& tile) {
  std::vector<int> idx(tile.size()), rank(tile.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = int(i);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return tile[a] < tile[b]; });
  for (size_t r = 0; r < idx.size(); ++r) rank[idx[r]] = int(r);
  return rank;
}

TEST(SsaoRotation, tile_has_size_squared_distinct_equally_spaced_angles_in_0_pi) {
  for (int size : {4, 8}) {
    const std::vector<float> exact = ssao_rotation_tile(size, 0.0f);
    const std::vector<float> tile = ssao_rotation_tile(size);
    const int n = size * size;
    ASSERT_EQ(exact.size(), size_t(n));
    ASSERT_EQ(tile.size(), size_t(n));
    std::vector<float> sorted = exact;
    std::sort(sorted.begin(), sorted.end());
    const double spacing = std::numbers::pi / n;
    for (int k = 0; k < n; ++k) EXPECT_NEAR(sorted[k], k * spacing, 1e-6) << size << " " << k;
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      EXPECT_GE(tile[i], 0.0f);
      EXPECT_LT(tile[i], float(std::numbers::pi));
      double d = std::abs(tile[i] - exact[i]);
      d = std::min(d, std::numbers::pi - d);  // a jittered 0 wraps to just below pi
      worst = std::max(worst, d / spacing);
    }
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end());
    std::printf("size %d: spacing %.5f rad, worst jitter %.4f spacings (bound 0.075)\n", size,
                spacing, worst);
    EXPECT_LE(worst, 0.075 + 1e-5);
  }
  EXPECT_TRUE(ssao_rotation_tile(3).empty());
  EXPECT_TRUE(ssao_rotation_tile(0).empty());
}

TEST(SsaoRotation, no_two_adjacent_tile_entries_are_adjacent_in_angle_order) {
  for (int size : {4, 8, 16}) {
    const std::vector<int> rank = ranks(ssao_rotation_tile(size));
    const int n = size * size;
    const auto adjacent = [&](int a, int b) {
      const int d = std::abs(rank[a] - rank[b]);
      return d == 1 || d == n - 1;  // cyclic: the pattern repeats every pi
    };
    int inside = 0, across = 0;
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const int i = y * size + x;
        const int right = y * size + (x + 1) % size, down = ((y + 1) % size) * size + x;
        (x + 1 < size ? inside : across) += adjacent(i, right);
        (y + 1 < size ? inside : across) += adjacent(i, down);
      }
    }
    std::printf("size %d: %d adjacent-angle neighbours inside the tile, %d across its edges\n",
                size, inside, across);
    EXPECT_EQ(inside, 0) << size;
  }
  const std::vector<float> t4 = ssao_rotation_tile(4, 0.0f);
  const double spacing = std::numbers::pi / 16;
  const int bayer[16] = {0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5};
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(t4[i], bayer[i] * spacing, 1e-6) << i;
}

TEST(SsaoRotation, tile_is_deterministic_and_the_seed_moves_the_jitter) {
  EXPECT_EQ(ssao_rotation_tile(4), ssao_rotation_tile(4));
  EXPECT_NE(ssao_rotation_tile(4, 0.15f, 7), ssao_rotation_tile(4, 0.15f, 8));
}

}  // namespace
}  // namespace twinlight::core
