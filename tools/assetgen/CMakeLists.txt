# quartet-assetgen: writes the shipped glTF scenes (assets/scenes) and the hard scenes
# (assets/hard) deterministically. Independent of the renderer library so the assets can be
# regenerated while it is in flux.
add_executable(quartet-assetgen
  main.cpp
  mesh_builder.cpp
  gltf_writer.cpp
  scene_cornell.cpp
  scene_door_ajar.cpp
  scene_caustic_glass.cpp
  scene_furnace.cpp
  scene_hard_doors.cpp
  scene_hard_lights.cpp
  scene_hard_specular.cpp
  scene_hard_geometry.cpp)
target_link_libraries(quartet-assetgen PRIVATE
  nlohmann_json::nlohmann_json glm::glm CLI11::CLI11 quartet_warnings)
