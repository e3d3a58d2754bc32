# The committed scenes must be exactly what quartet-assetgen writes: regenerate them into the
# build tree and compare byte for byte. A scene edited by hand, a stale file, or a generator
# that stopped being deterministic fails here.
if(NOT TARGET quartet-assetgen)
  return()
endif()

set(QUARTET_ASSETGEN_OUT ${CMAKE_BINARY_DIR}/test-output/assetgen)

add_test(NAME assets.clean
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${QUARTET_ASSETGEN_OUT}/all ${QUARTET_ASSETGEN_OUT}/hard)
set_tests_properties(assets.clean PROPERTIES FIXTURES_SETUP assets_clean LABELS assets)

# Each set the generator writes (--set), the committed folder it must match, and its scenes.
set(QUARTET_ASSET_SETS scenes hard)
set(QUARTET_ASSET_SET_scenes_OUT all)
set(QUARTET_ASSET_SET_scenes_DIR ${PROJECT_SOURCE_DIR}/assets/scenes)
set(QUARTET_ASSET_SET_scenes_NAMES cornell-box cornell-spheres door-ajar caustic-glass furnace)
set(QUARTET_ASSET_SET_hard_OUT hard)
set(QUARTET_ASSET_SET_hard_DIR ${PROJECT_SOURCE_DIR}/assets/hard)
set(QUARTET_ASSET_SET_hard_NAMES
    door-nearly-closed keyhole sealed-light thin-walled-box glass-mirror-room tiny-bright-light sds light-in-glass-sphere
    camera-inside-object degenerate-geometry scale-1e-3 scale-1e5 ior-one furnace-spheres tir-trap)

foreach(set ${QUARTET_ASSET_SETS})
  set(out ${QUARTET_ASSETGEN_OUT}/${QUARTET_ASSET_SET_${set}_OUT})
  set(dir ${QUARTET_ASSET_SET_${set}_DIR})
  add_test(NAME assets.generate.${set}
           COMMAND $<TARGET_FILE:quartet-assetgen> ${out} --set ${set})
  set_tests_properties(assets.generate.${set} PROPERTIES
    FIXTURES_REQUIRED assets_clean FIXTURES_SETUP assets_generated_${set} LABELS assets)

  # Every scene the generator knows, plus anything else committed beside them (which then fails:
  # the generator did not produce it).
  set(scene_files)
  foreach(scene ${QUARTET_ASSET_SET_${set}_NAMES})
    list(APPEND scene_files ${scene}.gltf ${scene}.bin)
  endforeach()
  file(GLOB committed RELATIVE ${dir} CONFIGURE_DEPENDS ${dir}/*.gltf ${dir}/*.bin)
  list(APPEND scene_files ${committed})
  list(REMOVE_DUPLICATES scene_files)
  # The shipped scenes keep their test names (assets.matches.FILE); the hard ones say so.
  set(prefix assets.matches)
  if(NOT set STREQUAL "scenes")
    set(prefix assets.matches.${set})
  endif()
  foreach(file ${scene_files})
    add_test(NAME ${prefix}.${file}
             COMMAND ${CMAKE_COMMAND} -E compare_files ${out}/${file} ${dir}/${file})
    set_tests_properties(${prefix}.${file} PROPERTIES
      FIXTURES_REQUIRED assets_generated_${set} LABELS assets)
  endforeach()
endforeach()

# --furnace-albedo / --furnace-emission / --only furnace write just a furnace with those values.
add_test(NAME assets.furnace_options
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:quartet-assetgen>
                 -DOUT_DIR=${QUARTET_ASSETGEN_OUT}/furnace-options
                 -P ${CMAKE_CURRENT_LIST_DIR}/assets_check_furnace.cmake)
set_tests_properties(assets.furnace_options PROPERTIES LABELS assets)

# Values the furnace cannot take (ρ ≥ 1 has no finite solution), unknown scenes and scenes of
# the other set are refused.
add_test(NAME assets.rejects_albedo_one
         COMMAND $<TARGET_FILE:quartet-assetgen> ${QUARTET_ASSETGEN_OUT}/rejected
                 --only furnace --furnace-albedo 1)
add_test(NAME assets.rejects_unknown_scene
         COMMAND $<TARGET_FILE:quartet-assetgen> ${QUARTET_ASSETGEN_OUT}/rejected --only no-such)
add_test(NAME assets.rejects_scene_of_other_set
         COMMAND $<TARGET_FILE:quartet-assetgen> ${QUARTET_ASSETGEN_OUT}/rejected --set hard
                 --only furnace)
add_test(NAME assets.rejects_unknown_set
         COMMAND $<TARGET_FILE:quartet-assetgen> ${QUARTET_ASSETGEN_OUT}/rejected --set no-such)
set_tests_properties(assets.rejects_albedo_one assets.rejects_unknown_scene
                     assets.rejects_scene_of_other_set assets.rejects_unknown_set PROPERTIES
  WILL_FAIL TRUE LABELS assets)
