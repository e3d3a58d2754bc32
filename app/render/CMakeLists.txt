add_executable(quartet-render main.cpp)
target_link_libraries(quartet-render PRIVATE quartet_renderer quartet_warnings CLI11::CLI11)
