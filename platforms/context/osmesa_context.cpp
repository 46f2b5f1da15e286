// osmesa_context.cpp: Mesa's off-screen context, libOSMesa opened with dlopen(RTLD_LOCAL) so its
// own exported gl* symbols stay private to it. OSMesaCreateContextAttribs gives a 4.5 core or a
// compatibility profile; the default framebuffer is a buffer we own.
#include <dlfcn.h>

#include <GL/osmesa.h>

#include <string>
#include <vector>

#include "platforms/context/gl_context.hpp"

namespace twinlight::platform {
namespace {

using CreateAttribsFn = OSMesaContext (*)(const int*, OSMesaContext);
using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using GetProcFn = OSMESAproc (*)(const char*);
using DestroyFn = void (*)(OSMesaContext);
using PixelStoreFn = void (*)(GLint, GLint);

struct OsmesaApi {
  void* lib = nullptr;
  CreateAttribsFn CreateContextAttribs = nullptr;
  MakeCurrentFn MakeCurrent = nullptr;
  GetProcFn GetProcAddress = nullptr;
  DestroyFn DestroyContext = nullptr;
  PixelStoreFn PixelStore = nullptr;
};

core::Result<OsmesaApi> open_osmesa() {
  OsmesaApi api;
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
    api.lib = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (api.lib) break;
  }
  if (!api.lib) {
    return core::Error{std::string("OSMesa: cannot open libOSMesa.so.8: ") + dlerror(),
                       core::ErrorKind::kNoGl};
  }
  api.CreateContextAttribs =
      reinterpret_cast<CreateAttribsFn>(dlsym(api.lib, "OSMesaCreateContextAttribs"));
  api.MakeCurrent = reinterpret_cast<MakeCurrentFn>(dlsym(api.lib, "OSMesaMakeCurrent"));
  api.GetProcAddress = reinterpret_cast<GetProcFn>(dlsym(api.lib, "OSMesaGetProcAddress"));
  api.DestroyContext = reinterpret_cast<DestroyFn>(dlsym(api.lib, "OSMesaDestroyContext"));
  api.PixelStore = reinterpret_cast<PixelStoreFn>(dlsym(api.lib, "OSMesaPixelStore"));
  if (!api.CreateContextAttribs || !api.MakeCurrent || !api.GetProcAddress || !api.DestroyContext) {
    return core::Error{"OSMesa: the library lacks OSMesaCreateContextAttribs (Mesa >= 12 needed)",
                       core::ErrorKind::kNoGl};
  }
  return api;
}

// Every OSMesa context of the process resolves through one library handle.
OsmesaApi* g_api = nullptr;

class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(const ContextDesc& d) : GlContext(d) {}
  ~OsmesaContext() override {
    if (ctx_) g_api->DestroyContext(ctx_);
  }

  core::Status init() {
    const int profile =
        desc_.profile == Profile::kCore45 ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE;
    std::vector<int> attribs = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                                OSMESA_STENCIL_BITS, 0,           OSMESA_PROFILE,    profile};
    if (desc_.profile == Profile::kCore45) {
      attribs.insert(attribs.end(),
                     {OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5});
    }
    attribs.push_back(0);
    ctx_ = g_api->CreateContextAttribs(attribs.data(), nullptr);
    if (!ctx_) {
      return core::Error{
          std::string("OSMesa: cannot create a ") + to_string(desc_.profile) + " context",
          core::ErrorKind::kNoGl};
    }
    // OSMesa renders into this buffer: RGBA of GL_UNSIGNED_BYTE or GL_UNSIGNED_SHORT.
    buffer_.assign(static_cast<size_t>(desc_.width) * desc_.height * 4 * bytes_per_channel(), 0);
    if (!make_current()) {
      return core::Error{"OSMesa: cannot make the context current", core::ErrorKind::kNoGl};
    }
    return {};
  }

  core::GetProcAddress get_proc_address() const override {
    return [](const char* name) { return reinterpret_cast<void*>(g_api->GetProcAddress(name)); };
  }
  bool make_current() override {
    return g_api->MakeCurrent(ctx_, buffer_.data(),
                              desc_.color_bits == 16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE,
                              desc_.width, desc_.height);
  }
  std::string describe() const override {
    return std::string("OSMesa, ") + to_string(desc_.profile) +
           (desc_.color_bits == 16 ? ", 16-bit colour" : "");
  }

 private:
  size_t bytes_per_channel() const { return desc_.color_bits == 16 ? 2 : 1; }
  OSMesaContext ctx_ = nullptr;
  std::vector<uint8_t> buffer_;
};

}  // namespace

core::Result<std::unique_ptr<GlContext>> create_osmesa_context(const ContextDesc& desc) {
  if (!g_api) {
    auto api = open_osmesa();
    if (!api) return api.error();
    g_api = new OsmesaApi(*api);  // lives for the process, like the library
  }
  auto ctx = std::make_unique<OsmesaContext>(desc);
  auto ok = ctx->init();
  if (!ok) return ok.error();
  return std::unique_ptr<GlContext>(std::move(ctx));
}

}  // namespace twinlight::platform
