# The renderer library: no GL, GLFW or ImGui here (architecture.md).
file(GLOB_RECURSE QUARTET_RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(quartet_renderer STATIC ${QUARTET_RENDERER_SOURCES})
target_include_directories(quartet_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quartet_renderer
  PUBLIC glm::glm TBB::tbb nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE quartet_warnings embree TinyGLTF::TinyGLTF tinyexr::tinyexr PkgConfig::STB)
