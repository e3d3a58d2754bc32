# The renderer library: no GL, GLFW or ImGui here (architecture.md).

# quartet_add_renderer_library(NAME [EXCLUDE_FROM_ALL] [TINYGLTF TARGET]): one copy of the library;
# the sanitized copies below and the fuzz target's (tools/fuzz/) differ only in their flags, and
# the fuzz copy in the tinygltf it links (TARGET instead of Debian's compiled TinyGLTF::TinyGLTF).
function(quartet_add_renderer_library name)
  cmake_parse_arguments(arg "EXCLUDE_FROM_ALL" "TINYGLTF" "" ${ARGN})
  if(NOT arg_TINYGLTF)
    set(arg_TINYGLTF TinyGLTF::TinyGLTF)
  endif()
  set(dir ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(arg_EXCLUDE_FROM_ALL)
    add_library(${name} STATIC EXCLUDE_FROM_ALL ${sources})
  else()
    add_library(${name} STATIC ${sources})
  endif()
  target_include_directories(${name} PUBLIC ${dir})
  target_link_libraries(${name}
    PUBLIC glm::glm TBB::tbb nlohmann_json::nlohmann_json Threads::Threads
    PRIVATE quartet_warnings embree ${arg_TINYGLTF} tinyexr::tinyexr PkgConfig::STB)
endfunction()

quartet_add_renderer_library(quartet_renderer)

# The same sources built with ThreadSanitizer, only for tests/session's TSan run (see
# tests/session/tsan_test.cmake); the library above is never instrumented. -g1 gives reports
# line numbers at a fraction of -g's compile time.
if(QUARTET_TSAN_TESTS)
  quartet_add_renderer_library(quartet_renderer_tsan EXCLUDE_FROM_ALL)
  target_compile_options(quartet_renderer_tsan PUBLIC -fsanitize=thread -g1)
  target_link_options(quartet_renderer_tsan PUBLIC -fsanitize=thread)
endif()

# The same sources with AddressSanitizer + UBSan, for the asan.* copy of the test suite
# (tests/CMakeLists.txt, option QUARTET_ASAN_TESTS). The flags are PUBLIC so that every test
# executable linking it is instrumented the same way. -O1 (after Release's -O3, so it wins)
# and -g1 keep compile time down while reports keep line numbers; UBSan does not recover, so
# one report aborts the test. g++'s "undefined" leaves out float-cast-overflow, the renderer's
# likeliest UB (a NaN or huge coordinate cast to a pixel or cell index): added by name.
if(QUARTET_ASAN_TESTS)
  quartet_add_renderer_library(quartet_renderer_asan EXCLUDE_FROM_ALL)
  target_compile_options(quartet_renderer_asan PUBLIC
    -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
    -fno-omit-frame-pointer -O1 -g1)
  target_link_options(quartet_renderer_asan PUBLIC -fsanitize=address,undefined,float-cast-overflow)
endif()
