#version 300 es
// Writes nothing but depth (colour writes are masked off by the caller).
precision mediump float;

out vec4 o_color;

void main() { o_color = vec4(0.0); }
