# OSMesa tests of the display shaders and the ImGui panels. This executable must never link
# glvnd (OpenGL::GL) or glfw: with them ahead of libOSMesa every GL call binds to glvnd's stubs
# and silently does nothing (deps.md pitfall 4).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
if(NOT TARGET quartet_ui)
  add_subdirectory(${PROJECT_SOURCE_DIR}/ui ${CMAKE_BINARY_DIR}/ui)
endif()
include(${PROJECT_SOURCE_DIR}/shaders/embed_shaders.cmake)
quartet_embed_shaders(${CMAKE_CURRENT_BINARY_DIR}/display_shaders.cpp)

# Debian's prebuilt ImGui OpenGL3 backend loads GL through gl3w (dlopen libGL), which fails under
# OSMesa; the backend's source, compiled with a custom loader, calls libOSMesa directly
# (deps.md pitfall 3). Third-party code: no -Werror.
set(QUARTET_IMGUI_GL3_SOURCE /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
add_library(quartet_imgui_gl3_osmesa OBJECT ${QUARTET_IMGUI_GL3_SOURCE})
target_compile_definitions(quartet_imgui_gl3_osmesa PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM GL_GLEXT_PROTOTYPES)
target_compile_options(quartet_imgui_gl3_osmesa PRIVATE -include GL/gl.h -w)
target_include_directories(quartet_imgui_gl3_osmesa PRIVATE /usr/include/imgui/backends)
target_link_libraries(quartet_imgui_gl3_osmesa PRIVATE PkgConfig::IMGUI)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_gl ${sources} ${PROJECT_SOURCE_DIR}/app/viewer/gl_display.cpp
                       ${CMAKE_CURRENT_BINARY_DIR}/display_shaders.cpp $<TARGET_OBJECTS:quartet_imgui_gl3_osmesa>)
target_include_directories(test_gl PRIVATE ${PROJECT_SOURCE_DIR}/app/viewer)
target_link_libraries(test_gl PRIVATE quartet_ui quartet_renderer quartet_warnings PkgConfig::OSMESA GTest::gtest_main)
target_compile_definitions(test_gl PRIVATE QUARTET_ASSETS_DIR="${QUARTET_ASSETS_DIR}")
gtest_discover_tests(test_gl DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
