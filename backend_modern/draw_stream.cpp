#include "backend_modern/draw_stream.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

namespace twinlight::modern {

namespace {

constexpr GLuint kBinding = 1;  // the mesh VAO's per-instance binding

// Each attribute of a slot: location, components, integer, offset in DrawData.
struct Attribute {
  GLuint location;
  GLint size;
  bool integer;
  size_t offset;
};
constexpr size_t kColumn = 4 * sizeof(float);  // a matrix column, vec4-aligned in each matrix
constexpr size_t kMv = offsetof(DrawData, model_view), kM = offsetof(DrawData, model),
                 kN = offsetof(DrawData, normal_view);
constexpr Attribute kAttributes[] = {
    {3, 4, false, kMv},  {4, 4, false, kMv + kColumn},  {5, 4, false, kMv + 2 * kColumn},
    {6, 4, false, kMv + 3 * kColumn},
    {7, 4, false, kM},   {8, 4, false, kM + kColumn},   {9, 4, false, kM + 2 * kColumn},
    {10, 4, false, kM + 3 * kColumn},
    {11, 3, false, kN},  {12, 3, false, kN + kColumn},  {13, 3, false, kN + 2 * kColumn},
    {14, 3, false, offsetof(DrawData, albedo)},
    {15, 2, true, offsetof(DrawData, use_texture)},  // and shadow_cookie after it
};

}  // namespace

DrawStream::~DrawStream() {
  d_.gl.DeleteBuffers(1, &data_);
  d_.gl.DeleteBuffers(1, &commands_);
  d_.gl.DeleteBuffers(1, &staged_);
  d_.gl.DeleteBuffers(1, &layer_staged_);
  d_.gl.DeleteBuffers(1, &rest_staged_);
}

void DrawStream::upload(const core::FramePlan& plan, bool multi_draw, GLuint vao) {
  auto& gl = d_.gl;
  if (!data_) {
    gl.CreateBuffers(1, &data_);
    gl.CreateBuffers(1, &commands_);
    gl.CreateBuffers(1, &staged_);
    gl.CreateBuffers(1, &layer_staged_);
    gl.CreateBuffers(1, &rest_staged_);
    const DrawData none{};
    gl.NamedBufferData(data_, sizeof none, &none, GL_STREAM_DRAW);
  }
  if (attached_ != vao) {
    for (const Attribute& a : kAttributes) {
      gl.EnableVertexArrayAttrib(vao, a.location);
      if (a.integer) {
        gl.VertexArrayAttribIFormat(vao, a.location, a.size, GL_INT, GLuint(a.offset));
      } else {
        gl.VertexArrayAttribFormat(vao, a.location, a.size, GL_FLOAT, GL_FALSE, GLuint(a.offset));
      }
      gl.VertexArrayAttribBinding(vao, a.location, kBinding);
    }
    gl.VertexArrayBindingDivisor(vao, kBinding, 1);
    gl.VertexArrayVertexBuffer(vao, kBinding, data_, 0, sizeof(DrawData));
    attached_ = vao;
  }
  if (!multi_draw) return;
  data_scratch_.resize(std::max<size_t>(plan.draws.size(), 1));
  for (size_t i = 0; i < plan.draws.size(); ++i) {
    const core::DrawItem& d = plan.draws[i];
    DrawData& o = data_scratch_[i];
    std::memcpy(o.model, glm::value_ptr(d.model), sizeof o.model);
    std::memcpy(o.model_view, glm::value_ptr(d.model_view), sizeof o.model_view);
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) o.normal_view[4 * c + r] = d.normal_view[c][r];
      o.normal_view[4 * c + 3] = 0.0f;
    }
    std::memcpy(o.albedo, glm::value_ptr(d.albedo), sizeof o.albedo);
    o.use_texture = d.texture >= 0;
    o.shadow_cookie = d.shadow_cookie;
    o.pad[0] = o.pad[1] = o.pad[2] = 0;
  }
  // A new store each frame (orphaning): the last frame's draws may still be reading the old one.
  // The VAO names the buffer, not its store, so the binding holds.
  gl.NamedBufferData(data_, GLsizeiptr(data_scratch_.size() * sizeof(DrawData)),
                     data_scratch_.data(), GL_STREAM_DRAW);
}

void DrawStream::fill(const core::FramePlan& plan, const MeshCache& meshes,
                      std::span<const int> slots) {
  command_scratch_.clear();
  for (int i : slots) {
    const GpuMesh& m = meshes.at(plan.draws[i].mesh);
    command_scratch_.push_back({GLuint(m.index_count), 1, m.first_index, m.base_vertex, GLuint(i)});
  }
}

void DrawStream::upload_commands(GLuint buffer) {
  d_.gl.NamedBufferData(buffer, GLsizeiptr(command_scratch_.size() * sizeof(Command)),
                        command_scratch_.data(), GL_STREAM_DRAW);
}

void DrawStream::draw_commands(GLuint buffer, size_t first, size_t count) {
  if (count == 0) return;
  auto& gl = d_.gl;
  gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, buffer);
  gl.MultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT,
                               reinterpret_cast<const void*>(first * sizeof(Command)),
                               GLsizei(count), 0);
  gl.BindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
}

void DrawStream::stage(const core::FramePlan& plan, const MeshCache& meshes,
                       const std::vector<int>& slots, StagedCopies copies) {
  fill(plan, meshes, slots);
  staged_count_ = command_scratch_.size();
  copies_ = staged_count_ > 0 ? copies : StagedCopies{};
  if (staged_count_ == 0) return;
  upload_commands(staged_);
  if (copies_.layers) upload_commands(layer_staged_);
  if (copies_.prepass_rest) {
    for (size_t j = 0; j < slots.size(); ++j)
      if (plan.draws[size_t(slots[j])].occluder) command_scratch_[j].instance_count = 0;
    upload_commands(rest_staged_);
  }
}

void DrawStream::draw_staged(size_t first, size_t count) { draw_commands(staged_, first, count); }

void DrawStream::draw_layer_staged() {
  if (copies_.layers) draw_commands(layer_staged_, 0, staged_count_);
}

void DrawStream::draw_rest_staged() {
  if (copies_.prepass_rest) draw_commands(rest_staged_, 0, staged_count_);
}

void DrawStream::draw(const core::FramePlan& plan, const MeshCache& meshes,
                      std::span<const int> slots) {
  if (slots.empty()) return;
  fill(plan, meshes, slots);
  upload_commands(commands_);
  draw_commands(commands_, 0, command_scratch_.size());
}

}  // namespace twinlight::modern
