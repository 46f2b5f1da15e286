// combiners.hpp: the GL 1.3/1.4 texture-environment combiner, set up one unit at a time: what
// every fixed-function lighting pass is built from (docs/architecture.md: backends draw what core
// planned). Alpha goes through each unit from the previous one unless a unit says otherwise, so a
// value carried in alpha (the shadow taps' average, the volume blend) reaches the blender.
#pragma once

#include <glm/glm.hpp>

#include "backend_legacy/gl14_device.hpp"

namespace twinlight::legacy {

// On the active unit: RGB = op(src0, src1) x scale (1, 2 or 4); alpha = the previous unit's.
void combine(Gl14Device& d, GLenum op, GLenum src0, GLenum src1, float scale);
// On the active unit: RGB = INTERPOLATE(texture, src1, src2 read as operand2), i.e. texture x a2 +
// src1 x (1 - a2), unscaled; alpha is left as it was set.
void interpolate_from_texture(Gl14Device& d, GLenum src1, GLenum src2, GLenum operand2);
// On the active unit, already in GL_COMBINE: RGB = the previous unit's, unscaled.
void pass_previous_rgb(Gl14Device& d);
// Makes `unit` active with `texture` on GL_TEXTURE_2D; sphere-table texgen when asked.
void bind_unit(Gl14Device& d, int unit, GLuint texture, bool sphere_texgen);
// Makes `unit` active with the cube map `texture` under GL_NORMAL_MAP texgen (the eye normal).
void bind_cube_unit(Gl14Device& d, int unit, GLuint texture);
// Back to GL's defaults on `unit` (MODULATE, no texture, no texgen), and on units [0, count).
void reset_unit(Gl14Device& d, int unit);
void reset_units(Gl14Device& d, int count);
// The texture-environment colour of `unit`: (albedo, 1), the constant a unit multiplies by.
void set_albedo_constant(Gl14Device& d, int unit, const glm::vec3& albedo);

}  // namespace twinlight::legacy
