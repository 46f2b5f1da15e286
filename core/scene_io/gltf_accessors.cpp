#include "core/scene_io/gltf_accessors.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace twinlight::core {
namespace {

std::string str(uint64_t n) {
  return std::to_string(n);
}

// `i` when it names one of the `n` things called `what`, else an error.
size_t checked_index(int i, size_t n, const std::string& what) {
  if (i < 0 || static_cast<size_t>(i) >= n) {
    gltf_fail(what + " " + std::to_string(i) + " does not exist (" + str(n) + " defined)");
  }
  return static_cast<size_t>(i);
}

size_t component_size(int component_type) {
  int s = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(component_type));
  return s > 0 ? static_cast<size_t>(s) : 0;
}

size_t component_count(int type) {
  int n = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(type));
  return n > 0 ? static_cast<size_t>(n) : 0;
}

// "POSITION (accessor 3)" where a mesh reads it; "accessor 3" in the check of the whole model.
std::string accessor_name(const std::string& what, int index) {
  if (what.empty()) return "accessor " + std::to_string(index);
  return what + " (accessor " + std::to_string(index) + ")";
}

// [offset, offset + length) inside `size` bytes, without overflow.
bool fits(uint64_t offset, uint64_t length, uint64_t size) {
  return length <= size && offset <= size - length;
}

// The bytes of view `index`, checked to lie inside its buffer's data.
const unsigned char* view_data(const tinygltf::Model& m, int index, const std::string& what) {
  const auto& view =
      m.bufferViews[checked_index(index, m.bufferViews.size(), what + ": bufferView")];
  std::string name = "bufferView " + std::to_string(index);
  const auto& buffer = m.buffers[checked_index(view.buffer, m.buffers.size(), name + ": buffer")];
  size_t size = buffer.data.size();
  if (!fits(view.byteOffset, view.byteLength, size)) {
    gltf_fail(name + " (offset " + str(view.byteOffset) + ", length " + str(view.byteLength) +
              ") overruns buffer " + std::to_string(view.buffer) + " of " + str(size) + " bytes");
  }
  return buffer.data.data() + view.byteOffset;
}

// An accessor's elements: `count` of `element` bytes, `stride` apart from `first`; `storage` owns
// them when they had to be made (zeros, sparse substitution).
struct Elements {
  const unsigned char* first = nullptr;
  size_t count = 0;
  size_t stride = 0;
  size_t element = 0;
  std::vector<unsigned char> storage;
};

// The base elements of accessor `index` in its buffer view, checked; `first` is null when the
// accessor has no buffer view.
Elements base_elements(const tinygltf::Model& m, int index, const std::string& what) {
  const auto& a = m.accessors[checked_index(index, m.accessors.size(), what + ": accessor")];
  const std::string name = accessor_name(what, index);
  Elements e;
  e.element = component_size(a.componentType) * component_count(a.type);
  if (e.element == 0) {
    gltf_fail(name + " has an invalid type or component type " + std::to_string(a.componentType));
  }
  if (a.count == 0) gltf_fail(name + " has no elements");
  e.count = a.count;
  e.stride = e.element;
  if (a.bufferView < 0) return e;
  const unsigned char* data = view_data(m, a.bufferView, what);
  const auto& view = m.bufferViews[a.bufferView];
  if (view.byteStride != 0) e.stride = view.byteStride;
  if (e.stride < e.element) {
    gltf_fail(name + ": byteStride " + str(e.stride) + " is less than its element size " +
              str(e.element));
  }
  const size_t len = view.byteLength;
  if (a.byteOffset > len || e.element > len - a.byteOffset ||
      (a.count - 1) > (len - a.byteOffset - e.element) / e.stride) {
    gltf_fail(name + ": " + str(a.count) + " elements from offset " + str(a.byteOffset) +
              " overrun bufferView " + std::to_string(a.bufferView) + " of " + str(len) + " bytes");
  }
  e.first = data + a.byteOffset;
  return e;
}

