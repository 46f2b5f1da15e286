// gltf_accessors.hpp: glTF buffer views and accessors, checked and read. Every buffer view and
// accessor of a model is checked against its buffer once, whether a mesh uses it or not (a file
// that points outside its data is refused as a whole); reading then expands what glTF allows:
// interleaved views with strides, integer components (normalised ones as glTF's formulas say,
// e.g. max(c / 127, -1) for a signed byte), accessors without a buffer view (zeros), and sparse
// accessors (the substitutions applied over the base values, each index checked).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/scene_io/gltf_parse.hpp"

namespace twinlight::core {

// Throws GltfError naming the first buffer view, accessor or sparse part that lies outside its
// data, or a sparse index that is out of range or not increasing.
void check_views_and_accessors(const tinygltf::Model& m);

// A component type an attribute accepts, and whether it must be (or must not be) normalised.
struct ComponentFormat {
  int component_type;
  bool normalized;
};

// Accessor `index` as `components` floats per element (type VEC2 = 2, VEC3 = 3, ...). Fails on
// another type, a format not in `allowed`, a non-finite value, or an accessor whose expansion
// (no buffer view, sparse) would need more than `max_bytes`.
std::vector<float> read_float_elements(const tinygltf::Model& m, int index, int type,
                                       std::initializer_list<ComponentFormat> allowed,
                                       const std::string& what, uint64_t max_bytes);

// A SCALAR accessor of unsigned bytes, shorts or ints, as indices.
std::vector<uint32_t> read_index_elements(const tinygltf::Model& m, int index,
                                          const std::string& what, uint64_t max_bytes);

const char* accessor_type_name(int type);

}  // namespace twinlight::core
