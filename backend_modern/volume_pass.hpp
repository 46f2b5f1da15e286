// volume_pass.hpp: the talk's deferred ambient volumes. Each volume's proxy (a coarse ball or a
// cube, enlarged by scale_bias) is drawn by its back faces with no depth test, so every pixel whose
// ray crosses it is shaded once, also with the camera inside; the fragment rebuilds the surface
// point from the pre-pass depth and multiplies 1 - blend into an R32F buffer cleared to 1.
#pragma once

#include "backend_modern/gl_device.hpp"
#include "core/base/error.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

class VolumePass {
 public:
  explicit VolumePass(GlDevice& d) : d_(d) {}
  ~VolumePass();
  core::Status init();
  void draw(const core::FramePlan& plan, GLuint depth_texture);
  GLuint keep_texture() const { return keep_; }  // prod (1 - b_i): the main pass reads 1 - it

 private:
  struct Proxy {
    GLuint vao = 0, vbo = 0, ibo = 0;
    GLsizei count = 0;
  };
  void ensure(int width, int height);
  Proxy upload(const struct core::Mesh& mesh);
  GlDevice& d_;
  GLuint program_ = 0, fbo_ = 0, keep_ = 0;
  int width_ = 0, height_ = 0;
  Proxy ball_, cube_;
};

}  // namespace twinlight::modern
