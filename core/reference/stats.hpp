// stats.hpp: the two summary numbers the applications print (report, bench, its --ssao-compare
// and --shadow-compare): the median of a sample and the RMSE of an AOV against a truth over the
// covered pixels. One definition each, so every page and JSON agrees; both are NaN when there is
// nothing to summarise (print it as "n/a" or JSON null, never as 0).
#pragma once

#include <vector>

#include "core/base/frame.hpp"

namespace twinlight::core {

// The upper median (v[n / 2] of the sorted sample, as the project has always used); NaN when
// empty.
double median(std::vector<double> v);

// sqrt(mean((a - truth)^2)) over the pixels whose depth is > 0 (first channel of each); NaN when
// no pixel is covered or the sizes differ.
double rmse_covered(const Aov& a, const Aov& truth, const Aov& depth);

}  // namespace twinlight::core
