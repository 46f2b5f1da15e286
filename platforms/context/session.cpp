#include "platforms/context/session.hpp"

#include <algorithm>
#include <cstdlib>

#include "backend_legacy/legacy_backend.hpp"
#include "backend_modern/modern_backend.hpp"
#include "core/plan/null_backend.hpp"
#include "platforms/context/frame_memory.hpp"
#include "platforms/context/heap_retention.hpp"

namespace twinlight::platform {
namespace {

using Attempt = core::Result<Session>;

Attempt try_pair(bool modern, PlatformKind kind, const SessionDesc& d) {
  ContextDesc cd;
  cd.platform = kind;
  cd.profile = modern ? Profile::kCore45 : Profile::kCompatibility;
  cd.width = modern ? d.width : std::max(d.width, legacy::kMinFramebufferSide);
  cd.height = modern ? d.height : std::max(d.height, legacy::kMinFramebufferSide);
  cd.color_bits = modern ? 8 : 16;
  auto ctx = create_context(cd);
  if (!ctx) return ctx.error();
  const core::GetProcAddress gpa = (*ctx)->get_proc_address();
  auto backend = modern ? modern::create_backend(gpa) : legacy::create_backend(gpa);
  if (!backend) return backend.error();
  Session s;
  s.context = std::move(*ctx);
  s.backend = std::move(*backend);
  s.reason = std::string(modern ? "modern" : "legacy") + " on " + s.context->describe();
  return s;
}

// The platforms to try for a backend, in order, under a platform choice.
std::vector<PlatformKind> platforms_for(bool modern, PlatformChoice platform) {
  if (platform == PlatformChoice::kEgl) return {PlatformKind::kEgl};
  if (platform == PlatformChoice::kOsmesa) return {PlatformKind::kOsmesa};
  if (modern) return {PlatformKind::kEgl, PlatformKind::kOsmesa};
  return {PlatformKind::kOsmesa, PlatformKind::kEgl};
}

Attempt open_backend(bool modern, PlatformChoice platform, const SessionDesc& d, std::string* why) {
  for (PlatformKind k : platforms_for(modern, platform)) {
    Attempt a = try_pair(modern, k, d);
    if (a) return a;
    *why += (why->empty() ? "" : "; ") + a.error().message;
  }
  return core::Error{*why, core::ErrorKind::kNoGl};
}

}  // namespace

std::optional<BackendChoice> parse_backend_choice(std::string_view text) {
  for (BackendChoice c : {BackendChoice::kAuto, BackendChoice::kModern, BackendChoice::kLegacy,
                          BackendChoice::kNull}) {
    if (to_string(c) == text) return c;
  }
  return std::nullopt;
}

std::optional<PlatformChoice> parse_platform_choice(std::string_view text) {
  for (PlatformChoice c : {PlatformChoice::kAuto, PlatformChoice::kEgl, PlatformChoice::kOsmesa}) {
    if (to_string(c) == text) return c;
  }
  return std::nullopt;
}

std::string_view to_string(BackendChoice c) {
  switch (c) {
    case BackendChoice::kModern: return "modern";
    case BackendChoice::kLegacy: return "legacy";
    case BackendChoice::kNull: return "null";
    case BackendChoice::kAuto: break;
  }
  return "auto";
}

std::string_view to_string(PlatformChoice c) {
  switch (c) {
    case PlatformChoice::kEgl: return "egl";
    case PlatformChoice::kOsmesa: return "osmesa";
    case PlatformChoice::kAuto: break;
  }
  return "auto";
}

core::Result<Session> open_session(const SessionDesc& desc) {
  PlatformChoice platform = desc.platform;
  const char* env = std::getenv("TWINLIGHT_PLATFORM");
  if (platform == PlatformChoice::kAuto && env && *env) {
    auto parsed = parse_platform_choice(env);
    if (!parsed)
      return core::bad_input(std::string("TWINLIGHT_PLATFORM: '") + env +
                             "' is not auto, egl or osmesa");
    platform = *parsed;
  }
  if (desc.backend == BackendChoice::kNull) {
    Session s;
    s.backend = core::create_null_backend();
    s.reason = "null, no GL context (asked for null: it records what it would draw)";
    return s;
  }
  // Auto is checked at modern's cost: that is the backend it tries first.
  const bool legacy = desc.backend == BackendChoice::kLegacy;
  auto fits = check_frame_memory(desc.width, desc.height,
                                 legacy ? kLegacyBytesPerPixel : kModernBytesPerPixel,
                                 legacy ? "legacy" : "modern");
  if (!fits) return fits.error();
  if (desc.retain_freed_memory) retain_freed_heap();
  std::string why;
  if (desc.backend != BackendChoice::kAuto) {
    const bool modern = desc.backend == BackendChoice::kModern;
    Attempt a = open_backend(modern, platform, desc, &why);
    if (a) a->reason += " (asked for " + std::string(to_string(desc.backend)) + ")";
    return a;
  }
  // auto: modern only where a 4.5 core context is made on the first platform choice for it.
  const PlatformKind first =
      platform == PlatformChoice::kOsmesa ? PlatformKind::kOsmesa : PlatformKind::kEgl;
  Attempt m = try_pair(true, first, desc);
  if (m) {
    m->reason += " (auto: a 4.5 core context was available)";
    return m;
  }
  Attempt l = open_backend(false, platform, desc, &why);
  if (l)
    l->reason += " (auto: no 4.5 core context: " + m.error().message + ")";
  else
    return core::Error{"no usable GL context: " + m.error().message + "; " + why,
                       core::ErrorKind::kNoGl};
  return l;
}

}  // namespace twinlight::platform
