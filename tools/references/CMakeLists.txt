# quartet-reference: renders a scene's reference image as the mean of two independent halves and
# records how much error is left (assets/references/README.md).
add_executable(quartet-reference reference_main.cpp)
target_include_directories(quartet-reference PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(quartet-reference PRIVATE quartet_renderer quartet_warnings CLI11::CLI11)
