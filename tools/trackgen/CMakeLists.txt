# apex_trackgen: writes the shipped default track (tracks/apex_park) deterministically. Standard library and
# stb_image_write only, so the generator builds anywhere the rest of apex does. Its output is committed.
# The meshes, the glTF writer and the command line are shared with tools/terraingen.
add_library(trackgen_mesh STATIC mesh.cpp gltf_writer.cpp tool_main.cpp)
target_include_directories(trackgen_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(apex_trackgen
  main.cpp
  layout.cpp
  circuit.cpp
  test_area.cpp
  terrain.cpp
  textures.cpp
  sidecar.cpp
)
target_link_libraries(apex_trackgen PRIVATE trackgen_mesh PkgConfig::STB)
