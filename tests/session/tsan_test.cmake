# test_session_tsan: tests/session's sources linked against the ThreadSanitizer copy of the
# renderer (renderer/CMakeLists.txt, quartet_renderer_tsan). Every test runs with
# halt_on_error=1, so any race or lock-order inversion in the session fails CTest; tsan.supp
# silences only the Embree/TBB reports explained in README.md.
file(GLOB QUARTET_SESSION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
add_executable(test_session_tsan ${QUARTET_SESSION_TEST_SOURCES})
target_link_libraries(test_session_tsan PRIVATE quartet_renderer_tsan quartet_warnings GTest::gtest_main GTest::gmock)
target_compile_definitions(test_session_tsan PRIVATE
  QUARTET_ASSETS_DIR="${QUARTET_ASSETS_DIR}" QUARTET_TEST_DATA_DIR="${QUARTET_TEST_DATA_DIR}"
  QUARTET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
set(QUARTET_TSAN_OPTIONS
    "suppressions=${CMAKE_CURRENT_LIST_DIR}/tsan.supp halt_on_error=1 second_deadlock_stack=1")
# PRE_TEST discovery: the instrumented binary first runs under CTest, never as a build step. One
# label only: PROPERTIES is a flat name/value list, so a list-valued label would shift the pairs.
gtest_discover_tests(test_session_tsan TEST_PREFIX tsan. DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS tsan ENVIRONMENT "TSAN_OPTIONS=${QUARTET_TSAN_OPTIONS}")
