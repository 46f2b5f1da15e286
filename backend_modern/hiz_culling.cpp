#include "backend_modern/hiz_culling.hpp"

#include <algorithm>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace twinlight::modern {
namespace {

// hiz_reduce.comp's and hiz_cull.comp's uniforms.
enum : GLint { kSize = 0, kOffset = 1, kBelowSize = 2, kBelowOffset = 3 };
enum : GLint {
  kProjection = 0,
  kCount = 1,
  kFrame = 2,
  kLevels = 3,
  kLevelSize = 4,
  kLevelOffset = 20,
  kLayerPad = 36,
  kRest = 37
};
// Storage bindings.
enum : GLuint {
  kCommands = 0,
  kBoxes = 1,
  kCounts = 2,
  kPyramid = 3,
  kLayerCommands = 4,
  kRestCommands = 5
};
constexpr int kGroup2d = 8, kGroup1d = 64;  // the shaders' local sizes

GLuint groups(int n, int size) { return GLuint((n + size - 1) / size); }

}  // namespace

HizCulling::~HizCulling() {
  auto& gl = d_.gl;
  gl.DeleteProgram(from_depth_);
  gl.DeleteProgram(reduce_);
  gl.DeleteProgram(cull_);
  gl.DeleteBuffers(1, &pyramid_);
  gl.DeleteBuffers(1, &boxes_);
  gl.DeleteBuffers(1, &counts_);
}

core::Status HizCulling::init() {
  auto a = build_compute_program(d_, "hiz_reduce.comp", "#define TL_FROM_DEPTH 1\n");
  if (!a) return a.error();
  from_depth_ = *a;
  auto b = build_compute_program(d_, "hiz_reduce.comp", "#define TL_FROM_DEPTH 0\n");
  if (!b) return b.error();
  reduce_ = *b;
  auto c = build_compute_program(d_, "hiz_cull.comp", "");
  if (!c) return c.error();
  cull_ = *c;
  auto& gl = d_.gl;
  gl.CreateBuffers(1, &pyramid_);
  gl.CreateBuffers(1, &boxes_);
  gl.CreateBuffers(1, &counts_);
  const GLuint zero[3] = {0, 0, 0};
  gl.NamedBufferData(counts_, sizeof zero, zero, GL_DYNAMIC_READ);
  return {};
}

void HizCulling::ensure(int width, int height) {
  if (levels_ && width == width_ && height == height_) return;
  // Level l's texel (x, y) covers pixels [x, x + 1) * 2^(l+1) a side, however many texels the
  // level holds: it holds just those covering the frame, and a read past its edge (an odd size
  // halved) takes the edge texel, which already holds the farthest depth there.
  GLuint texels = 0;
  levels_ = 0;
  for (int l = 0; l < kMaxLevels; ++l) {
    const int span = 2 << l;
    level_size_[l][0] = (width + span - 1) / span;
    level_size_[l][1] = (height + span - 1) / span;
    level_offset_[l] = texels;
    texels += GLuint(level_size_[l][0] * level_size_[l][1]);
    levels_ = l + 1;
    if (level_size_[l][0] == 1 && level_size_[l][1] == 1) break;
  }
  d_.gl.NamedBufferData(pyramid_, GLsizeiptr(texels * sizeof(float)), nullptr, GL_DYNAMIC_COPY);
  width_ = width;
  height_ = height;
}

