// egl_context.cpp: a headless EGL context on Mesa's surfaceless platform (EGL_MESA_platform_
// surfaceless), falling back to the device platform (EGL_EXT_platform_device), with a pbuffer as
// the default framebuffer so that a fixed-function backend (no FBOs in GL 1.x) can draw too.
#include <dlfcn.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <string>
#include <vector>

#include "platforms/context/gl_context.hpp"

namespace twinlight::platform {
namespace {

struct EglApi {
  void* lib = nullptr;
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT = nullptr;
  PFNEGLQUERYDEVICESEXTPROC QueryDevicesEXT = nullptr;
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLCREATEPBUFFERSURFACEPROC CreatePbufferSurface = nullptr;
  PFNEGLDESTROYSURFACEPROC DestroySurface = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLGETERRORPROC GetError = nullptr;
};

template <class F>
bool load(void* lib, F& f, const char* name) {
  f = reinterpret_cast<F>(dlsym(lib, name));
  return f != nullptr;
}

core::Result<EglApi> open_egl() {
  EglApi api;
  api.lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
  if (!api.lib)
    return core::Error{std::string("EGL: cannot open libEGL.so.1: ") + dlerror(),
                       core::ErrorKind::kNoGl};
  bool ok = load(api.lib, api.GetProcAddress, "eglGetProcAddress") &&
            load(api.lib, api.QueryString, "eglQueryString") &&
            load(api.lib, api.Initialize, "eglInitialize") &&
            load(api.lib, api.Terminate, "eglTerminate") &&
            load(api.lib, api.ChooseConfig, "eglChooseConfig") &&
            load(api.lib, api.BindAPI, "eglBindAPI") &&
            load(api.lib, api.CreateContext, "eglCreateContext") &&
            load(api.lib, api.DestroyContext, "eglDestroyContext") &&
            load(api.lib, api.CreatePbufferSurface, "eglCreatePbufferSurface") &&
            load(api.lib, api.DestroySurface, "eglDestroySurface") &&
            load(api.lib, api.MakeCurrent, "eglMakeCurrent") &&
            load(api.lib, api.GetError, "eglGetError");
  if (!ok) {
    dlclose(api.lib);
    return core::Error{"EGL: libEGL.so.1 lacks an EGL 1.4 entry point", core::ErrorKind::kNoGl};
  }
  api.GetPlatformDisplayEXT = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      api.GetProcAddress("eglGetPlatformDisplayEXT"));
  api.QueryDevicesEXT =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(api.GetProcAddress("eglQueryDevicesEXT"));
  return api;
}

bool has_extension(const char* list, const char* ext) {
  if (!list) return false;
  const std::string s = std::string(" ") + list + " ";
  return s.find(std::string(" ") + ext + " ") != std::string::npos;
}

class EglContext final : public GlContext {
 public:
  EglContext(const ContextDesc& d, EglApi api) : GlContext(d), api_(api) {}
  ~EglContext() override {
    if (display_ != EGL_NO_DISPLAY) {
      api_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (surface_ != EGL_NO_SURFACE) api_.DestroySurface(display_, surface_);
      if (context_ != EGL_NO_CONTEXT) api_.DestroyContext(display_, context_);
    }
    // No eglTerminate: an EGLDisplay is shared by every context on it (tests hold several), and
    // terminating it would pull the others' contexts away. libEGL stays loaded for the same
    // reason, and because Mesa's drivers register exit handlers that dlclose would orphan.
  }

  core::Status init() {
    const char* client = api_.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    std::string why;
    if (api_.GetPlatformDisplayEXT && has_extension(client, "EGL_MESA_platform_surfaceless")) {
      display_ =
          api_.GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (try_display("surfaceless", &why)) return {};
    }
    if (api_.GetPlatformDisplayEXT && api_.QueryDevicesEXT &&
        has_extension(client, "EGL_EXT_platform_device")) {
      EGLDeviceEXT devices[8];
      EGLint count = 0;
      if (api_.QueryDevicesEXT(8, devices, &count)) {
        for (EGLint i = 0; i < count; ++i) {
          display_ = api_.GetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          if (try_display("device " + std::to_string(i), &why)) return {};
        }
      }
    }
    return core::Error{"EGL: no headless display gave a " + std::string(to_string(desc_.profile)) +
                           " context" + (why.empty() ? "" : ": " + why),
                       core::ErrorKind::kNoGl};
  }

