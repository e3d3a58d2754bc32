# cmake -DGENERATOR=... -DOUT_DIR=... -P assets_check_furnace.cmake
# Writes a furnace with ρ = 0.8, Le = 2 and checks the file says so (expected radiance
# Le / (1 − ρ) = 10) and that nothing but the furnace was written.
file(REMOVE_RECURSE ${OUT_DIR})
execute_process(
  COMMAND ${GENERATOR} ${OUT_DIR} --only furnace --furnace-albedo 0.8 --furnace-emission 2
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "quartet-assetgen exited with ${rc}")
endif()

file(GLOB written RELATIVE ${OUT_DIR} ${OUT_DIR}/*)
list(SORT written)
if(NOT written STREQUAL "furnace.bin;furnace.gltf")
  message(FATAL_ERROR "--only furnace wrote: ${written}")
endif()

file(READ ${OUT_DIR}/furnace.gltf gltf)
# CMake has no floating-point arithmetic but if() compares reals, so each check gives bounds.
function(expect_json_between lo hi)
  string(JSON value GET "${gltf}" ${ARGN})
  if(NOT (value GREATER_EQUAL ${lo} AND value LESS_EQUAL ${hi}))
    string(JOIN "." where ${ARGN})
    message(FATAL_ERROR "${where} = ${value}, expected within [${lo}, ${hi}]")
  endif()
endfunction()
foreach(channel 0 1 2)
  expect_json_between(0.799999 0.800001 materials 0 pbrMetallicRoughness baseColorFactor ${channel})
  expect_json_between(0.999999 1.000001 materials 0 emissiveFactor ${channel})
endforeach()
expect_json_between(0 0 materials 0 pbrMetallicRoughness metallicFactor)
expect_json_between(0 0 materials 0 extensions KHR_materials_specular specularFactor)
expect_json_between(1.999999 2.000001
                    materials 0 extensions KHR_materials_emissive_strength emissiveStrength)
expect_json_between(9.99999 10.00001 scenes 0 extras expectedRadiance)

file(SIZE ${OUT_DIR}/furnace.bin bin_size)
string(JSON buffer_length GET "${gltf}" buffers 0 byteLength)
if(NOT bin_size EQUAL buffer_length)
  message(FATAL_ERROR "furnace.bin has ${bin_size} bytes, buffers[0].byteLength says ${buffer_length}")
endif()
