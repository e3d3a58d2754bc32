# libFuzzer target for the glTF loader (README.md): clang only, never part of CI.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "QUARTET_FUZZ needs clang (libFuzzer): configure with "
                      "CC=clang CXX=clang++ (see tools/fuzz/README.md)")
endif()

set(QUARTET_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer -O1 -g)

# Debian's libtinygltf.so is not instrumented: compile the same header's implementation here
# (linked as an object library, its objects go into the fuzz copy of the renderer). Only the
# header's include directory is taken from TinyGLTF::TinyGLTF, never the shared library.
add_library(quartet_fuzz_tinygltf OBJECT tinygltf_implementation.cpp)
target_compile_options(quartet_fuzz_tinygltf PRIVATE ${QUARTET_FUZZ_FLAGS} -w)
target_include_directories(quartet_fuzz_tinygltf PUBLIC
                           $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(quartet_fuzz_tinygltf PUBLIC nlohmann_json::nlohmann_json PkgConfig::STB)

quartet_add_renderer_library(quartet_renderer_fuzz EXCLUDE_FROM_ALL TINYGLTF quartet_fuzz_tinygltf)
target_compile_options(quartet_renderer_fuzz PRIVATE ${QUARTET_FUZZ_FLAGS})

# Relative URIs in fuzzed inputs resolve against this folder, which holds every .bin of the seed
# corpus (a link each), so seeds with external buffers parse to the end.
set(QUARTET_FUZZ_BASE_DIR ${CMAKE_CURRENT_BINARY_DIR}/base)
file(MAKE_DIRECTORY ${QUARTET_FUZZ_BASE_DIR})
file(GLOB QUARTET_FUZZ_BINS ${PROJECT_SOURCE_DIR}/assets/scenes/*.bin ${PROJECT_SOURCE_DIR}/assets/hard/*.bin
     ${PROJECT_SOURCE_DIR}/tests/data/good/*.bin ${PROJECT_SOURCE_DIR}/tests/data/bad/*.bin)
foreach(bin ${QUARTET_FUZZ_BINS})
  get_filename_component(binName ${bin} NAME)
  file(CREATE_LINK ${bin} ${QUARTET_FUZZ_BASE_DIR}/${binName} SYMBOLIC)
endforeach()

add_executable(quartet-fuzz-gltf gltf_loader_fuzz.cpp)
target_compile_options(quartet-fuzz-gltf PRIVATE ${QUARTET_FUZZ_FLAGS})
target_compile_definitions(quartet-fuzz-gltf PRIVATE QUARTET_FUZZ_BASE_DIR="${QUARTET_FUZZ_BASE_DIR}")
target_link_libraries(quartet-fuzz-gltf PRIVATE quartet_renderer_fuzz quartet_warnings)
target_link_options(quartet-fuzz-gltf PRIVATE -fsanitize=fuzzer,address,undefined)
