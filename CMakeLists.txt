cmake_minimum_required(VERSION 3.25)
project(Quartet VERSION 0.1 LANGUAGES CXX C)

# Release by default: Quartet is a renderer, a Debug build is 10x slower and misleads benchmarks.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUARTET_WERROR "Treat warnings as errors (CI builds)" OFF)
option(QUARTET_TESTS "Build the GoogleTest suite" ON)
option(QUARTET_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
# A ThreadSanitizer copy of the renderer library and of test_session, registered with CTest, so
# the session's threaded tests check for races and deadlocks in every build. ASan and TSan cannot
# share a process, so QUARTET_SANITIZE turns it off.
option(QUARTET_TSAN_TESTS "Build and run test_session under ThreadSanitizer" ON)
# An AddressSanitizer + UBSan copy of every GoogleTest executable of tests/ (test_NAME_asan),
# registered with CTest as asan.* (label asan): memory errors and undefined behaviour in the
# renderer fail the suite in every build. Off with QUARTET_SANITIZE, which instruments all.
option(QUARTET_ASAN_TESTS "Build and run an ASan + UBSan copy of the test suite" ON)
# A libFuzzer target for the glTF loader, tools/fuzz/ (clang only; never in CI).
option(QUARTET_FUZZ "Build the libFuzzer target quartet-fuzz-gltf (needs clang)" OFF)
if(QUARTET_SANITIZE OR NOT QUARTET_TESTS)
  set(QUARTET_TSAN_TESTS OFF)
  set(QUARTET_ASAN_TESTS OFF)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_library(quartet_warnings INTERFACE)
target_compile_options(quartet_warnings INTERFACE -Wall -Wextra $<$<BOOL:${QUARTET_WERROR}>:-Werror>)
if(QUARTET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyexr REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)

include(tools/summary.cmake)

add_subdirectory(renderer)
add_subdirectory(bench)
add_subdirectory(tools)
add_subdirectory(app)
if(QUARTET_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

quartet_print_summary()
