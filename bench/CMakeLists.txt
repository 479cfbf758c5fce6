add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE apex_io benchmark::benchmark)
target_include_directories(bench_step PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bench_step PRIVATE APEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
