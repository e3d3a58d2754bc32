include(${CMAKE_CURRENT_LIST_DIR}/assets.cmake)
