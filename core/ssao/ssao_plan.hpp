// ssao_plan.hpp: what the modern SSAO pass needs for a frame, computed in core: the method, the
// sphere radius and its projection to pixels, the paired sample pattern with each sample's volume
// (core/ssao/ssao_pattern.hpp, the `twinlight pattern` tool's output), the rotation tile, the dense
// reference grid, and the cross-bilateral filter's depth threshold.
//
// The estimator (the talk's line integrals, docs/ssao.md): for a pixel at view depth z
// with sphere radius R, a sample at unit-disk offset p stands for the line through the sphere at
// p, of half-length h = R sqrt(1 - |p|^2), parallel to the view axis. The depth z_s read at the
// sample's texel lies on the view ray through it, not on the line: taking the surface planar from
// the centre to that point, it crosses the line d = z (1 - z / z_s) behind the centre (similar
// triangles). Plain z_s - z makes the pairs on a tilted plane asymmetric under perspective
// (measured at 60 degrees: mean 0.4933, 99th-percentile error 0.038, against a 0.03 goal
// allows; see tests/modern/ssao_test.cpp). A sample off the screen is invalid too. The line's
// occupied share is clamp((h - d) / (2h), 0, 1). A sample entirely in front of the sphere (d < -h:
// a foreground occluder) is invalid and takes 1 minus its mirrored partner's value; both invalid
// give 0.5 each. The centre adds 0.5. Weights are the samples' volumes, summing to 1, so a flat
// plane reads 0.5.
//
// Visibility in the final colour: ambient * clamp(2 (1 - ao), 0, 1), so 0.5 (a plane: nothing in
// the way) is fully visible and 1 is black; the `ambient` AOV stays unoccluded (the legacy path
// has no SSAO, and the AOV compares the rigs).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "core/base/ssao_method.hpp"

