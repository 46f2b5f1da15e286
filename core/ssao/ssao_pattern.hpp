// ssao_pattern.hpp: the 2D sample pattern of line-integral SSAO (docs/ssao.md) and its
// per-pixel rotation tile. Computed on the CPU, once, so the shader's pattern, the tests and
// `twinlight pattern` all read the same numbers (the talk's "Orion" pattern: a centre sample plus
// N pairs mirrored through the centre, each sample weighted by the share of the unit sphere's
// volume nearest to it, by the talk's brute-force raster method).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "core/base/error.hpp"

namespace twinlight::core {

// 2*pairs + 1 samples in the unit disk. points[0] is the centre (0,0); for pair i, points[1+2i]
// is p_i and points[2+2i] is exactly -p_i (stored once and negated, so the mirror is bitwise).
// volume[k] is sample k's share of the unit sphere's volume (its raster cell's chord integral),
// normalised so the shares sum to 1. spread = max/min of the shares over ALL samples, the centre
// included. raster is the resolution the shares were measured at.
struct SsaoPattern {
  int pairs = 0;
  std::vector<glm::vec2> points;
  std::vector<float> volume;
  float spread = 0.0f;
  int raster = 0;
};

// The talk's brute-force volumes for an arbitrary point set: the square [-1,1]^2 is rasterised at
// raster x raster, each pixel centre inside the unit disk goes to its nearest point (the lowest
// index on an exact tie) and adds the sphere's chord 2*sqrt(1 - x^2 - y^2) times the pixel area to
// it. Raw, not normalised: the volumes sum to the sphere's 4*pi/3 as raster grows. Empty when
// points is empty or raster < 1.
std::vector<float> ssao_sample_volumes(const std::vector<glm::vec2>& points, int raster);

// Iterates the pair points' radii and angles until the shares are as equal as the pairing allows:
// 6 seeded starts (equally spaced rings and angles, jittered, ring order shuffled), each run
// down by coordinate descent plus seeded random directions, with shrinking steps, on the shares'
// variance at raster 128; the best is polished the same way at `raster`. It keeps every radius in
// [0.05, 0.97] and any two radii at least min(0.12, 0.36/pairs) apart (several rings, not one
// circle: the talk's point). Deterministic for (pairs, raster, seed). The final shares are measured
// by ssao_sample_volumes at `raster`. pairs in 1..8 and raster in 16..4096; anything else is an
// error.
Result<SsaoPattern> make_ssao_pattern(int pairs, int raster = 512, uint32_t seed = 1);

// make_ssao_pattern(3), computed once (thread-safe static).
const SsaoPattern& default_ssao_pattern();

// The per-pixel rotation of the pattern: size*size angles equally spaced over [0, pi) (a paired
// pattern repeats every pi), angle index k at spacing pi/size^2, laid out by the ordered-dither
// (Bayer) index matrix so that neighbouring pixels never get neighbouring angles. For size 4:
//    0  8  2 10
//   12  4 14  6
//    3 11  1  9
//   15  7 13  5
// generalised to powers of two by M(2n) = [[4M, 4M+2], [4M+3, 4M+1]]. Each angle gets a seeded
// jitter, uniform in +-jitter * spacing / 2, and is wrapped into [0, pi). Row-major: the angle of
// pixel (x, y) is tile[(y % size) * size + (x % size)]. Within a tile no two horizontally or
// vertically adjacent entries are adjacent in angle order (cyclically, for size >= 4); across the
// tile's bottom/top edge the 4x4 Bayer matrix pairs 15|0 and 7|8. size must be a power of two in
// 1..64; any other size gives an empty vector.
std::vector<float> ssao_rotation_tile(int size = 4, float jitter = 0.15f, uint32_t seed = 7);

// A picture of the cells like the talk's: size x size RGBA8, each disk pixel coloured by its
// nearest sample (a distinct hue per sample, darker where the sphere's chord is shorter), the
// samples as white dots ringed in black, black outside the disk. Row 0 is the top (+y up).
// The command line writes it (`twinlight pattern --png`); core does no file I/O here.
Result<std::vector<uint8_t>> pattern_picture(const SsaoPattern& pattern, int size = 512);

// {"pairs", "raster", "points": [[x, y], ...], "volume": [...], "spread"}.
std::string pattern_json(const SsaoPattern& pattern);

}  // namespace twinlight::core
