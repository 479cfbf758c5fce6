# apex_terraingen: writes the shipped example terrain (tracks/hill_climb: a 16-bit height map, the road mesh on it
# and the sidecar) deterministically. Its output is committed.
find_package(PNG REQUIRED)  # 16-bit grey PNG (stb_image_write writes 8 bits only)
add_executable(apex_terraingen main.cpp hill.cpp road.cpp png16.cpp)
target_link_libraries(apex_terraingen PRIVATE trackgen_mesh PNG::PNG)
