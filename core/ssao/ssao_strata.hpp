// ssao_strata.hpp: the per-pixel samples of vo's stratified estimator (docs/ssao.md). The unit
// disk, each line weighted by its chord, is cut into `pairs` rings of equal volume; each pixel
// draws one mirrored pair in each ring, at a radius and an angle of its own. Over the rotation
// tile the pixels' samples cover the rings evenly, so the 5x5 filter averages a quadrature of
// 16 x 2 x pairs lines where a fixed pattern would leave 2 x pairs + 1, and the fixed pattern's
// quadrature bias (at a concave edge, where a line's share steps from the floor's to 1 as it
// crosses onto the wall) becomes noise the filter removes.
#pragma once

#include <vector>

#include <glm/vec2.hpp>

namespace twinlight::core {

// The share of the unit sphere's volume whose lines pass within radius r of the disk's centre:
// F(r) = 1 - (1 - r^2)^(3/2) (the chord-weighted area, normalised). r in [0, 1].
double ssao_volume_within(double r);

// Its inverse: the radius within which a share f of the volume lies. f in [0, 1].
double ssao_radius_of_volume(double f);

// The stratified samples of a rotation tile (core::ssao_rotation_tile): for tile entry k and ring
// i (pairs rings of equal volume, i = 0 innermost), the point p of that pixel's pair in ring i;
// its mirror is -p. Entry k's tile angle a_k, at angle level L (a_k ~ L pi / n for n entries),
// gives its offset into the rings, u_k = (bitreverse(L) + 0.5) / n: the entries' (angle, offset)
// form a Hammersley set, stratified in both at once. Ring i's sample lies at volume share
// (i + frac(u_k + i / pairs)) / pairs, at angle a_k + i pi / pairs. Row-major like the tile:
// points[k * pairs + i]. Each sample's weight is 1 / (2 pairs), and the estimate has no centre
// sample. The tile's size must be a power of two (it is: ssao_rotation_tile's) and pairs >= 1;
// otherwise empty.
std::vector<glm::vec2> ssao_stratified_points(const std::vector<float>& tile_angles, int pairs);

}  // namespace twinlight::core
