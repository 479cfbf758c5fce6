include(GoogleTest)

# One executable per kind; CTest labels let a person run one kind: ctest -L rig
function(apex_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE apex_assets apex_io GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE APEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 30)
endfunction()

apex_test(test_tire unit test_tire.cpp)
apex_test(test_quarter_car rig test_quarter_car.cpp)
apex_test(test_vehicle_statics scenario test_vehicle_statics.cpp)
apex_test(test_vehicle_dynamics scenario test_vehicle_dynamics.cpp)
apex_test(test_driveline scenario test_driveline.cpp)
apex_test(test_determinism determinism test_determinism.cpp)
apex_test(test_watchdog scenario test_watchdog.cpp)
apex_test(test_stability scenario test_stability.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/params.cmake)

# Ctrl-C during `apex run` leaves a complete telemetry CSV.
add_test(NAME Telemetry.InterruptedRunLeavesCompleteCsv COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh $<TARGET_FILE:apex>)
set_tests_properties(Telemetry.InterruptedRunLeavesCompleteCsv PROPERTIES LABELS scenario TIMEOUT 60)
apex_test(test_track track test_track.cpp)
apex_test(test_surfaces scenario test_surfaces.cpp)

# Module fences: ODE only in physics/, assimp only in assets/, no SDL/GL/OpenAL in the simulation core.
add_test(NAME Architecture.ModuleFences COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_fences.sh ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(Architecture.ModuleFences PROPERTIES LABELS unit)
apex_test(test_lap scenario test_lap.cpp)

# Render tests: real frames under SDL's offscreen driver (EGL + llvmpipe), no display or GPU needed.
if(APEX_BUILD_APP)
  add_executable(test_render test_render.cpp)
  target_link_libraries(test_render PRIVATE apex_render apex_platform apex_assets apex_io GTest::gtest_main)
  target_compile_definitions(test_render PRIVATE APEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # One process for all of them: the track and shaders load once (~3 s) instead of once per test.
  add_test(NAME Render.OffscreenFrames COMMAND test_render)
  set_tests_properties(Render.OffscreenFrames PROPERTIES LABELS render TIMEOUT 120
                       ENVIRONMENT "SDL_VIDEODRIVER=offscreen;LP_NUM_THREADS=2")
endif()
