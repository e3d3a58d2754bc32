# End-to-end tests of the `quartet` viewer under Xvfb (started by the test script itself).
# The checker links the renderer only (EXR/PNG readers), no GL.
add_executable(quartet-snapshot-check snapshot_check.cpp)
target_link_libraries(quartet-snapshot-check PRIVATE quartet_renderer quartet_warnings)
if(TARGET quartet)
  add_test(NAME gui.viewer_snapshot_end_to_end
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_e2e.sh snapshot $<TARGET_FILE:quartet>
                   $<TARGET_FILE:quartet-snapshot-check> ${QUARTET_ASSETS_DIR}/scenes/cornell-box.gltf)
  set_tests_properties(gui.viewer_snapshot_end_to_end PROPERTIES TIMEOUT 90 LABELS gui)
  add_test(NAME gui.viewer_long_iteration
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_e2e.sh long $<TARGET_FILE:quartet>
                   $<TARGET_FILE:quartet-snapshot-check> ${QUARTET_ASSETS_DIR}/hard/glass-mirror-room.gltf)
  set_tests_properties(gui.viewer_long_iteration PROPERTIES TIMEOUT 90 LABELS gui)
  add_test(NAME gui.viewer_environment
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_e2e.sh environment $<TARGET_FILE:quartet>
                   $<TARGET_FILE:quartet-snapshot-check>
                   ${QUARTET_ASSETS_DIR}/blender/blender-environment.glb)
  set_tests_properties(gui.viewer_environment PROPERTIES TIMEOUT 90 LABELS gui)
  add_test(NAME gui.viewer_load_progress
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_e2e.sh load $<TARGET_FILE:quartet>
                   $<TARGET_FILE:quartet-snapshot-check> ${PROJECT_SOURCE_DIR}/tools/scale_scenes.py)
  set_tests_properties(gui.viewer_load_progress PROPERTIES TIMEOUT 90 LABELS gui)
  add_test(NAME gui.viewer_without_display
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_e2e.sh no-display $<TARGET_FILE:quartet>)
  set_tests_properties(gui.viewer_without_display PROPERTIES TIMEOUT 30 LABELS gui)
endif()
