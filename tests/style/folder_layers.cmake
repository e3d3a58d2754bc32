# cmake -DROOT=<source dir> -P folder_layers.cmake: every #include "folder/..." in renderer/
# points to a folder of a lower layer (README.md's layout table says why in this order), so no
# two folders include each other and none includes what it serves. A folder missing from the
# table, or an include of a folder outside renderer/ (bench/, ui/), fails too.
set(layers
    "math:0"
    "sampling:1" "metrics:1" "io:1" "film:1"
    "material:2" "mcmc:2"
    "scene:3"
    "camera:4" "photon:4"
    "gather:5"
    "integrator:6"
    "session:7")
foreach(entry ${layers})
  string(REPLACE ":" ";" pair ${entry})
  list(GET pair 0 folder)
  list(GET pair 1 rank)
  set(rank_${folder} ${rank})
endforeach()

file(GLOB_RECURSE files RELATIVE ${ROOT}/renderer ${ROOT}/renderer/*.h ${ROOT}/renderer/*.cpp)
set(violations 0)
foreach(file ${files})
  get_filename_component(folder ${file} DIRECTORY)
  if(NOT DEFINED rank_${folder})
    message(NOTICE "renderer/${folder}/ is not in the layer table of ${CMAKE_CURRENT_LIST_FILE}")
    math(EXPR violations "${violations} + 1")
    continue()
  endif()
  file(STRINGS ${ROOT}/renderer/${file} includes REGEX "^#include \"[a-z_]+/")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" target "${line}")
    if(target STREQUAL folder)
      continue()
    endif()
    if(NOT DEFINED rank_${target})
      message(NOTICE "renderer/${file}: includes ${target}/, which is not a renderer/ layer")
      math(EXPR violations "${violations} + 1")
    elseif(NOT rank_${target} LESS rank_${folder})
      message(NOTICE "renderer/${file}: ${folder}/ (layer ${rank_${folder}}) includes ${target}/ (layer ${rank_${target}}): includes must point to a lower layer")
      math(EXPR violations "${violations} + 1")
    endif()
  endforeach()
endforeach()
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) against the folder layers")
endif()
