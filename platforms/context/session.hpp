// session.hpp: the run-time choice of the pair (backend, platform) and the context + backend it
// makes. `auto` backend: modern when a 4.5 core context can be made, else legacy, with the reason.
// `auto` platform (or TWINLIGHT_PLATFORM=auto|egl|osmesa): modern on EGL (OSMesa's core profile
// when EGL is missing), legacy on OSMesa (EGL's compatibility profile when OSMesa is missing).
#pragma once

#include <memory>
#include <string>

#include "core/backend.hpp"
#include "platforms/context/gl_context.hpp"

namespace platform {

struct SessionDesc {
  std::string backend = "auto";   // auto | modern | legacy
  std::string platform = "auto";  // auto | egl | osmesa; "auto" defers to TWINLIGHT_PLATFORM
  int width = 640;
  int height = 480;
};

struct Session {
  std::unique_ptr<GlContext> context;  // declared first: destroyed after the backend
  std::unique_ptr<core::Backend> backend;
  std::string reason;  // why this backend and platform, for the user
};

core::Result<Session> open_session(const SessionDesc& desc);

}  // namespace platform
