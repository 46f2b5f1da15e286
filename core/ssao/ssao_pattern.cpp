#include "core/ssao/ssao_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>


namespace twinlight::core {
namespace {

constexpr int kSearchRaster = 128;
constexpr double kMinRadius = 0.05;
constexpr double kMaxRadius = 0.97;
constexpr int kStarts = 6;       // seeded starts searched at kSearchRaster; the best is polished
constexpr int kRandomTries = 8;  // random directions per sweep of the descent

// splitmix64: a seeded generator whose sequence is the same on every standard library.
class Rng {
 public:
  explicit Rng(uint32_t seed) : s_(0x9E3779B97F4A7C15ull * (uint64_t{seed} + 1)) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double symmetric() { return 2.0 * uniform() - 1.0; }                        // [-1, 1)

 private:
  uint64_t s_;
};

double pixel_centre(int i, int raster) {
  return (i + 0.5) * 2.0 / raster - 1.0;
}

// A disk pixel of the upper half (y >= 0) with its chord volume; a pixel with y > 0 stands for
// itself and its mirror, which a point-symmetric pattern assigns to the mirrored sample.
struct HalfPixel {
  float x, y;
  double w;
};

std::vector<HalfPixel> upper_half_pixels(int raster) {
  std::vector<HalfPixel> px;
  const double area = 4.0 / (double(raster) * raster);
  for (int j = 0; j < raster; ++j) {
    const double y = pixel_centre(j, raster);
    if (y < 0) continue;
    for (int i = 0; i < raster; ++i) {
      const double x = pixel_centre(i, raster), q = 1.0 - x * x - y * y;
      if (q <= 0) continue;
      px.push_back({float(x), float(y), 2.0 * std::sqrt(q) * area * (y > 0 ? 2.0 : 1.0)});
    }
  }
  return px;
}

// The rings being searched: pair i at radius r[i], angle th[i].
struct Rings {
  std::vector<double> r, th;
};

std::vector<glm::vec2> rings_to_points(const Rings& g) {
  std::vector<glm::vec2> pts{{0.0f, 0.0f}};
  for (size_t i = 0; i < g.r.size(); ++i) {
    const glm::vec2 p(float(g.r[i] * std::cos(g.th[i])), float(g.r[i] * std::sin(g.th[i])));
    pts.push_back(p);
    pts.push_back(-p);
  }
  return pts;
}

// Per-sample shares of a paired pattern over the half disk: [centre, pair 0 member, ...]. The
// nearest of {0, p, -p} to q has score |p|^2 - 2|q.p| against the centre's 0.
std::vector<double> paired_shares(const std::vector<HalfPixel>& px, const Rings& g) {
  const size_t n = g.r.size();
  std::vector<float> ux(n), uy(n), rr(n);
  for (size_t i = 0; i < n; ++i) {
    ux[i] = float(g.r[i] * std::cos(g.th[i]));
    uy[i] = float(g.r[i] * std::sin(g.th[i]));
    rr[i] = ux[i] * ux[i] + uy[i] * uy[i];
  }
  std::vector<double> acc(n + 1, 0.0);
  double total = 0;
  for (const HalfPixel& p : px) {
    float best = 0.0f;
    size_t k = 0;
    for (size_t i = 0; i < n; ++i) {
      const float s = rr[i] - 2.0f * std::abs(p.x * ux[i] + p.y * uy[i]);
      if (s < best) best = s, k = i + 1;
    }
    acc[k] += p.w;
    total += p.w;
  }
  for (size_t k = 0; k <= n; ++k) acc[k] /= total * (k == 0 ? 1.0 : 2.0);
  return acc;
}

// The shares' squared deviation from equal, in units of the equal share, over all samples.
double inequality(const std::vector<double>& shares) {
  const double m = 2.0 * (shares.size() - 1) + 1.0;
  double e = (shares[0] * m - 1) * (shares[0] * m - 1);
  for (size_t k = 1; k < shares.size(); ++k) e += 2.0 * (shares[k] * m - 1) * (shares[k] * m - 1);
  return e;
}

double min_ring_gap(int pairs) {
  return std::min(0.12, 0.36 / pairs);
}

bool admissible(const Rings& g, double gap) {
  for (size_t i = 0; i < g.r.size(); ++i) {
    if (g.r[i] < kMinRadius || g.r[i] > kMaxRadius) return false;
    for (size_t j = 0; j < i; ++j)
      if (std::abs(g.r[i] - g.r[j]) < gap) return false;
  }
  return true;
}

// Equally spaced rings in [0.2, 0.9] and angles over [0, pi), radii jittered by 30% of their
// spacing and angles by 50% of theirs, ring order shuffled.
Rings seeded_start(int pairs, uint32_t seed) {
  Rng rng(seed);
  Rings g;
  const double dr = 0.7 / pairs, dth = std::numbers::pi / pairs;
  for (int i = 0; i < pairs; ++i) {
    g.r.push_back(0.2 + dr * (i + 0.5) + 0.3 * dr * rng.symmetric());
    g.th.push_back(dth * i + 0.5 * dth * rng.symmetric());
  }
  for (int i = pairs - 1; i > 0; --i) std::swap(g.r[i], g.r[rng.next() % (i + 1)]);
  return g;
}

// One coordinate's move by delta; radii and angles step together (an angle step moves the point
// by about r * delta_theta, so angles take delta / r).
void nudge(Rings& g, size_t coord, double delta) {
  const size_t i = coord / 2;
  if (coord % 2 == 0) {
    g.r[i] += delta;
  } else {
    g.th[i] += delta / std::max(g.r[i], 0.2);
  }
}

// Coordinate descent with shrinking steps: try +-step on each coordinate, then a few seeded random
// directions (they cross the ridges of the max/min structure), keep any improvement, halve the
// step after a sweep without one, stop below a quarter pixel. Returns the rings and *score.
Rings descend(Rings g, int raster, double step, double gap, uint32_t seed, double* score) {
  const std::vector<HalfPixel> px = upper_half_pixels(raster);
  Rng rng(seed);
  double best = inequality(paired_shares(px, g));
  const double min_step = 0.25 * 2.0 / raster;
  for (int evals = 0; step >= min_step && evals < 4000;) {
    bool improved = false;
    for (size_t c = 0; c < 2 * g.r.size(); ++c) {
      for (double sign : {1.0, -1.0}) {
        Rings t = g;
        nudge(t, c, sign * step);
        if (!admissible(t, gap)) continue;
        const double e = inequality(paired_shares(px, t));
        ++evals;
        if (e < best) {
          best = e, g = t, improved = true;
          break;
        }
      }
    }
    for (int t = 0; t < kRandomTries && !improved; ++t) {
      Rings r = g;
      for (size_t c = 0; c < 2 * g.r.size(); ++c) nudge(r, c, step * rng.symmetric());
      if (!admissible(r, gap)) continue;
      const double e = inequality(paired_shares(px, r));
      ++evals;
      if (e < best) best = e, g = r, improved = true;
    }
    if (!improved) step *= 0.5;
  }
  *score = best;
  return g;
}

float spread_of(const std::vector<float>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi / *lo;
}

glm::vec3 hue_rgb(float h) {
  const glm::vec3 k = glm::vec3(5.0f, 3.0f, 1.0f) + 6.0f * h;
  glm::vec3 c;
  for (int i = 0; i < 3; ++i) {
    const float t = std::fmod(k[i], 6.0f);
    c[i] = 1.0f - 0.8f * std::max(0.0f, std::min({t, 4.0f - t, 1.0f}));
  }
  return c;
}

size_t nearest(const std::vector<glm::vec2>& pts, glm::vec2 q) {
  size_t k = 0;
  float best = INFINITY;
  for (size_t i = 0; i < pts.size(); ++i) {
    const glm::vec2 d = q - pts[i];
    const float e = d.x * d.x + d.y * d.y;
    if (e < best) best = e, k = i;
  }
  return k;
}

}  // namespace

std::vector<float> ssao_sample_volumes(const std::vector<glm::vec2>& points, int raster) {
  if (points.empty() || raster < 1) return {};
  std::vector<double> acc(points.size(), 0.0);
  const double area = 4.0 / (double(raster) * raster);
  for (int j = 0; j < raster; ++j) {
    const double y = pixel_centre(j, raster);
    for (int i = 0; i < raster; ++i) {
      const double x = pixel_centre(i, raster), q = 1.0 - x * x - y * y;
      if (q > 0) acc[nearest(points, glm::vec2(float(x), float(y)))] += 2.0 * std::sqrt(q) * area;
    }
  }
  return std::vector<float>(acc.begin(), acc.end());
}

Result<SsaoPattern> make_ssao_pattern(int pairs, int raster, uint32_t seed) {
  if (pairs < 1 || pairs > 8)
    return bad_input("pattern: pairs " + std::to_string(pairs) + ": expected 1..8");
  if (raster < 16 || raster > 4096)
    return bad_input("pattern: raster " + std::to_string(raster) + ": expected 16..4096");
  const double gap = min_ring_gap(pairs);
  Rings g;
  double best = INFINITY, score = 0;
  for (int s = 0; s < kStarts; ++s) {
    const uint32_t start_seed = seed * kStarts + s;
    Rings t = descend(seeded_start(pairs, start_seed), std::min(kSearchRaster, raster), 0.04, gap,
                      start_seed, &score);
    if (score < best) best = score, g = t;
  }
  if (raster > kSearchRaster) g = descend(g, raster, 2.0 / kSearchRaster, gap, seed, &score);
  SsaoPattern p;
  p.pairs = pairs;
  p.raster = raster;
  p.points = rings_to_points(g);
  const std::vector<float> v = ssao_sample_volumes(p.points, raster);
  double total = 0;
  for (float x : v) total += x;
  for (float x : v) p.volume.push_back(float(x / total));
  p.spread = spread_of(p.volume);
  return p;
}

const SsaoPattern& default_ssao_pattern() {
  static const SsaoPattern pattern = make_ssao_pattern(3).value();
  return pattern;
}

namespace {

// Bayer index matrix of a power-of-two size: M(2n) = [[4M, 4M+2], [4M+3, 4M+1]].
std::vector<int> bayer_matrix(int size) {
  std::vector<int> m{0};
  for (int n = 1; n < size; n *= 2) {
    std::vector<int> next(4 * n * n);
    const int offset[2][2] = {{0, 2}, {3, 1}};  // [block row][block column]
    for (int y = 0; y < 2 * n; ++y)
      for (int x = 0; x < 2 * n; ++x)
        next[y * 2 * n + x] = 4 * m[(y % n) * n + (x % n)] + offset[y / n][x / n];
    m = std::move(next);
  }
  return m;
}

}  // namespace

std::vector<float> ssao_rotation_tile(int size, float jitter, uint32_t seed) {
  if (size < 1 || size > 64 || (size & (size - 1)) != 0) return {};
  const std::vector<int> order = bayer_matrix(size);
  const double pi = std::numbers::pi, spacing = pi / (size * size);
  Rng rng(seed);
  std::vector<float> tile;
  for (int k : order) {
    double a = spacing * (k + 0.5 * jitter * rng.symmetric());
    a = std::fmod(a + pi, pi);
    tile.push_back(std::min(float(a), std::nextafter(float(pi), 0.0f)));
  }
  return tile;
}

Result<std::vector<uint8_t>> pattern_picture(const SsaoPattern& pattern, int size) {
  if (size < 16 || size > 8192)
    return bad_input("pattern: picture size " + std::to_string(size) + ": expected 16..8192");
  if (pattern.points.empty()) return bad_input("pattern: no samples to draw");
  std::vector<uint8_t> rgba(size_t(size) * size * 4, 0);
  const float dot = std::max(2.5f, size / 100.0f) * 2.0f / size;
  const auto m = float(pattern.points.size());
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      const glm::vec2 q(float(pixel_centre(i, size)), -float(pixel_centre(j, size)));
      const float r2 = q.x * q.x + q.y * q.y;
      uint8_t* px = &rgba[(size_t(j) * size + i) * 4];
      px[3] = 255;
      if (r2 >= 1.0f) continue;
      const size_t k = nearest(pattern.points, q);
      const float d = glm::length(q - pattern.points[k]) / dot;
      glm::vec3 c = hue_rgb(float(k) / m) * (0.3f + 0.7f * std::sqrt(1.0f - r2));
      if (d < 1.0f) c = glm::vec3(d < 0.7f ? 1.0f : 0.0f);
      for (int ch = 0; ch < 3; ++ch) px[ch] = uint8_t(std::lround(255.0f * c[ch]));
    }
  }
  return rgba;
}

std::string pattern_json(const SsaoPattern& pattern) {
  nlohmann::json j;
  j["pairs"] = pattern.pairs;
  j["raster"] = pattern.raster;
  j["points"] = nlohmann::json::array();
  for (const glm::vec2& p : pattern.points) j["points"].push_back({p.x, p.y});
  j["volume"] = pattern.volume;
  j["spread"] = pattern.spread;
  return j.dump(2);
}

}  // namespace twinlight::core
