#version 450 core
// vo's second front layer (core::SsaoPlan::second_front): the nearest front face behind the first
// surface seen at each pixel, as a window depth. The pass tests against the pre-pass's depth with
// GL_GREATER and writes none, so the first surface's own face is dropped before the shader runs,
// and blending with GL_MIN keeps the nearest of the rest.
layout(location = 0) out float o_second_front;

void main() { o_second_front = gl_FragCoord.z; }
