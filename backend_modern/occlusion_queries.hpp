// occlusion_queries.hpp: the talk's occlusion culling for the main view. Right after the depth
// pre-pass, one GL_ANY_SAMPLES_PASSED query per main draw, drawing its box (planned in core:
// DrawItem::query_box_view) against the pre-pass depth with no writes; the results are read after
// the SSAO and shadow passes, when they have long come back, and the main pass skips every draw
// no sample of whose box passed. A draw core did not mark for a query (the near plane could cut
// its box) counts as visible.
#pragma once

#include <vector>

#include "backend_modern/gl_device.hpp"
#include "core/base/error.hpp"
#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

class OcclusionQueries {
 public:
  explicit OcclusionQueries(GlDevice& d) : d_(d) {}
  ~OcclusionQueries();
  core::Status init();
  // Issues the queries into the pre-pass framebuffer `depth_fbo` (its depth attachment is read).
  void issue(const core::FramePlan& plan, GLuint depth_fbo);
  // Waits for the results; visible()[d] says whether draw d goes into the main pass. Adds the
  // counts to frame->counters (occlusion_queries, occluded).
  void read(const core::FramePlan& plan, core::Frame* frame);
  const std::vector<uint8_t>& visible() const { return visible_; }
  bool issued() const { return issued_; }

 private:
  GlDevice& d_;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0, ibo_ = 0;
  std::vector<GLuint> queries_;  // one per draw, grown as needed
  std::vector<uint8_t> visible_;
  bool issued_ = false;
};

}  // namespace twinlight::modern
