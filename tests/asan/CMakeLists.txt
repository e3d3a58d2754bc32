# Run-time options of the asan.* copy of the suite (see README.md and asan_tests.cmake): linked
# into every test_NAME_asan executable, so the binaries behave the same under CTest and when run
# by hand. ASAN_OPTIONS / UBSAN_OPTIONS in the environment still override them.
if(QUARTET_ASAN_TESTS)
  add_library(quartet_asan_options OBJECT sanitizer_options.cpp)
  target_link_libraries(quartet_asan_options PRIVATE quartet_warnings)
endif()
