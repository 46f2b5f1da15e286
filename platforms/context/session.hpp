// session.hpp: the run-time choice of the pair (backend, platform) and the context + backend it
// makes. `auto` backend: modern when a 4.5 core context can be made, else legacy, with the reason.
// `auto` platform (or TWINLIGHT_PLATFORM=auto|egl|osmesa): modern on EGL (OSMesa's core profile
// when EGL is missing), legacy on OSMesa (EGL's compatibility profile when OSMesa is missing).
// The null backend needs no context at all.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/plan/backend.hpp"
#include "platforms/context/gl_context.hpp"

namespace twinlight::platform {

enum class BackendChoice { kAuto, kModern, kLegacy, kNull };
enum class PlatformChoice { kAuto, kEgl, kOsmesa };

// "auto|modern|legacy|null" and "auto|egl|osmesa"; nullopt for anything else.
std::optional<BackendChoice> parse_backend_choice(std::string_view text);
std::optional<PlatformChoice> parse_platform_choice(std::string_view text);
std::string_view to_string(BackendChoice c);
std::string_view to_string(PlatformChoice c);

// sokol-style: SessionDesc{} is auto on auto (TWINLIGHT_PLATFORM decides the platform), 640x480.
struct SessionDesc {
  BackendChoice backend = BackendChoice::kAuto;
  PlatformChoice platform = PlatformChoice::kAuto;  // kAuto defers to TWINLIGHT_PLATFORM
  int width = 640;
  int height = 480;
  // Keep freed memory in the process (platforms/context/heap_retention.hpp): a software
  // rasteriser otherwise faults its pass memory in again every pass. Process-wide; a host
  // application that tunes its own allocator sets this false.
  bool retain_freed_memory = true;
};

struct Session {
  std::unique_ptr<GlContext> context;  // declared first: destroyed after the backend; null for null
  std::unique_ptr<core::Backend> backend;
  std::string reason;  // why this backend and platform, for the user
};

core::Result<Session> open_session(const SessionDesc& desc);

}  // namespace twinlight::platform
