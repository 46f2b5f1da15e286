#include "core/reference/ssao_error.hpp"

#include <algorithm>

#include "core/reference/stats.hpp"

namespace twinlight::core {

Aov ao_visibility(const Aov& ao) {
  Aov v;
  v.channels = 1;
  v.data.resize(ao.data.size() / size_t(std::max(ao.channels, 1)));
  for (size_t i = 0; i < v.data.size(); ++i)
    v.data[i] = std::clamp(2.0f * (1.0f - ao.data[i * size_t(ao.channels)]), 0.0f, 1.0f);
  return v;
}

SsaoError ssao_error(const Aov& ao, const Aov& truth, const Aov& depth) {
  return {rmse_covered(ao, truth, depth),
          rmse_covered(ao_visibility(ao), ao_visibility(truth), depth)};
}

SsaoErrorSplit ssao_error_split(const Aov& ao, const Aov& dense, const Aov& truth,
                                const Aov& depth) {
  return {ssao_error(ao, truth, depth), ssao_error(ao, dense, depth), ssao_error(dense, truth, depth)};
}

}  // namespace twinlight::core
