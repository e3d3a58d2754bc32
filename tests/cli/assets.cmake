# The committed scenes must be exactly what quartet-assetgen writes: regenerate them into the
# build tree and compare byte for byte. A scene edited by hand, a stale file, or a generator
# that stopped being deterministic fails here.
if(NOT TARGET quartet-assetgen)
  return()
endif()

set(QUARTET_ASSETGEN_OUT ${CMAKE_BINARY_DIR}/test-output/assetgen)
set(QUARTET_SCENES_DIR ${PROJECT_SOURCE_DIR}/assets/scenes)

add_test(NAME assets.clean
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${QUARTET_ASSETGEN_OUT}/all)
set_tests_properties(assets.clean PROPERTIES FIXTURES_SETUP assets_clean LABELS assets)

add_test(NAME assets.generate
         COMMAND $<TARGET_FILE:quartet-assetgen> ${QUARTET_ASSETGEN_OUT}/all)
set_tests_properties(assets.generate PROPERTIES
  FIXTURES_REQUIRED assets_clean FIXTURES_SETUP assets_generated LABELS assets)

# Every scene the generator knows, plus anything else committed beside them (which then fails:
# the generator did not produce it).
set(scene_files)
foreach(scene cornell-box cornell-spheres door-ajar caustic-glass furnace)
  list(APPEND scene_files ${scene}.gltf ${scene}.bin)
endforeach()
file(GLOB committed RELATIVE ${QUARTET_SCENES_DIR} CONFIGURE_DEPENDS
     ${QUARTET_SCENES_DIR}/*.gltf ${QUARTET_SCENES_DIR}/*.bin)
list(APPEND scene_files ${committed})
list(REMOVE_DUPLICATES scene_files)
foreach(file ${scene_files})
  add_test(NAME assets.matches.${file}
           COMMAND ${CMAKE_COMMAND} -E compare_files
                   ${QUARTET_ASSETGEN_OUT}/all/${file} ${QUARTET_SCENES_DIR}/${file})
  set_tests_properties(assets.matches.${file} PROPERTIES
    FIXTURES_REQUIRED assets_generated LABELS assets)
endforeach()

# --furnace-albedo / --furnace-emission / --only furnace write just a furnace with those values.
add_test(NAME assets.furnace_options
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:quartet-assetgen>
                 -DOUT_DIR=${QUARTET_ASSETGEN_OUT}/furnace-options
                 -P ${CMAKE_CURRENT_LIST_DIR}/assets_check_furnace.cmake)
set_tests_properties(assets.furnace_options PROPERTIES LABELS assets)

# Values the furnace cannot take (ρ ≥ 1 has no finite solution) and unknown scenes are refused.
add_test(NAME assets.rejects_albedo_one
         COMMAND $<TARGET_FILE:quartet-assetgen> ${QUARTET_ASSETGEN_OUT}/rejected
                 --only furnace --furnace-albedo 1)
add_test(NAME assets.rejects_unknown_scene
         COMMAND $<TARGET_FILE:quartet-assetgen> ${QUARTET_ASSETGEN_OUT}/rejected --only no-such)
set_tests_properties(assets.rejects_albedo_one assets.rejects_unknown_scene PROPERTIES
  WILL_FAIL TRUE LABELS assets)
