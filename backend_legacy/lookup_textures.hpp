// lookup_textures.hpp: the textures of the fixed-function path: the per-frame SH sphere tables
// (light and dark rig, colour and AOV encodings, core/sh/sphere_lut.hpp), the per-pixel sun's cube
// maps and the lit cube (core/sh/sun_cube.hpp), the normal cube, and a 1x1
// white texture that keeps a combiner unit enabled. Also the texgen that indexes a sphere table by
// the eye normal.
#pragma once

#include "backend_legacy/gl14_device.hpp"
#include "core/sh/sphere_lut.hpp"
#include "core/sh/sun_cube.hpp"

namespace twinlight::legacy {

enum class Table { kLightColor, kDarkColor, kLightAov, kDarkAov, kCount };
// core::FramePlan::sun_cube_color, sun_cube_aov and lit_cube.
enum class SunTable { kColor, kAov, kLit, kCount };

class LookupTextures {
 public:
  explicit LookupTextures(Gl14Device& d) : d_(d) {}
  ~LookupTextures();
  void init();
  // Uploads a table; its texture is made at the first upload and remade when the size changes.
  void upload(Table t, const core::SphereLut& lut);
  GLuint get(Table t) const { return tables_[int(t)]; }
  // The same for the per-pixel sun's cube maps (core/sh/sun_cube.hpp).
  void upload(SunTable t, const core::SunCube& cube);
  GLuint get(SunTable t) const { return suns_[int(t)]; }
  GLuint white() const { return white_; }
  GLuint normal_cube() const { return cube_; }

 private:
  Gl14Device& d_;
  GLuint tables_[int(Table::kCount)] = {};
  int sizes_[int(Table::kCount)] = {};
  GLuint suns_[int(SunTable::kCount)] = {};
  int sun_sizes_[int(SunTable::kCount)] = {};
  GLuint white_ = 0, cube_ = 0;
};

// On the active unit: GL_NORMAL_MAP texgen on S and T and core's stereographic texture matrix,
// so (s/q, t/q) = core::sphere_lut_coord(n) with n the eye-space normal.
void bind_sphere_texgen(Gl14Device& d);
// On the active unit: GL_NORMAL_MAP texgen on S, T, R with an identity texture matrix.
void bind_cube_texgen(Gl14Device& d);
void unbind_texgen(Gl14Device& d);

}  // namespace twinlight::legacy
