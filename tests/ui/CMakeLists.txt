# test_ui: the panels' content without GL: the Settings panel's row model (ui/settings_rows.h)
# and the panel drawn by Dear ImGui without a backend (fonts built, frames never rendered).
if(NOT TARGET quartet_ui)
  add_subdirectory(${PROJECT_SOURCE_DIR}/ui ${CMAKE_BINARY_DIR}/ui)
endif()
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_ui ${sources})
target_link_libraries(test_ui PRIVATE quartet_ui quartet_renderer quartet_warnings GTest::gtest_main)
gtest_discover_tests(test_ui DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)
