# apex_cargen: writes the shipped car model (models/apex_car): a sports-car body and a wheel, as glTF with the
# track generator's mesh and glTF writer. Standard library and stb_image_write only; its output is committed.
add_executable(apex_cargen
  main.cpp
  body.cpp
  wheel.cpp
  ../trackgen/mesh.cpp
  ../trackgen/gltf_writer.cpp
)
target_include_directories(apex_cargen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../trackgen)
target_link_libraries(apex_cargen PRIVATE PkgConfig::STB)