void HizCulling::cull(const core::FramePlan& plan, GLuint depth, DrawStream& stream,
                      const std::vector<int>& slots) {
  auto& gl = d_.gl;
  const GLuint zero[3] = {0, 0, 0};
  gl.NamedBufferSubData(counts_, 0, sizeof zero, zero);
  culled_ = true;
  const size_t n = stream.staged_count();
  if (n == 0) return;  // nothing to test: no pyramid either
  ensure(plan.width, plan.height);
  // The pyramid, level by level.
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, pyramid_);
  gl.UseProgram(from_depth_);
  gl.BindTextureUnit(0, depth);
  gl.ProgramUniform2i(from_depth_, kSize, level_size_[0][0], level_size_[0][1]);
  gl.ProgramUniform1ui(from_depth_, kOffset, level_offset_[0]);
  gl.DispatchCompute(groups(level_size_[0][0], kGroup2d), groups(level_size_[0][1], kGroup2d), 1);
  gl.BindTextureUnit(0, 0);
  gl.UseProgram(reduce_);
  for (int l = 1; l < levels_; ++l) {
    gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    gl.ProgramUniform2i(reduce_, kSize, level_size_[l][0], level_size_[l][1]);
    gl.ProgramUniform1ui(reduce_, kOffset, level_offset_[l]);
    gl.ProgramUniform2i(reduce_, kBelowSize, level_size_[l - 1][0], level_size_[l - 1][1]);
    gl.ProgramUniform1ui(reduce_, kBelowOffset, level_offset_[l - 1]);
    gl.DispatchCompute(groups(level_size_[l][0], kGroup2d), groups(level_size_[l][1], kGroup2d), 1);
  }

  // The boxes, in the staged commands' order.
  scratch_.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const core::DrawItem& d = plan.draws[size_t(slots[j])];
    std::memcpy(scratch_[j].box_view, glm::value_ptr(d.query_box_view), sizeof(float) * 16);
    scratch_[j].flags[0] = d.query ? 1u : 0u;
    scratch_[j].flags[1] = scratch_[j].flags[2] = scratch_[j].flags[3] = 0;
  }
  gl.NamedBufferData(boxes_, GLsizeiptr(n * sizeof(Box)), scratch_.data(), GL_STREAM_DRAW);
  gl.MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  gl.UseProgram(cull_);
  gl.ProgramUniformMatrix4fv(cull_, kProjection, 1, GL_FALSE, glm::value_ptr(plan.projection));
  gl.ProgramUniform1ui(cull_, kCount, GLuint(n));
  gl.ProgramUniform2i(cull_, kFrame, plan.width, plan.height);
  gl.ProgramUniform1i(cull_, kLevels, levels_);
  gl.ProgramUniform2iv(cull_, kLevelSize, levels_, &level_size_[0][0]);
  gl.ProgramUniform1uiv(cull_, kLevelOffset, levels_, level_offset_);
  // vo's depth layers: their own copy of the commands, culled with boxes grown by the SSAO
  // radius (hiz_cull.comp).
  const GLuint layers = stream.layer_commands();
  layers_culled_ = layers != 0;
  gl.ProgramUniform1f(cull_, kLayerPad, layers ? plan.ssao.radius : 0.0f);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, kLayerCommands, layers);
  // The pre-pass's draws that are not occluders, when the pyramid holds the occluders alone.
  const GLuint rest = stream.rest_commands();
  gl.ProgramUniform1i(cull_, kRest, rest != 0);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, kRestCommands, rest);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, kCommands, stream.staged_commands());
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, kBoxes, boxes_);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, kCounts, counts_);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, kPyramid, pyramid_);
  gl.DispatchCompute(groups(int(n), kGroup1d), 1, 1);
  // The main pass's indirect draws read the commands; read_counts() reads the counts.
  gl.MemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  for (GLuint b = 0; b <= kRestCommands; ++b) gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, b, 0);
  gl.UseProgram(0);
}

void HizCulling::read_counts(core::Frame* frame) {
  if (!culled_) return;
  culled_ = false;
  GLuint counts[3] = {0, 0, 0};
  d_.gl.GetNamedBufferSubData(counts_, 0, sizeof counts, counts);
  if (frame) {
    frame->counters["hiz_tested"] = counts[0];
    frame->counters["occluded"] = counts[1];
    if (layers_culled_) frame->counters["layer_occluded"] = counts[2];
  }
}

}  // namespace twinlight::modern