  core::GetProcAddress get_proc_address() const override {
    auto gpa = api_.GetProcAddress;
    return [gpa](const char* name) { return reinterpret_cast<void*>(gpa(name)); };
  }
  bool make_current() override { return api_.MakeCurrent(display_, surface_, surface_, context_); }
  std::string describe() const override {
    return "EGL " + platform_name_ + ", " + to_string(desc_.profile) +
           (color_bits_ == 16 ? ", 16-bit colour" : "");
  }

 private:
  bool try_display(const std::string& name, std::string* why) {
    if (display_ == EGL_NO_DISPLAY) return false;
    EGLint major = 0, minor = 0;
    if (!api_.Initialize(display_, &major, &minor)) {
      *why = name + ": eglInitialize failed";
      display_ = EGL_NO_DISPLAY;
      return false;
    }
    EGLConfig config;
    if (!choose_config(&config) || !api_.BindAPI(EGL_OPENGL_API)) {
      *why = name + ": no RGBA8/depth24 pbuffer config for desktop GL";
      return fail();
    }
    std::vector<EGLint> ctx = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               desc_.profile == Profile::kCore45
                                   ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                   : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT};
    if (desc_.profile == Profile::kCore45)
      ctx.insert(ctx.end(), {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5});
    if (desc_.debug) ctx.insert(ctx.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});
    ctx.push_back(EGL_NONE);
    context_ = api_.CreateContext(display_, config, EGL_NO_CONTEXT, ctx.data());
    if (context_ == EGL_NO_CONTEXT) {
      *why = name + ": eglCreateContext refused " + to_string(desc_.profile) + " (EGL error 0x" +
             hex(api_.GetError()) + ")";
      return fail();
    }
    const EGLint pb[] = {EGL_WIDTH, desc_.width, EGL_HEIGHT, desc_.height, EGL_NONE};
    surface_ = api_.CreatePbufferSurface(display_, config, pb);
    if (surface_ == EGL_NO_SURFACE || !make_current()) {
      *why = name + ": cannot make a " + std::to_string(desc_.width) + "x" +
             std::to_string(desc_.height) + " pbuffer current";
      return fail();
    }
    platform_name_ = name;
    return true;
  }
  // The desc's colour depth where a config has it, else RGBA8 (describe() says which).
  bool choose_config(EGLConfig* config) {
    std::vector<EGLint> depths = {8};
    if (desc_.color_bits == 16) depths.insert(depths.begin(), 16);
    for (EGLint bits : depths) {
      const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                EGL_OPENGL_BIT,   EGL_RED_SIZE,    bits,
                                EGL_GREEN_SIZE,   bits,            EGL_BLUE_SIZE,
                                bits,             EGL_ALPHA_SIZE,  8,
                                EGL_DEPTH_SIZE,   24,              EGL_NONE};
      EGLint n = 0;
      if (api_.ChooseConfig(display_, attribs, config, 1, &n) && n > 0) {
        color_bits_ = bits;
        return true;
      }
    }
    return false;
  }
  bool fail() {
    if (context_ != EGL_NO_CONTEXT) api_.DestroyContext(display_, context_);
    context_ = EGL_NO_CONTEXT;
    display_ = EGL_NO_DISPLAY;
    return false;
  }
  static std::string hex(EGLint v) {
    char b[16];
    std::snprintf(b, sizeof b, "%04x", v);
    return b;
  }

  EglApi api_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLint color_bits_ = 8;
  std::string platform_name_;
};

}  // namespace

core::Result<std::unique_ptr<GlContext>> create_egl_context(const ContextDesc& desc) {
  if (egl_disabled_by_environment()) {
    return core::Error{"EGL: disabled by TWINLIGHT_DISABLE_EGL", core::ErrorKind::kNoGl};
  }
  auto api = open_egl();
  if (!api) return api.error();
  auto ctx = std::make_unique<EglContext>(desc, *api);
  auto ok = ctx->init();
  if (!ok) return ok.error();
  return std::unique_ptr<GlContext>(std::move(ctx));
}

}  // namespace twinlight::platform
