// tinygltf's parser compiled into the fuzz target, instrumented, instead of Debian's
// libtinygltf.so (the same 2.7.0 header): libFuzzer then sees coverage inside the JSON and
// buffer parsing, and ASan checks it. stb_image and stb_image_write come from libstb, as in the
// normal build; the header's defaults are left alone so every translation unit agrees on
// TinyGLTF's layout.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
