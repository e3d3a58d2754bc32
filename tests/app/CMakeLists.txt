# test_app: the executables' shared command-line code (app/*.h, the settings tables of
# app/render/ and app/bench/), which needs CLI11, and the executables' --help against the tables.
add_executable(test_app setting_options_test.cpp)
target_include_directories(test_app PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(test_app PRIVATE quartet_renderer quartet_warnings CLI11::CLI11 GTest::gtest_main)
target_compile_definitions(test_app PRIVATE QUARTET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(test_app quartet quartet-render quartet-bench)
gtest_discover_tests(test_app DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)
