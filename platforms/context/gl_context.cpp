#include "platforms/context/gl_context.hpp"

#include <cstdlib>
#include <cstring>

namespace twinlight::platform {

bool egl_disabled_by_environment() {
  const char* v = std::getenv("TWINLIGHT_DISABLE_EGL");
  return v != nullptr && std::strcmp(v, "") != 0 && std::strcmp(v, "0") != 0;
}

const char* to_string(PlatformKind k) {
  return k == PlatformKind::kEgl ? "egl" : "osmesa";
}
const char* to_string(Profile p) {
  return p == Profile::kCore45 ? "4.5 core" : "compatibility";
}

core::Result<std::unique_ptr<GlContext>> create_context(const ContextDesc& desc) {
  return desc.platform == PlatformKind::kEgl ? create_egl_context(desc)
                                             : create_osmesa_context(desc);
}

}  // namespace twinlight::platform
