# The bench library: the accuracy-versus-time schedule, probes, results CSV and reports behind
# quartet-bench and its siblings (app/bench/). It sits above renderer/, which knows nothing of
# its executables; only app/bench/, tools/ and tests/bench/ link it.

# quartet_add_bench_library(NAME RENDERER): one copy over the given renderer library (the
# ASan copy of tests/bench links the instrumented renderer, tests/asan/asan_tests.cmake).
function(quartet_add_bench_library name renderer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/*.cpp)
  add_library(${name} STATIC ${ARGN} ${sources})
  # Headers are included as "bench/<file>.h".
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${renderer} PRIVATE quartet_warnings)
endfunction()

quartet_add_bench_library(quartet_bench quartet_renderer)
if(QUARTET_ASAN_TESTS)
  quartet_add_bench_library(quartet_bench_asan quartet_renderer_asan EXCLUDE_FROM_ALL)
endif()
