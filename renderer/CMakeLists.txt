# The renderer library: no GL, GLFW or ImGui here (architecture.md).
file(GLOB_RECURSE QUARTET_RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(quartet_renderer STATIC ${QUARTET_RENDERER_SOURCES})
target_include_directories(quartet_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quartet_renderer
  PUBLIC glm::glm TBB::tbb nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE quartet_warnings embree TinyGLTF::TinyGLTF tinyexr::tinyexr PkgConfig::STB)

# The same sources built with ThreadSanitizer, only for tests/session's TSan run (see
# tests/session/tsan_test.cmake); the library above is never instrumented. -g1 gives reports
# line numbers at a fraction of -g's compile time.
if(QUARTET_TSAN_TESTS)
  add_library(quartet_renderer_tsan STATIC EXCLUDE_FROM_ALL ${QUARTET_RENDERER_SOURCES})
  target_include_directories(quartet_renderer_tsan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(quartet_renderer_tsan PUBLIC -fsanitize=thread -g1)
  target_link_options(quartet_renderer_tsan PUBLIC -fsanitize=thread)
  target_link_libraries(quartet_renderer_tsan
    PUBLIC glm::glm TBB::tbb nlohmann_json::nlohmann_json Threads::Threads
    PRIVATE quartet_warnings embree TinyGLTF::TinyGLTF tinyexr::tinyexr PkgConfig::STB)
endif()
