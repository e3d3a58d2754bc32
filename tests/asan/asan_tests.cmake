# quartet_add_asan_test(NAME SOURCES...): test_NAME_asan, the folder's GoogleTest sources linked
# against the AddressSanitizer + UBSan copy of the renderer (renderer/CMakeLists.txt,
# quartet_renderer_asan, whose PUBLIC flags instrument the test code too) and against the
# default sanitizer options of sanitizer_options.cpp. Its tests run under CTest as asan.* with
# label asan; any ASan, LSan or UBSan report makes the process exit non-zero, failing the test.

# Statistical tests left out of the ASan copy (README.md): each takes 15-140 s instrumented
# (5-25x its Release time) and runs code that the smaller tests of the copy already cover.
set(QUARTET_ASAN_EXCLUDE_material "BsdfChiSquare.SamplersMatchTheirPdfs:BsdfEnergy.WhiteFurnaceAtMostOne")
# hard: the door visibility counts trace the same code every ScenesByMethods/HardStability case of
# the copy runs on those scenes.
set(QUARTET_ASAN_EXCLUDE_hard "Doors/NearlySealed.*")
# film: the film-drift sums are pure arithmetic (16 s instrumented).
set(QUARTET_ASAN_EXCLUDE_film "FilmDrift.*")
# integrator: the photon methods' statistical tests (reduction to uniform SPPM, door-ajar,
# agreement with the path tracer, the furnace); the fixed-seed hashes hold for the Release build
# they were recorded from, and their 34 renders (9 s in Release) run code every
# ScenesByMethods/HardStability case of the copy runs.
set(QUARTET_ASAN_EXCLUDE_integrator
    "Reduction.*:DoorAjar.*:Methods/AgreementTest.*:Methods/FurnacePhotonTest.*:Recorded/FixedSeedImages.*")

# Every ASan executable, to build them alone: cmake --build build --target quartet_asan_tests.
add_custom_target(quartet_asan_tests)

function(quartet_add_asan_test name)
  add_executable(test_${name}_asan ${ARGN} $<TARGET_OBJECTS:quartet_asan_options>)
  target_link_libraries(test_${name}_asan PRIVATE quartet_renderer_asan quartet_warnings GTest::gtest_main GTest::gmock)
  if(name STREQUAL "bench")
    target_link_libraries(test_${name}_asan PRIVATE quartet_bench_asan)
  endif()
  target_compile_definitions(test_${name}_asan PRIVATE
    QUARTET_ASSETS_DIR="${QUARTET_ASSETS_DIR}" QUARTET_TEST_DATA_DIR="${QUARTET_TEST_DATA_DIR}"
    QUARTET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  add_dependencies(quartet_asan_tests test_${name}_asan)
  set(filter "*")
  if(QUARTET_ASAN_EXCLUDE_${name})
    set(filter "-${QUARTET_ASAN_EXCLUDE_${name}}")
  endif()
  # PRE_TEST discovery: the instrumented binary first runs under CTest, never as a build step.
  gtest_discover_tests(test_${name}_asan TEST_PREFIX asan. DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       TEST_FILTER "${filter}" PROPERTIES LABELS asan)
endfunction()
