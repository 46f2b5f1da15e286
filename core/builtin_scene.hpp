// builtin_scene.hpp: scenes made in code, with no files, reachable as `builtin:NAME`.
#pragma once

#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/scene.hpp"

namespace core {

// `name` is what follows "builtin:" ("default", ...). Unknown names are an error listing the known.
Result<Scene> make_builtin_scene(const std::string& name);
std::vector<std::string> builtin_scene_names();

}  // namespace core
