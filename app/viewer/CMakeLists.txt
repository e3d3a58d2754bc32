# quartet: the interactive viewer (GLFW window, OpenGL 3.3 core display, Dear ImGui panels from
# ui/, the render thread of renderer/session/).
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
# ui/ is its own library; the top-level CMakeLists.txt does not add it (yet), so the viewer does.
if(NOT TARGET quartet_ui)
  add_subdirectory(${PROJECT_SOURCE_DIR}/ui ${CMAKE_BINARY_DIR}/ui)
endif()
include(${PROJECT_SOURCE_DIR}/shaders/embed_shaders.cmake)
quartet_embed_shaders(${CMAKE_CURRENT_BINARY_DIR}/display_shaders.cpp)
add_executable(quartet main.cpp viewer_window.cpp gl_display.cpp ${CMAKE_CURRENT_BINARY_DIR}/display_shaders.cpp)
target_include_directories(quartet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(quartet PRIVATE QUARTET_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/assets/scenes/cornell-box.gltf")
target_link_libraries(quartet PRIVATE quartet_ui quartet_renderer quartet_warnings CLI11::CLI11 glfw OpenGL::GL)
