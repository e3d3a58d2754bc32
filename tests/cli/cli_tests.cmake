include(${CMAKE_CURRENT_LIST_DIR}/assets.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/render.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/bench.cmake)
