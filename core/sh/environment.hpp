// environment.hpp: an HDR environment map (an equirectangular, lat-long radiance image) as an
// ambient rig: its least-squares radiance SH9, then E(n) / pi as for sh9_radiance (core/sh/sh.hpp).
//
// THE MAPPING (chosen here only; docs/scene-file.md#rigenvironment-an-hdr-environment-map):
// a world direction d reads the texel at
//   u = 0.5 + atan2(d.x, -d.z) / (2 pi),   v = acos(d.y) / pi,   v = 0: the image's first row,
// so the image's centre looks along -Z and its top row is +Y; u grows toward +X. A rig's
// `rotation_deg` turns the map about +Y, counter-clockwise seen from above (a right-handed
// rotation about +Y): what the unturned map shows along d, the turned one shows along R d.
//
// THE PROJECTION: texel (x, y) stands for the direction of its centre, theta = (y + 0.5) pi / H,
// and weighs its solid angle sin(theta) dtheta dphi (dtheta = pi / H, dphi = 2 pi / W). The SH9
// is the weighted least-squares fit of the texels (the normal equations with the 9x9 Gram matrix of
// that quadrature, solved in double precision), so a map that is itself of bands 0..2 (a constant
// sky, 1 + d.y, ...) projects exactly. It is one pass over the texels, a reduction over rows on
// std::threads, with no allocation per texel.
#pragma once

#include <span>

#include <glm/glm.hpp>

#include "core/base/error.hpp"
#include "core/base/scene.hpp"
#include "core/sh/sh.hpp"

namespace twinlight::core {

// A lat-long radiance map in memory: RGB floats, row 0 = v = 0 (+Y), `rgb` of width*height*3.
struct LatLongMap {
  int width = 0;
  int height = 0;
  std::span<const float> rgb;
};

// The smallest map projected (the Gram matrix's azimuthal sum is exact from 5 columns up).
inline constexpr int kLatLongMinHeight = 4;

// The mapping above, and its inverse (unit direction; u, v in [0, 1]).
glm::dvec2 latlong_uv(const glm::dvec3& d);
glm::dvec3 latlong_direction(double u, double v);
// The direction of texel (x, y)'s centre in a width x height map.
glm::dvec3 latlong_texel_direction(int x, int y, int width, int height);
// The solid angle texel row y stands for, per texel: sin(theta) dtheta dphi.
double latlong_texel_weight(int y, int width, int height);

// The rotation of `rotation_deg`: about +Y, counter-clockwise seen from above.
glm::mat3 environment_rotation(float rotation_deg);

// The map's least-squares radiance SH9 (R&H order, as sh9_radiance). A map that is not 2:1, is
// smaller than 8x4, or has a texel that is negative, NaN or infinite is refused (the message names
// the first such texel, without the file name: callers prefix it). `threads` = 0: up to the
// hardware's, fewer for small maps; the result does not depend on it.
Result<Sh9> project_latlong(const LatLongMap& map, unsigned threads = 0);

// A rig's environment as ambient SH: E(n) / pi of `intensity` times the map turned by
// `rotation_deg`, then every direction multiplied by `rotation` (the rig's view rotation).
Sh9 environment_to_sh(const EnvironmentDesc& env, const glm::mat3& rotation = glm::mat3(1.0f));

// The truth the SH9 is measured against: E(n) / pi by brute force over every texel,
// (1 / pi) sum L(d) max(0, n.d) dOmega, with the projection's own texel weights. One value per
// normal (unit), the normals shared over up to `threads` threads.
std::vector<glm::dvec3> latlong_irradiance_over_pi(const LatLongMap& map,
                                                   std::span<const glm::dvec3> normals,
                                                   unsigned threads = 0);

// `count` unit normals evenly over the sphere (the Fibonacci lattice), for the error figures.
std::vector<glm::dvec3> fibonacci_sphere(int count);

}  // namespace twinlight::core
