// overlay.hpp: a pass that redraws already-drawn geometry over the picture: the same depth
// (LEQUAL), no depth writes, blended by (src, dst).
#pragma once

#include "backend_legacy/gl14_device.hpp"

namespace twinlight::legacy {

inline void begin_overlay(Gl14Device& d, GLenum src, GLenum dst) {
  auto& gl = d.gl;
  gl.DepthFunc(GL_LEQUAL);
  gl.DepthMask(GL_FALSE);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(src, dst);
}

inline void end_overlay(Gl14Device& d) {
  d.gl.Disable(GL_BLEND);
  d.gl.DepthMask(GL_TRUE);
  d.gl.DepthFunc(GL_LESS);
}

}  // namespace twinlight::legacy
