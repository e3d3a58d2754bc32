# The viewer's panels (Dear ImGui 1.86): no GL here, so the same library serves the GLFW viewer
# and the OSMesa panel test (deps.md pitfall 4 is about GL libraries only).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB QUARTET_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(quartet_ui STATIC ${QUARTET_UI_SOURCES})
target_include_directories(quartet_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quartet_ui PUBLIC quartet_renderer PkgConfig::IMGUI PRIVATE quartet_warnings)
