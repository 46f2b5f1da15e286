// ssao_error.hpp: an SSAO estimate's error where it reaches the picture. The final colour takes
// visibility v = clamp(2 (1 - ao), 0, 1) (core/ssao/ssao_plan.hpp), which hides every ao below
// 0.5; so the error that shows is the RMSE of v against v(truth), beside the raw ao RMSE. The
// error splits into sampling (the estimate against its own dense limit, same depth buffer, same
// rule) and bias (that dense limit against the truth).
#pragma once

#include "core/base/frame.hpp"

namespace twinlight::core {

// v = clamp(2 (1 - ao), 0, 1), pixel by pixel.
Aov ao_visibility(const Aov& ao);

struct SsaoError {
  double rmse_ao = 0.0;  // raw ao against the truth
  double rmse_v = 0.0;   // v(ao) against v(truth): what the picture shows
};

// Over the covered pixels (depth > 0); NaN where none are covered (core/reference/stats.hpp).
SsaoError ssao_error(const Aov& ao, const Aov& truth, const Aov& depth);

struct SsaoErrorSplit {
  SsaoError total;     // estimate against the truth
  SsaoError sampling;  // estimate against its dense limit
  SsaoError bias;      // dense limit against the truth
};
SsaoErrorSplit ssao_error_split(const Aov& ao, const Aov& dense, const Aov& truth,
                                const Aov& depth);

}  // namespace twinlight::core
