add_executable(quartet-raybench raybench_main.cpp)
target_link_libraries(quartet-raybench PRIVATE quartet_renderer quartet_warnings embree CLI11::CLI11)
