#include "platforms/context/session.hpp"

#include <cstdlib>

#include "backend_legacy/legacy_backend.hpp"
#include "backend_modern/modern_backend.hpp"

namespace platform {
namespace {

using Attempt = core::Result<Session>;

Attempt try_pair(bool modern, PlatformKind kind, const SessionDesc& d) {
  ContextDesc cd;
  cd.platform = kind;
  cd.profile = modern ? Profile::kCore45 : Profile::kCompatibility;
  cd.width = d.width;
  cd.height = d.height;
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
std::vector<PlatformKind> platforms_for(bool modern, const std::string& platform) {
  if (platform == "egl") return {PlatformKind::kEgl};
  if (platform == "osmesa") return {PlatformKind::kOsmesa};
  if (modern) return {PlatformKind::kEgl, PlatformKind::kOsmesa};
  return {PlatformKind::kOsmesa, PlatformKind::kEgl};
}

Attempt open_backend(bool modern, const std::string& platform, const SessionDesc& d,
                     std::string* why) {
  for (PlatformKind k : platforms_for(modern, platform)) {
    Attempt a = try_pair(modern, k, d);
    if (a) return a;
    *why += (why->empty() ? "" : "; ") + a.error().message;
  }
  return core::Error{*why, core::ErrorKind::kNoGl};
}

}  // namespace

core::Result<Session> open_session(const SessionDesc& desc) {
  std::string platform = desc.platform;
  const char* env = std::getenv("TWINLIGHT_PLATFORM");
  if (platform == "auto" && env && *env) platform = env;
  if (platform != "auto" && platform != "egl" && platform != "osmesa") {
    return core::bad_input("--platform/TWINLIGHT_PLATFORM: '" + platform +
                           "' is not auto, egl or osmesa");
  }
  if (desc.backend != "auto" && desc.backend != "modern" && desc.backend != "legacy") {
    return core::bad_input("--backend: '" + desc.backend + "' is not auto, modern or legacy");
  }
  std::string why;
  if (desc.backend == "modern" || desc.backend == "legacy") {
    Attempt a = open_backend(desc.backend == "modern", platform, desc, &why);
    if (a) a->reason += " (asked for " + desc.backend + ")";
    return a;
  }
  // auto: modern only where a 4.5 core context is made on the first platform choice for it.
  const PlatformKind first = platform == "osmesa" ? PlatformKind::kOsmesa : PlatformKind::kEgl;
  Attempt m = try_pair(true, first, desc);
  if (m) {
    m->reason += " (auto: a 4.5 core context was available)";
    return m;
  }
  const std::string fallback_platform = platform == "auto" ? "auto" : platform;
  Attempt l = open_backend(false, fallback_platform, desc, &why);
  if (l)
    l->reason += " (auto: no 4.5 core context: " + m.error().message + ")";
  else
    return core::Error{"no usable GL context: " + m.error().message + "; " + why,
                       core::ErrorKind::kNoGl};
  return l;
}

}  // namespace platform
