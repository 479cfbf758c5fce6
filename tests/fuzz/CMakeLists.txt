# libFuzzer targets, one per loader (fuzz_target.cpp): cmake --preset fuzz && cmake --build --preset fuzz;
# scripts/fuzz.sh seeds and runs them.
set(APEX_FUZZ_TARGETS car tire tir inputs scenario surfaces keyboard wheel sidecar telemetry mesh udp rules replay
    heightmap)
add_custom_target(fuzz_all)
foreach(t ${APEX_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_target.cpp ${PROJECT_SOURCE_DIR}/src/app/telemetry_file.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE APEX_FUZZ_TARGET="${t}" APEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${t} PRIVATE apex_assets apex_io apex_net)
  add_dependencies(fuzz_all fuzz_${t})
endforeach()
