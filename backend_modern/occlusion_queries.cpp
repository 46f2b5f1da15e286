#include "backend_modern/occlusion_queries.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace twinlight::modern {
namespace {

// depth.vert's uniforms.
enum : GLint { kModelView = 0, kProjection = 1, kDepthMode = 2 };

}  // namespace

OcclusionQueries::~OcclusionQueries() {
  auto& gl = d_.gl;
  if (!queries_.empty()) gl.DeleteQueries(GLsizei(queries_.size()), queries_.data());
  gl.DeleteVertexArrays(1, &vao_);
  gl.DeleteBuffers(1, &vbo_);
  gl.DeleteBuffers(1, &ibo_);
  gl.DeleteProgram(program_);
}

core::Status OcclusionQueries::init() {
  auto p = build_program(d_, "depth.vert", "depth.frag", "");
  if (!p) return p.error();
  program_ = *p;
  // The unit cube [-1, 1]^3, position only; both faces are drawn (culling off).
  const float v[8 * 3] = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1,
                          -1, -1, 1,  1, -1, 1,  1, 1, 1,  -1, 1, 1};
  const GLuint idx[36] = {0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6, 0, 4, 5, 0, 5, 1,
                          3, 2, 6, 3, 6, 7, 0, 3, 7, 0, 7, 4, 1, 5, 6, 1, 6, 2};
  auto& gl = d_.gl;
  gl.CreateBuffers(1, &vbo_);
  gl.NamedBufferStorage(vbo_, sizeof(v), v, 0);
  gl.CreateBuffers(1, &ibo_);
  gl.NamedBufferStorage(ibo_, sizeof(idx), idx, 0);
  gl.CreateVertexArrays(1, &vao_);
  gl.VertexArrayVertexBuffer(vao_, 0, vbo_, 0, 3 * sizeof(float));
  gl.VertexArrayElementBuffer(vao_, ibo_);
  gl.EnableVertexArrayAttrib(vao_, 0);
  gl.VertexArrayAttribFormat(vao_, 0, 3, GL_FLOAT, GL_FALSE, 0);
  gl.VertexArrayAttribBinding(vao_, 0, 0);
  return {};
}

void OcclusionQueries::issue(const core::FramePlan& plan, GLuint depth_fbo) {
  auto& gl = d_.gl;
  const size_t n = plan.draws.size();
  if (queries_.size() < n) {
    const size_t old = queries_.size();
    queries_.resize(n);
    gl.CreateQueries(GL_ANY_SAMPLES_PASSED, GLsizei(n - old), queries_.data() + old);
  }
  // Against the pre-pass depth, writing nothing; both faces, so a box the camera is near counts.
  d_.begin_pass({.framebuffer = depth_fbo,
                 .width = plan.width,
                 .height = plan.height,
                 .depth_test = true,
                 .depth_func = GL_LEQUAL,
                 .depth_write = false,
                 .cull = GL_NONE});
  gl.UseProgram(program_);
  gl.ProgramUniformMatrix4fv(program_, kProjection, 1, GL_FALSE, glm::value_ptr(plan.projection));
  gl.ProgramUniform1i(program_, kDepthMode, 0);
  gl.BindVertexArray(vao_);
  for (size_t i = 0; i < n; ++i) {
    const core::DrawItem& d = plan.draws[i];
    if (!d.query) continue;
    gl.ProgramUniformMatrix4fv(program_, kModelView, 1, GL_FALSE, glm::value_ptr(d.query_box_view));
    gl.BeginQuery(GL_ANY_SAMPLES_PASSED, queries_[i]);
    gl.DrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_INT, nullptr);
    gl.EndQuery(GL_ANY_SAMPLES_PASSED);
  }
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  issued_ = true;
}

void OcclusionQueries::read(const core::FramePlan& plan, core::Frame* frame) {
  auto& gl = d_.gl;
  const size_t n = plan.draws.size();
  visible_.assign(n, 1);
  int queried = 0, occluded = 0;
  for (size_t i = 0; i < n; ++i) {
    const core::DrawItem& d = plan.draws[i];
    visible_[i] = d.main_visible;
    if (!d.query || !issued_) continue;
    GLuint passed = 1;
    gl.GetQueryObjectuiv(queries_[i], GL_QUERY_RESULT, &passed);
    ++queried;
    if (passed == 0) {
      visible_[i] = 0;
      ++occluded;
    }
  }
  issued_ = false;
  if (frame) {
    frame->counters["occlusion_queries"] = queried;
    frame->counters["occluded"] = occluded;
  }
}

}  // namespace twinlight::modern
