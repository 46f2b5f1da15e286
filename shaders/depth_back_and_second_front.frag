#version 450 core
// vo's back-face and second front layers in one pass over both faces (core::SsaoPlan::back_faces,
// second_front): r, the nearest back face behind the first surface seen at each pixel; g, the
// nearest front face behind it; window depths, 1 for none. The pass tests against the pre-pass's
// depth with GL_GREATER and writes none, so every fragment at or in front of the first surface is
// dropped before the shader runs, and blending with GL_MIN keeps the nearest of the rest in each
// channel. The vertex work is done once for both layers.
layout(location = 0) out vec2 o_layers;

void main() { o_layers = gl_FrontFacing ? vec2(1.0, gl_FragCoord.z) : vec2(gl_FragCoord.z, 1.0); }
