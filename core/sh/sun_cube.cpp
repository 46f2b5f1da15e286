#include "core/sh/sun_cube.hpp"

#include <algorithm>
#include <cmath>

#include "core/sh/normal_cube.hpp"

namespace twinlight::core {
namespace {

// lround of x in [0, 255] without the libm call (this runs for every texel of two cubes a frame):
// the fraction x - trunc(x) is exact, where x + 0.5 may round up from just below a half.
uint8_t round_half_up(float x) {
  const uint8_t whole = static_cast<uint8_t>(x);
  return static_cast<uint8_t>(whole + (x - float(whole) >= 0.5f ? 1 : 0));
}

}  // namespace

SunCube bake_sun_cube(const glm::vec3& sun_dir_view, const glm::vec3& radiance, float gain,
                      int size) {
  SunCube cube;
  cube.size = size;
  cube.gain = gain;
  const glm::vec3 l = glm::normalize(sun_dir_view);
  const glm::vec3 c = radiance * gain;
  for (int f = 0; f < 6; ++f) {
    std::vector<uint8_t>& face = cube.rgba[f];
    face.resize(static_cast<size_t>(size) * size * 4);
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        const glm::vec3 n = cube_face_direction(f, (i + 0.5f) / size, (j + 0.5f) / size);
        const float ndl = std::max(0.0f, glm::dot(n, l));
        uint8_t* texel = &face[4 * (static_cast<size_t>(j) * size + i)];
        for (int k = 0; k < 3; ++k) texel[k] = round_half_up(std::clamp(c[k] * ndl, 0.0f, 1.0f) * 255.0f);
        texel[3] = 255;
      }
    }
  }
  return cube;
}

std::vector<glm::vec3> sun_cube_directions(int size) {
  std::vector<glm::vec3> d;
  d.reserve(static_cast<size_t>(6) * size * size);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) d.push_back(cube_face_direction(f, (i + 0.5f) / size, (j + 0.5f) / size));
  return d;
}

std::array<SunCube, 2> bake_sun_cube_pair(const glm::vec3& sun_dir_view, const glm::vec3& radiance,
                                          float gain_a, float gain_b, int size,
                                          const std::vector<glm::vec3>& directions) {
  std::array<SunCube, 2> cubes;
  const glm::vec3 l = glm::normalize(sun_dir_view);
  const float gains[2] = {gain_a, gain_b};
  glm::vec3 c[2];
  for (int k = 0; k < 2; ++k) {
    cubes[k].size = size;
    cubes[k].gain = gains[k];
    c[k] = radiance * gains[k];
  }
  const size_t face_texels = static_cast<size_t>(size) * size;
  for (int f = 0; f < 6; ++f) {
    for (SunCube& cube : cubes) cube.rgba[f].resize(face_texels * 4);
    for (size_t t = 0; t < face_texels; ++t) {
      const float ndl = std::max(0.0f, glm::dot(directions[f * face_texels + t], l));
      for (int k = 0; k < 2; ++k) {
        uint8_t* texel = &cubes[k].rgba[f][4 * t];
        for (int ch = 0; ch < 3; ++ch)
          texel[ch] = round_half_up(std::clamp(c[k][ch] * ndl, 0.0f, 1.0f) * 255.0f);
        texel[3] = 255;
      }
    }
  }
  return cubes;
}

namespace {

// The lit cube's texels from each texel's ambient (sh_eval's sum, by `ambient_at`).
template <class AmbientAt>
LitCube lit_cube_from(const glm::vec3& sun_dir_view, const glm::vec3& radiance, float exposure,
                      int size, const std::vector<glm::vec3>& directions,
                      const AmbientAt& ambient_at) {
  const glm::vec3 l = glm::normalize(sun_dir_view);
  const size_t texels = static_cast<size_t>(6) * size * size;
  std::vector<glm::vec3> lit(texels);
  float peak = 0.0f;
  for (size_t t = 0; t < texels; ++t) {
    const glm::vec3& n = directions[t];
    const glm::vec3 ambient = glm::clamp(exposure * ambient_at(t), 0.0f, 2.0f);
    lit[t] = ambient + exposure * radiance * std::max(0.0f, glm::dot(n, l));
    peak = std::max({peak, lit[t].r, lit[t].g, lit[t].b});
  }
  LitCube out;
  out.scale = peak <= 1.0f ? 1 : peak <= 2.0f ? 2 : 4;
  SunCube& cube = out.table;
  cube.size = size;
  cube.gain = exposure / float(out.scale);
  const float to_unit = 1.0f / float(out.scale);
  const size_t face_texels = texels / 6;
  for (int f = 0; f < 6; ++f) {
    cube.rgba[f].resize(face_texels * 4);
    for (size_t t = 0; t < face_texels; ++t) {
      const glm::vec3& v = lit[f * face_texels + t];
      uint8_t* texel = &cube.rgba[f][4 * t];
      for (int ch = 0; ch < 3; ++ch)
        texel[ch] = round_half_up(std::clamp(v[ch] * to_unit, 0.0f, 1.0f) * 255.0f);
      texel[3] = 255;
    }
  }
  return out;
}

}  // namespace

LitCube bake_lit_cube(const Sh9& view_sh, const glm::vec3& sun_dir_view, const glm::vec3& radiance,
                      float exposure, int size, const std::vector<glm::vec3>& directions) {
  return lit_cube_from(sun_dir_view, radiance, exposure, size, directions,
                       [&](size_t t) { return sh_eval(view_sh, directions[t]); });
}

CubeBasis cube_basis(const std::vector<glm::vec3>& directions) {
  CubeBasis basis(directions.size());
  for (size_t t = 0; t < directions.size(); ++t) basis[t] = sh_basis(directions[t]);
  return basis;
}

LitCube bake_lit_cube(const Sh9& view_sh, const glm::vec3& sun_dir_view, const glm::vec3& radiance,
                      float exposure, int size, const std::vector<glm::vec3>& directions,
                      const CubeBasis& basis) {
  // sh_eval's sum in its order, so the bytes are bake_lit_cube's without the basis.
  return lit_cube_from(sun_dir_view, radiance, exposure, size, directions, [&](size_t t) {
    glm::vec3 sum(0.0f);
    for (int i = 0; i < 9; ++i) sum += view_sh[i] * basis[t][i];
    return sum;
  });
}

int sun_combiner_scale(const glm::vec3& radiance, float exposure) {
  const float peak = exposure * std::max({radiance.r, radiance.g, radiance.b});
  for (int scale : {1, 2}) {
    if (peak <= float(scale)) return scale;
  }
  return 4;
}

}  // namespace twinlight::core
