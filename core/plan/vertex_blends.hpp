// vertex_blends.hpp: the legacy path's volume blend at each vertex of each draw. Only the draws
// that a volume's proxy reaches hold values; every other draw reads an empty list (0 at each of
// its vertices). A town of 100k draws with a few volumes then holds a few lists, not 100k.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace twinlight::core {

class VertexBlends {
 public:
  // `draws` draws, every one empty.
  void reset(std::size_t draws);
  // The list of draw d, to be filled; draws are given in increasing order.
  std::vector<float>& add(std::size_t d);
  // The blend at each vertex of draw d (empty: 0 at each).
  const std::vector<float>& operator[](std::size_t d) const;
  std::size_t size() const { return draws_; }
  std::size_t filled() const { return lists_.size(); }  // how many draws hold values

 private:
  std::size_t draws_ = 0;
  std::vector<std::pair<std::size_t, std::vector<float>>> lists_;  // (draw, per-vertex blend)
};

}  // namespace twinlight::core