uint32_t read_uint(const unsigned char* p, int component_type) {
  if (component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return *p;
  if (component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    uint16_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

struct SparseParts {
  const unsigned char* indices = nullptr;
  const unsigned char* values = nullptr;
  size_t count = 0;
  size_t index_size = 0;
  int index_type = 0;
};

// The sparse part of accessor `index`, every range and index checked.
SparseParts sparse_parts(const tinygltf::Model& m, int index, const Elements& base,
                         const std::string& what) {
  const auto& a = m.accessors[index];
  const std::string name = accessor_name(what, index) + " sparse";
  const auto& s = a.sparse;
  if (s.count < 1 || static_cast<size_t>(s.count) > a.count) {
    gltf_fail(name + " count " + std::to_string(s.count) + " is not in [1, " + str(a.count) + "]");
  }
  SparseParts p;
  p.count = static_cast<size_t>(s.count);
  p.index_type = s.indices.componentType;
  if (p.index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      p.index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      p.index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    gltf_fail(name + " indices have invalid component type " + std::to_string(p.index_type));
  }
  p.index_size = component_size(p.index_type);
  auto part = [&](int view, int offset, size_t bytes, const char* which) {
    const unsigned char* data = view_data(m, view, name + " " + which);
    const size_t len = m.bufferViews[view].byteLength;
    if (offset < 0 || !fits(static_cast<uint64_t>(offset), bytes, len)) {
      gltf_fail(name + " " + which + ": " + str(p.count) + " elements from offset " +
                std::to_string(offset) + " overrun bufferView " + std::to_string(view) + " of " +
                str(len) + " bytes");
    }
    return data + offset;
  };
  p.indices = part(s.indices.bufferView, s.indices.byteOffset, p.count * p.index_size, "indices");
  p.values = part(s.values.bufferView, s.values.byteOffset, p.count * base.element, "values");
  uint64_t previous = 0;
  for (size_t k = 0; k < p.count; ++k) {
    const uint32_t i = read_uint(p.indices + k * p.index_size, p.index_type);
    if (i >= a.count) {
      gltf_fail(name + " index " + str(k) + " is " + str(i) + ", out of range for " + str(a.count) +
                " elements");
    }
    if (k > 0 && i <= previous) {
      gltf_fail(name + " index " + str(k) + " (" + str(i) + ") does not increase");
    }
    previous = i;
  }
  return p;
}

// The accessor's elements with zeros filled in and sparse substitutions applied.
Elements elements(const tinygltf::Model& m, int index, const std::string& what,
                  uint64_t max_bytes) {
  Elements e = base_elements(m, index, what);
  const auto& a = m.accessors[index];
  if (e.first != nullptr && !a.sparse.isSparse) return e;
  // Made here, not read: the count alone decides the size, so it is capped.
  if (e.count > max_bytes / std::max<size_t>(e.element, 16)) {
    gltf_fail(accessor_name(what, index) + ": " + str(e.count) + " elements of " + str(e.element) +
              " bytes would exceed the memory cap of " + str(max_bytes) + " bytes");
  }
  e.storage.assign(e.count * e.element, 0);
  if (e.first != nullptr) {
    for (size_t i = 0; i < e.count; ++i) {
      std::memcpy(&e.storage[i * e.element], e.first + i * e.stride, e.element);
    }
  }
  if (a.sparse.isSparse) {
    SparseParts p = sparse_parts(m, index, e, what);
    for (size_t k = 0; k < p.count; ++k) {
      const uint32_t i = read_uint(p.indices + k * p.index_size, p.index_type);
      std::memcpy(&e.storage[i * e.element], p.values + k * e.element, e.element);
    }
  }
  e.first = e.storage.data();
  e.stride = e.element;
  return e;
}

float component_value(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v;
      std::memcpy(&v, p, sizeof v);
      return normalized ? std::max(v / 127.0f, -1.0f) : static_cast<float>(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *p / 255.0f : static_cast<float>(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, sizeof v);
      return normalized ? std::max(v / 32767.0f, -1.0f) : static_cast<float>(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, sizeof v);
      return normalized ? v / 65535.0f : static_cast<float>(v);
    }
    default:
      return static_cast<float>(read_uint(p, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT));
  }
}

}  // namespace

const char* accessor_type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "unknown";
  }
}

void check_views_and_accessors(const tinygltf::Model& m) {
  for (size_t v = 0; v < m.bufferViews.size(); ++v) {
    view_data(m, static_cast<int>(v), "bufferView " + str(v));
  }
  for (size_t i = 0; i < m.accessors.size(); ++i) {
    const int index = static_cast<int>(i);
    Elements e = base_elements(m, index, "");
    if (m.accessors[i].sparse.isSparse) sparse_parts(m, index, e, "");
  }
}

std::vector<float> read_float_elements(const tinygltf::Model& m, int index, int type,
                                       std::initializer_list<ComponentFormat> allowed,
                                       const std::string& what, uint64_t max_bytes) {
  const auto& a = m.accessors[checked_index(index, m.accessors.size(), what + ": accessor")];
  const std::string name = accessor_name(what, index);
  if (a.type != type) {
    gltf_fail(name + " is " + accessor_type_name(a.type) + ", expected " +
              accessor_type_name(type));
  }
  const bool is_float = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  bool known = false;
  for (const ComponentFormat& f : allowed) {
    known = known ||
            (a.componentType == f.component_type && (is_float || a.normalized == f.normalized));
  }
  if (!known) {
    gltf_fail(name + " has unsupported component type " + std::to_string(a.componentType) +
              (a.normalized ? " (normalized)" : ""));
  }
  Elements e = elements(m, index, what, max_bytes);
  const size_t n = component_count(type);
  const size_t cs = component_size(a.componentType);
  std::vector<float> out(e.count * n, 0.0f);
  if (e.first == nullptr) return out;
  for (size_t i = 0; i < e.count; ++i) {
    const unsigned char* p = e.first + i * e.stride;
    for (size_t c = 0; c < n; ++c) {
      float v = component_value(p + c * cs, a.componentType, a.normalized);
      if (!std::isfinite(v)) gltf_fail(what + " element " + str(i) + " is not finite");
      out[i * n + c] = v;
    }
  }
  return out;
}

std::vector<uint32_t> read_index_elements(const tinygltf::Model& m, int index,
                                          const std::string& what, uint64_t max_bytes) {
  const auto& a = m.accessors[checked_index(index, m.accessors.size(), what + ": accessor")];
  const std::string name = accessor_name(what, index);
  if (a.type != TINYGLTF_TYPE_SCALAR) {
    gltf_fail(name + " is " + accessor_type_name(a.type) + ", expected SCALAR");
  }
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    gltf_fail(name + " has unsupported component type " + std::to_string(a.componentType));
  }
  Elements e = elements(m, index, what, max_bytes);
  std::vector<uint32_t> out(e.count, 0);
  if (e.first == nullptr) return out;
  for (size_t i = 0; i < e.count; ++i) out[i] = read_uint(e.first + i * e.stride, a.componentType);
  return out;
}

}  // namespace twinlight::core