namespace twinlight::core {


struct SsaoPlan {
  SsaoMethod method = SsaoMethod::kOff;
  bool reference = false;  // also compute ao_reference (dense lines; slow, for tests and reports)
  float radius = 0.5f;     // world metres
  float pixels_per_unit = 1;  // radius_px = radius * pixels_per_unit / z, from the projection
  float max_radius_px = 64.0f;
  std::vector<glm::vec2> points;  // sample 0 the centre, then mirrored pairs
  std::vector<float> weights;     // the samples' volumes, summing to 1
  int tile_size = 4;
  std::vector<float> tile_angles;  // row-major tile_size^2 rotations
  int reference_grid = 64;         // ao_reference: G x G lines over the disk, chord-weighted
  float depth_threshold = 0.05f;   // bilateral: a tap is kept when |z - z0| < threshold * z0
  // The pair rule's concave price, narrowed (a continuity test): a sample in front of its line is
  // a foreground occluder (pair rule) when the surface seen there is far from the pixel's point,
  // but at a concave corner that surface is the adjoining wall, within the sphere's reach, and the
  // line behind it lies in solid matter. With distance s from the pixel's point to the seen
  // surface, the invalid sample's value moves from the pair rule's toward 1 (occupied) by
  // clamp(connect - s / R, 0, 1): fully at s <= (connect - 1) R, not at all from connect R on. On
  // a plane an in-front sample's surface is always farther than R (s^2 > (rR)^2 + h^2 = R^2), and
  // an occluder floating more than connect R in front leaves no halo. 0 turns it off. With
  // second_front no line on the screen is left to the pair rule, so it changes nothing there.
  float connect = 0.0f;
  // kVolumetric: a second depth layer, the nearest back face (front faces culled), bounds each
  // line's occupied interval: [front, back] instead of [front, infinity). A sample whose front
  // surface lies in front of the sphere is then measured, not guessed, wherever that object
  // reaches into the sphere (back >= -h): at a concave corner the adjoining wall's line is solid
  // through the sphere (share 1, where the pair rule read 1 minus the partner), and a thin wall
  // is known to be thin. An object wholly in front (back < -h) stays invalid: the pair rule, so a
  // floating occluder leaves no halo. Where no back face lies behind the front one (open meshes,
  // the background) the interval is open as before.
  bool back_faces = false;
  // With back_faces: a third layer, the nearest front face behind the first surface seen (drawn in
  // one pass with the back faces, which then give the nearest back face behind it). Every
  // line on screen is then measured, occupied over [front, back] and from the second front face
  // on (its own back face taken to lie behind the sphere); only a line off the screen is left to
  // the pair rule. Under an eave the eave's underside is no end of matter, for the wall behind it
  // begins within the sphere; behind a ball resting on the floor the floor goes on; an object
  // wholly in front shows what lies behind it instead of being guessed at, so a floating occluder
  // leaves no halo because the wall behind it is seen.
  // Solids that touch follow from it: a wall standing on the floor ends, seen from above, at its
  // underside, a back face, but the floor's top face begins there, so the line stays occupied;
  // two walls meeting at a corner and the overlapping parts of one mesh do the same.
  bool second_front = false;
  // kVolumetric: the stratified estimator (core/ssao/ssao_strata.hpp). Tile entry k draws one
  // mirrored pair in each of stratum_pairs rings of equal volume, strata[k * stratum_pairs + i]
  // (the rotation already applied), each sample weighted 1 / (2 stratum_pairs), no centre sample;
  // points and weights are then unused. The fixed pattern's quadrature of a concave edge's step
  // is biased the same way in every pixel, which no filter removes; these samples differ from
  // pixel to pixel, and the filter averages them into a finer quadrature. 0: the fixed pattern.
  int stratum_pairs = 0;
  std::vector<glm::vec2> strata;
  // kPoints: 16 points of the unit ball (8 Halton 2, 3, 5 and their mirrors, so that a plane reads
  // 0.5: the rival at its best), turned per pixel about the view axis by
  // the same tile; a point is occluded when the depth buffer's surface there is in front of it.
  std::vector<glm::vec3> ball_points;
  // kHorizon: GTAO-style horizon search, cosine-weighted. Per pixel, slices through the view
  // vector at screen angles slice_angles[k] + tile angle / slices (the tile's [0, pi) spread over
  // one slice spacing); along each slice, both sides, steps at step_radii[j] * the sphere's pixel
  // radius. A step's view-space point within the world radius R raises that side's horizon; the
  // normal (from the depth buffer) clamps it; the cosine-weighted visible arc between the two
  // horizons is integrated in closed form (the paper's equation 10), times the projected normal's
  // length. The paper averages the slices, which is exact only over all slice angles: with 2 slices
  // a plane tilted 60 degrees reads 0.95..1.04 by angle (ao's 99th-percentile error 0.037 after
  // the filter). Here the slices' sum is divided by the sum of the same integrals with nothing
  // above the tangent plane (proj_len (cos n + n sin n) a slice; their mean over all angles is 1):
  // a ratio estimator, exactly 1 on any plane. Visibility v, 0 fully enclosed. It estimates
  // cosine-weighted visibility within R, not volume; it is reported on the volumetric scale as
  // ao = 1 - v / 2, so that a plane reads 0.5 and the final colour's visibility clamp(2 (1 - ao))
  // is v itself (core/reference/ao_cosine_truth.hpp computes its own reference on that scale).
  std::vector<float> slice_angles;  // radians, 2 slices by default
  std::vector<float> step_radii;    // fractions of the projected radius, 4 steps per side
};

// The 5-tap Gaussian of the cross-bilateral filter (sigma 1), normalised.
inline constexpr float kBilateralWeights[5] = {0.05449f, 0.24420f, 0.40262f, 0.24420f, 0.05449f};

SsaoPlan plan_ssao(SsaoMethod method, bool reference, float radius, const glm::mat4& projection,
                   int height);

}  // namespace twinlight::core
