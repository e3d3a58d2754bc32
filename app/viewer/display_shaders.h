#pragma once
// shaders/display.vert and display.frag, embedded by shaders/embed_shaders.cmake.
extern const char* const kDisplayVertexShader;
extern const char* const kDisplayFragmentShader;
