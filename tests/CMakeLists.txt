# One GoogleTest executable per folder of tests/ (test_<folder>), discovered into CTest.
include(GoogleTest)
set(QUARTET_ASSETS_DIR ${PROJECT_SOURCE_DIR}/assets)
set(QUARTET_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
if(QUARTET_ASAN_TESTS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/asan/asan_tests.cmake)
endif()
file(GLOB QUARTET_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${QUARTET_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    # A folder with its own CMakeLists.txt needs its own link set (gl/: OSMesa, never with
    # glvnd or glfw, deps.md pitfall 4; gui/: Xvfb end-to-end tests of the viewer; asan/: the
    # sanitizer options). These have no ASan copy: see asan/README.md.
    if(EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
      continue()
    endif()
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      add_executable(test_${name} ${sources})
      target_link_libraries(test_${name} PRIVATE quartet_renderer quartet_warnings GTest::gtest_main GTest::gmock)
      # tests/bench tests the bench library (bench/), which sits above the renderer.
      if(name STREQUAL "bench")
        target_link_libraries(test_${name} PRIVATE quartet_bench)
      endif()
      target_compile_definitions(test_${name} PRIVATE
        QUARTET_ASSETS_DIR="${QUARTET_ASSETS_DIR}" QUARTET_TEST_DATA_DIR="${QUARTET_TEST_DATA_DIR}"
        QUARTET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
      gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
      if(QUARTET_ASAN_TESTS)
        quartet_add_asan_test(${name} ${sources})
      endif()
    endif()
  endif()
endforeach()
# Command-line tests of the executables live in tests/cli/cli_tests.cmake when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.cmake)
endif()
# tests/session again, under ThreadSanitizer (option QUARTET_TSAN_TESTS).
if(QUARTET_TSAN_TESTS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/session/tsan_test.cmake)
endif()
# Every tracked C++ file as .clang-format says (Debian 12's clang-format 14, which tools/setup.sh
# installs): a formatting drift fails the suite instead of piling up.
find_program(QUARTET_CLANG_FORMAT clang-format REQUIRED)
add_test(NAME Style.ClangFormat
         COMMAND sh -c "git ls-files '*.cpp' '*.h' | xargs ${QUARTET_CLANG_FORMAT} --dry-run --Werror"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Style.ClangFormat PROPERTIES LABELS style)
# renderer/'s folders include only folders of a lower layer (README.md's layout table).
add_test(NAME Style.FolderLayers
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/style/folder_layers.cmake)
set_tests_properties(Style.FolderLayers PROPERTIES LABELS style)
