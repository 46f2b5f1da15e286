#version 450 core
// Depth-only pre-pass: no colour; the depth buffer is the output.
void main() {}
