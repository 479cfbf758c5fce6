add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE apex_io benchmark::benchmark)
target_include_directories(bench_step PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bench_step PRIVATE APEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Big track meshes for the load benchmark (bench/track_load.sh).
add_executable(make_grid_mesh make_grid_mesh.cpp)

add_executable(bench_track bench_track.cpp)
target_link_libraries(bench_track PRIVATE apex_io benchmark::benchmark)
target_include_directories(bench_track PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bench_track PRIVATE APEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
