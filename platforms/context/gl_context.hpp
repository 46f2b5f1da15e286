// gl_context.hpp: where the program meets a machine's GL. A context is made headless on one of two
// platforms and hands out get_proc_address; it knows nothing of the backends (Filament's split of
// platform from driver). Both libraries are opened with dlopen at run time, never linked, so that
// libOSMesa's own gl* symbols cannot collide with libGL/libOpenGL, and a missing library is a
// clear error (exit 3) instead of a loader failure.
#pragma once

#include <memory>
#include <string>

#include "core/plan/backend.hpp"
#include "core/base/error.hpp"

namespace twinlight::platform {

enum class PlatformKind { kEgl, kOsmesa };
enum class Profile { kCore45, kCompatibility };

// sokol-style description: ContextDesc{} is a 640x480 EGL 4.5 core context.
struct ContextDesc {
  PlatformKind platform = PlatformKind::kEgl;
  Profile profile = Profile::kCore45;
  int width = 640;  // size of the default framebuffer (pbuffer or OSMesa buffer)
  int height = 480;
  bool debug = true;  // a debug context, so KHR_debug reports every GL error
  // Bits a channel of the default framebuffer: 8, or 16 (unsigned normalised) where the platform
  // has it; the legacy path asks 16 so that its dark tones do not band before the sRGB curve.
  int color_bits = 8;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual core::GetProcAddress get_proc_address() const = 0;
  virtual bool make_current() = 0;
  virtual std::string describe() const = 0;  // "EGL surfaceless, 4.5 core, llvmpipe ..."
  const ContextDesc& desc() const { return desc_; }

 protected:
  explicit GlContext(const ContextDesc& d) : desc_(d) {}
  ContextDesc desc_;
};

core::Result<std::unique_ptr<GlContext>> create_egl_context(const ContextDesc& desc);
core::Result<std::unique_ptr<GlContext>> create_osmesa_context(const ContextDesc& desc);
core::Result<std::unique_ptr<GlContext>> create_context(const ContextDesc& desc);

// TWINLIGHT_DISABLE_EGL=1 makes EGL unavailable, so the `auto` fallback can be tested.
bool egl_disabled_by_environment();

const char* to_string(PlatformKind k);
const char* to_string(Profile p);

}  // namespace twinlight::platform
