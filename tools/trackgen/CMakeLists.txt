# apex_trackgen: writes the shipped default track (tracks/apex_park) deterministically. Standard library and
# stb_image_write only, so the generator builds anywhere the rest of apex does. Its output is committed.
add_executable(apex_trackgen
  main.cpp
  layout.cpp
  circuit.cpp
  test_area.cpp
  terrain.cpp
  mesh.cpp
  gltf_writer.cpp
  textures.cpp
  sidecar.cpp
)
target_link_libraries(apex_trackgen PRIVATE PkgConfig::STB)
