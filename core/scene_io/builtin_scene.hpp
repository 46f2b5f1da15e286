// builtin_scene.hpp: scenes made in code, with no files, reachable as `builtin:NAME`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/base/scene.hpp"

namespace twinlight::core {

// `name` is what follows "builtin:" ("default", "town?blocks=N&seed=S", ...). Unknown names, and
// queries that are not the scene's parameters, are an error listing what is known.
Result<Scene> make_builtin_scene(const std::string& name);
std::vector<std::string> builtin_scene_names();

// builtin:town (core/scene_io/builtin_town.cpp): `blocks` blocks of buildings, props and characters, at
// least 27 objects each, customised from `seed`.
inline constexpr int kMaxTownBlocks = 100000;
inline constexpr int kDefaultTownBlocks = 16;
Result<Scene> make_town_scene(int blocks, uint64_t seed = 1);

}  // namespace twinlight::core
