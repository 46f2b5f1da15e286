#include "core/plan/vertex_blends.hpp"

#include <algorithm>
#include <cassert>

namespace twinlight::core {

void VertexBlends::reset(size_t draws) {
  draws_ = draws;
  lists_.clear();
}

std::vector<float>& VertexBlends::add(size_t d) {
  assert(d < draws_ && (lists_.empty() || lists_.back().first < d));
  return lists_.emplace_back(d, std::vector<float>{}).second;
}

const std::vector<float>& VertexBlends::operator[](size_t d) const {
  static const std::vector<float> kNone;
  const auto it = std::lower_bound(lists_.begin(), lists_.end(), d,
                                   [](const auto& entry, size_t draw) { return entry.first < draw; });
  return it != lists_.end() && it->first == d ? it->second : kNone;
}

}  // namespace twinlight::core
