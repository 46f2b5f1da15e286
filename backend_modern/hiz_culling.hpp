// hiz_culling.hpp: occlusion culling of the main view on the GPU (core::Occlusion::kHiZ). From
// the depth pre-pass, a pyramid of farthest depths (level l: a texel per 2^(l+1) pixels a side,
// the levels one after another in a storage buffer); then a compute pass tests each staged
// main-pass command's box (DrawItem::query_box_view) against the pyramid level where the box
// spans at most 5x5 texels, and sets the command of every box found behind it to draw no
// instance. When the stream holds a copy of the commands for vo's depth layers, the same
// dispatch culls it with each box grown by the SSAO radius. Nothing goes back to the CPU before
// the main pass; the counts (tested, occluded, layer_occluded) are read after it.
#pragma once

#include <vector>

#include "backend_modern/draw_stream.hpp"
#include "backend_modern/gl_device.hpp"
#include "core/base/error.hpp"
#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

class HizCulling {
 public:
  explicit HizCulling(GlDevice& d) : d_(d) {}
  ~HizCulling();
  core::Status init();
  // Builds the pyramid from `depth` (the pre-pass's, plan.width x plan.height) and culls the
  // commands `stream` has staged, whose draws are `slots` (indices into plan.draws), in order.
  void cull(const core::FramePlan& plan, GLuint depth, DrawStream& stream,
            const std::vector<int>& slots);
  // After the main pass: adds hiz_tested and occluded to frame->counters, and layer_occluded
  // when the stream kept a copy of the commands for the depth layers.
  void read_counts(core::Frame* frame);
  int levels() const { return levels_; }

 private:
  GlDevice& d_;
  GLuint from_depth_ = 0, reduce_ = 0, cull_ = 0;  // programs
  GLuint pyramid_ = 0, boxes_ = 0, counts_ = 0;  // buffers
  static constexpr int kMaxLevels = 16;
  int width_ = 0, height_ = 0, levels_ = 0;
  int level_size_[kMaxLevels][2] = {};
  GLuint level_offset_[kMaxLevels] = {};
  bool culled_ = false, layers_culled_ = false;
  struct Box {
    float box_view[16];
    GLuint flags[4];  // [0]: tested
  };
  std::vector<Box> scratch_;
  void ensure(int width, int height);
};

}  // namespace twinlight::modern
