if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/assetgen/CMakeLists.txt)
  add_subdirectory(assetgen)
endif()
