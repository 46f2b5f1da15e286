#include "core/sh/environment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

namespace twinlight::core {
namespace {

constexpr double kPi = std::numbers::pi;

// The basis of core/sh/sh.hpp in double precision.
const double kY00 = 0.5 / std::sqrt(kPi);
const double kY1 = std::sqrt(3.0 / (4.0 * kPi));
const double kY2a = std::sqrt(15.0 / (4.0 * kPi));
const double kY20 = std::sqrt(5.0 / (16.0 * kPi));
const double kY22 = std::sqrt(15.0 / (16.0 * kPi));

std::array<double, 9> basis(const glm::dvec3& d) {
  const double x = d.x, y = d.y, z = d.z;
  return {kY00,
          kY1 * y,
          kY1 * z,
          kY1 * x,
          kY2a * x * y,
          kY2a * y * z,
          kY20 * (3.0 * z * z - 1.0),
          kY2a * x * z,
          kY22 * (x * x - y * y)};
}

double row_theta(int y, int height) {
  return (y + 0.5) * kPi / height;
}

// Column x's azimuth: phi = 2 pi (u - 0.5) = atan2(d.x, -d.z), in (-pi, pi).
double column_phi(int x, int width) {
  return 2.0 * kPi * ((x + 0.5) / width - 0.5);
}

// How many threads for `rows` rows of `width` texels: about a million texels each at least.
unsigned thread_count(unsigned asked, int rows, int width) {
  unsigned n = asked ? asked : std::max(1u, std::thread::hardware_concurrency());
  const long long texels = static_cast<long long>(rows) * width;
  n = static_cast<unsigned>(std::min<long long>(n, std::max(1LL, texels / (1LL << 20))));
  return std::clamp(n, 1u, 64u);
}

// Runs body(begin, end) over [0, count) split into `threads` contiguous parts.
template <class Body>
void parallel_ranges(int count, unsigned threads, const Body& body) {
  if (threads <= 1 || count <= 1) {
    body(0, count);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (unsigned t = 0; t < threads; ++t) {
    const int begin = static_cast<int>(static_cast<long long>(count) * t / threads);
    const int end = static_cast<int>(static_cast<long long>(count) * (t + 1) / threads);
    pool.emplace_back([&body, begin, end] { body(begin, end); });
  }
  for (std::thread& th : pool) th.join();
}

// One row's part of the right-hand side: sum over its texels of w L Y_i, 9 coefficients x RGB.
// Along a row theta is fixed, so with d = (s sin(phi), c, -s cos(phi)) every basis function is a
// factor of the row times one of 1, sin, cos, cos^2, sin cos of phi: five sums per channel.
struct RowResult {
  std::array<double, 27> rhs{};
  long long bad_texel = -1;  // the first texel of the row that is negative or not finite
};

RowResult project_row(const LatLongMap& map, int y, const std::vector<double>& sin_phi,
                      const std::vector<double>& cos_phi) {
  RowResult r;
  const int w = map.width;
  const float* row = map.rgb.data() + static_cast<size_t>(y) * w * 3;
  double a0[3] = {0, 0, 0}, as[3] = {0, 0, 0}, ac[3] = {0, 0, 0}, acc[3] = {0, 0, 0},
         asc[3] = {0, 0, 0};
  for (int x = 0; x < w; ++x) {
    const double sp = sin_phi[x], cp = cos_phi[x];
    for (int ch = 0; ch < 3; ++ch) {
      const float f = row[3 * x + ch];
      // Catches NaN, +-inf and negatives at once (-0 passes).
      if (!(f >= 0.0f && f <= std::numeric_limits<float>::max())) {
        if (r.bad_texel < 0) r.bad_texel = static_cast<long long>(y) * w + x;
        continue;
      }
      const double l = f;
      a0[ch] += l;
      as[ch] += l * sp;
      ac[ch] += l * cp;
      acc[ch] += l * cp * cp;
      asc[ch] += l * sp * cp;
    }
  }
  const double theta = row_theta(y, map.height);
  const double s = std::sin(theta), c = std::cos(theta);
  const double wt = latlong_texel_weight(y, map.width, map.height);
  for (int ch = 0; ch < 3; ++ch) {
    const double b[9] = {
        kY00 * a0[ch],
        kY1 * c * a0[ch],                                      // y
        -kY1 * s * ac[ch],                                     // z = -s cos
        kY1 * s * as[ch],                                      // x = s sin
        kY2a * s * c * as[ch],                                 // xy
        -kY2a * s * c * ac[ch],                                // yz
        kY20 * (3.0 * s * s * acc[ch] - a0[ch]),               // 3z^2 - 1
        -kY2a * s * s * asc[ch],                               // xz
        kY22 * (s * s * (a0[ch] - acc[ch]) - c * c * a0[ch]),  // x^2 - y^2
    };
    for (int i = 0; i < 9; ++i) r.rhs[3 * i + ch] = wt * b[i];
  }
  return r;
}

// The Gram matrix of the quadrature: G_ij = sum over texels of w Y_i Y_j. Along a row the
// products are trigonometric polynomials of degree <= 4 in phi, which W >= 5 equally spaced
// columns sum exactly, as do 9: so 9 azimuths a row stand for the row's W columns.
std::array<double, 81> gram_matrix(int width, int height) {
  std::array<double, 81> g{};
  constexpr int kPhi = 9;
  for (int y = 0; y < height; ++y) {
    const double theta = row_theta(y, height);
    const double wt = latlong_texel_weight(y, width, height) * width / kPhi;
    for (int k = 0; k < kPhi; ++k) {
      const double phi = 2.0 * kPi * ((k + 0.5) / kPhi - 0.5);
      const glm::dvec3 d(std::sin(theta) * std::sin(phi), std::cos(theta),
                         -std::sin(theta) * std::cos(phi));
      const std::array<double, 9> b = basis(d);
      for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j) g[9 * i + j] += wt * b[i] * b[j];
    }
  }
  return g;
}

// Solves G x = b for the three channels (G symmetric positive definite) by Cholesky.
std::array<double, 27> solve_spd(std::array<double, 81> g, std::array<double, 27> b) {
  for (int j = 0; j < 9; ++j) {
    double d = g[9 * j + j];
    for (int k = 0; k < j; ++k) d -= g[9 * j + k] * g[9 * j + k];
    g[9 * j + j] = std::sqrt(d);
    for (int i = j + 1; i < 9; ++i) {
      double v = g[9 * i + j];
      for (int k = 0; k < j; ++k) v -= g[9 * i + k] * g[9 * j + k];
      g[9 * i + j] = v / g[9 * j + j];
    }
  }
  for (int ch = 0; ch < 3; ++ch) {
    double z[9];
    for (int i = 0; i < 9; ++i) {
      double v = b[3 * i + ch];
      for (int k = 0; k < i; ++k) v -= g[9 * i + k] * z[k];
      z[i] = v / g[9 * i + i];
    }
    for (int i = 8; i >= 0; --i) {
      double v = z[i];
      for (int k = i + 1; k < 9; ++k) v -= g[9 * k + i] * b[3 * k + ch];
      b[3 * i + ch] = v / g[9 * i + i];
    }
  }
  return b;
}

}  // namespace

glm::dvec2 latlong_uv(const glm::dvec3& d) {
  const glm::dvec3 n = glm::normalize(d);
  return {0.5 + std::atan2(n.x, -n.z) / (2.0 * kPi), std::acos(std::clamp(n.y, -1.0, 1.0)) / kPi};
}

glm::dvec3 latlong_direction(double u, double v) {
  const double theta = v * kPi, phi = 2.0 * kPi * (u - 0.5);
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

glm::dvec3 latlong_texel_direction(int x, int y, int width, int height) {
  return latlong_direction((x + 0.5) / width, (y + 0.5) / height);
}

double latlong_texel_weight(int y, int width, int height) {
  return std::sin(row_theta(y, height)) * (kPi / height) * (2.0 * kPi / width);
}

glm::mat3 environment_rotation(float rotation_deg) {
  const double a = double(rotation_deg) * kPi / 180.0;
  const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
  // Columns: R x = (c, 0, -s), R y = y, R z = (s, 0, c): -Z turns toward -X for a > 0.
  return glm::mat3(glm::vec3(c, 0.0f, -s), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(s, 0.0f, c));
}

Result<Sh9> project_latlong(const LatLongMap& map, unsigned threads) {
  const std::string size = std::to_string(map.width) + "x" + std::to_string(map.height);
  if (map.height < kLatLongMinHeight || map.width != 2 * map.height) {
    return bad_input("not a 2:1 lat-long map of at least 8x4 texels: " + size);
  }
  if (map.rgb.size() != static_cast<size_t>(map.width) * map.height * 3) {
    return bad_input("expected " + size + " RGB texels, got " + std::to_string(map.rgb.size()) +
                     " floats");
  }
  std::vector<double> sin_phi(map.width), cos_phi(map.width);
  for (int x = 0; x < map.width; ++x) {
    const double phi = column_phi(x, map.width);
    sin_phi[x] = std::sin(phi);
    cos_phi[x] = std::cos(phi);
  }
  // One result a row, summed in row order afterwards: the same sum for any number of threads.
  std::vector<RowResult> rows(map.height);
  parallel_ranges(map.height, thread_count(threads, map.height, map.width), [&](int b, int e) {
    for (int y = b; y < e; ++y) rows[y] = project_row(map, y, sin_phi, cos_phi);
  });
  std::array<double, 27> rhs{};
  for (const RowResult& r : rows) {
    if (r.bad_texel >= 0) {
      const long long x = r.bad_texel % map.width, y = r.bad_texel / map.width;
      const float* t = map.rgb.data() + 3 * r.bad_texel;
      std::string what;
      for (int ch = 0; ch < 3 && what.empty(); ++ch) {
        if (std::isnan(t[ch]))
          what = "NaN";
        else if (std::isinf(t[ch]))
          what = "infinite";
        else if (t[ch] < 0.0f)
          what = "negative (" + std::to_string(t[ch]) + ")";
      }
      return bad_input("texel (" + std::to_string(x) + ", " + std::to_string(y) + ") is " + what +
                       ": radiance must be finite and >= 0");
    }
    for (int i = 0; i < 27; ++i) rhs[i] += r.rhs[i];
  }
  const std::array<double, 27> c = solve_spd(gram_matrix(map.width, map.height), rhs);
  Sh9 out{};
  for (int i = 0; i < 9; ++i) {
    out[i] = glm::vec3(static_cast<float>(c[3 * i]), static_cast<float>(c[3 * i + 1]),
                       static_cast<float>(c[3 * i + 2]));
  }
  return out;
}

Sh9 environment_to_sh(const EnvironmentDesc& env, const glm::mat3& rotation) {
  Sh9 radiance{};
  for (int i = 0; i < 9; ++i) radiance[i] = env.radiance_sh[i] * env.intensity;
  return sh_rotate(sh_from_radiance(radiance), rotation * environment_rotation(env.rotation_deg));
}

std::vector<glm::dvec3> latlong_irradiance_over_pi(const LatLongMap& map,
                                                   std::span<const glm::dvec3> normals,
                                                   unsigned threads) {
  std::vector<glm::dvec3> out(normals.size(), glm::dvec3(0.0));
  if (map.width <= 0 || map.height <= 0 ||
      map.rgb.size() != static_cast<size_t>(map.width) * map.height * 3) {
    return out;
  }
  std::vector<double> sin_phi(map.width), cos_phi(map.width), sin_t(map.height), cos_t(map.height),
      weight(map.height);
  for (int x = 0; x < map.width; ++x) {
    sin_phi[x] = std::sin(column_phi(x, map.width));
    cos_phi[x] = std::cos(column_phi(x, map.width));
  }
  for (int y = 0; y < map.height; ++y) {
    sin_t[y] = std::sin(row_theta(y, map.height));
    cos_t[y] = std::cos(row_theta(y, map.height));
    weight[y] = latlong_texel_weight(y, map.width, map.height);
  }
  const unsigned n_threads =
      threads ? threads : std::max(1u, std::min(16u, std::thread::hardware_concurrency()));
  parallel_ranges(static_cast<int>(normals.size()), n_threads, [&](int b, int e) {
    // n.d = s (n.x sin(phi) - n.z cos(phi)) + c n.y: the column part once per normal.
    std::vector<double> column(map.width);
    for (int k = b; k < e; ++k) {
      const glm::dvec3 n = normals[k];
      for (int x = 0; x < map.width; ++x) column[x] = n.x * sin_phi[x] - n.z * cos_phi[x];
      glm::dvec3 sum(0.0);
      for (int y = 0; y < map.height; ++y) {
        const float* row = map.rgb.data() + static_cast<size_t>(y) * map.width * 3;
        double r = 0, g = 0, bl = 0;
        for (int x = 0; x < map.width; ++x) {
          const double cosine = sin_t[y] * column[x] + cos_t[y] * n.y;
          if (cosine <= 0.0) continue;
          r += cosine * row[3 * x];
          g += cosine * row[3 * x + 1];
          bl += cosine * row[3 * x + 2];
        }
        sum += weight[y] * glm::dvec3(r, g, bl);
      }
      out[k] = sum / kPi;
    }
  });
  return out;
}

std::vector<glm::dvec3> fibonacci_sphere(int count) {
  std::vector<glm::dvec3> out;
  out.reserve(std::max(0, count));
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double y = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - y * y));
    const double phi = golden * i;
    out.emplace_back(r * std::cos(phi), y, r * std::sin(phi));
  }
  return out;
}

}  // namespace twinlight::core
