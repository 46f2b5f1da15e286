// shadow_error.hpp: a backend's shadow AOV against shadow_reference, where it reaches the picture.
// A surface facing away from the sun is dark whatever its shadow says (the reference holds 0
// there, and a backend's mask may hold anything), so the figure that counts is over the surfaces
// facing the sun (`direct` > 0). The figure over every covered pixel is kept beside it, raw.
#pragma once

#include <cmath>
#include <cstddef>

#include "core/base/frame.hpp"
#include "core/reference/shadow_truth.hpp"

namespace twinlight::core {

struct ShadowErrorPart {
  double mean_abs = NAN;     // mean |shadow - reference|
  double wrong_share = NAN;  // share of pixels on the other side of 0.5
  size_t pixels = 0;
};

struct ShadowError {
  ShadowErrorPart lit_facing;  // covered, and `direct` > 0: the figure that reaches the picture
  ShadowErrorPart all;         // every covered pixel, back faces included (raw)
};

// Over the pixels where the backend's `depth` and the reference's agree to 0.5 % (the same
// surface). `direct` is the backend's direct AOV (only its sign is read).
ShadowError shadow_error(const Aov& shadow, const Aov& depth, const Aov& direct,
                         const ShadowReference& ref);

}  // namespace twinlight::core
