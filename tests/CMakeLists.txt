include(GoogleTest)

# No test writes the user's lap database (~/.local/share/apex/apex.sqlite): a test that records laps (apex run
# --driver lap, race, drive) without its own --database writes this scratch file (set on every test at the end).
set(APEX_TEST_DATABASE "APEX_DATABASE=${CMAKE_CURRENT_BINARY_DIR}/scratch_laps.sqlite")
# Scratch files in this build folder's own temporary folder (TMPDIR, which std::filesystem::temp_directory_path and
# mktemp follow): two build trees testing at once (worktrees, CI beside a developer) never share a fixed name.
set(APEX_TEST_TMPDIR "${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY "${APEX_TEST_TMPDIR}")

# One executable per kind; CTest labels let a person run one kind: ctest -L rig
function(apex_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE apex_assets apex_io GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE APEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT "${APEX_TEST_DATABASE};TMPDIR=${APEX_TEST_TMPDIR}"
                       DISCOVERY_TIMEOUT 30)
endfunction()

apex_test(test_tire unit test_tire.cpp)
apex_test(test_magic_formula unit test_magic_formula.cpp)
add_test(NAME TireRig.CommandLineOnTirAndToml COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tire_rig_test.sh $<TARGET_FILE:apex> ${PROJECT_SOURCE_DIR})
set_tests_properties(TireRig.CommandLineOnTirAndToml PROPERTIES LABELS unit TIMEOUT 60)
apex_test(test_quarter_car rig test_quarter_car.cpp)
apex_test(test_vehicle_statics scenario test_vehicle_statics.cpp)
apex_test(test_vehicle_dynamics scenario test_vehicle_dynamics.cpp)
apex_test(test_driveline scenario test_driveline.cpp)
apex_test(test_determinism determinism test_determinism.cpp)
apex_test(test_world determinism test_world.cpp)
apex_test(test_race scenario test_race.cpp)
apex_test(test_race_start scenario test_race_start.cpp)
apex_test(test_watchdog scenario test_watchdog.cpp)
apex_test(test_stability scenario test_stability.cpp)
apex_test(test_physics_faults scenario test_physics_faults.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/params.cmake)

# Ctrl-C during `apex run` leaves a complete telemetry CSV.
add_test(NAME Telemetry.InterruptedRunLeavesCompleteCsv COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh $<TARGET_FILE:apex>)
set_tests_properties(Telemetry.InterruptedRunLeavesCompleteCsv PROPERTIES LABELS scenario TIMEOUT 90)
# Two minutes of driving at 1 kHz on the default circuit (the one-hour soak's CI version, issue 13): no NaN and
# flat memory (apex bench soak's verdicts; the growth reads -0.0 MB when the resident set shrank a little). Its
# step-time verdict is a speed target, for the bench command alone: here other tests share the cores.
add_test(NAME Soak.TwoMinutesAt1kHz COMMAND $<TARGET_FILE:apex> bench soak --duration-s 120)
set_tests_properties(Soak.TwoMinutesAt1kHz PROPERTIES LABELS scenario TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "NaN steps: 0 \\(must be 0\\): ok.*memory growth after the first window: -?[0-9.]+ MB \\(must be <= 8\\): ok")
if(APEX_SANITIZE)
  # AddressSanitizer keeps freed memory in quarantine (256 MB by default), which reads as growth to the soak's
  # memory verdict: this test runs without it (the rest of the sanitizer checks stay on).
  set_tests_properties(Soak.TwoMinutesAt1kHz PROPERTIES ENVIRONMENT
                       "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:quarantine_size_mb=0")
endif()
# Bad command-line values, gears the car lacks, a full device and a file size limit (issue 13).
add_test(NAME Hardening.CommandLineAndFullDisk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hardening_cli_test.sh $<TARGET_FILE:apex> ${PROJECT_SOURCE_DIR})
set_tests_properties(Hardening.CommandLineAndFullDisk PROPERTIES LABELS scenario TIMEOUT 120)
apex_test(test_track track test_track.cpp)
apex_test(test_wheel_ground track test_wheel_ground.cpp)
apex_test(test_mesh_hardening track test_mesh_hardening.cpp)
# Tracks from the wild: a TORCS-style AC3D track with SGI textures written by the test (OpenImageIO).
apex_test(test_track_library track test_track_library.cpp ac3d_track_fixture.cpp)
target_link_libraries(test_track_library PRIVATE PkgConfig::OIIO)
apex_test(test_surfaces scenario test_surfaces.cpp)
# Live telemetry over UDP: OutGauge and OutSim packets decoded by a listener on 127.0.0.1 against the snapshot, the
# rate, a dead destination, the settings file and `apex run --outgauge` itself.
apex_test(test_udp_telemetry unit test_udp_telemetry.cpp)
target_link_libraries(test_udp_telemetry PRIVATE apex_net)
target_compile_definitions(test_udp_telemetry PRIVATE APEX_BINARY="$<TARGET_FILE:apex>")
add_dependencies(test_udp_telemetry apex)

# Module fences: ODE only in physics/, assimp only in assets/, no SDL/GL/OpenAL in the simulation core.
add_test(NAME Architecture.ModuleFences COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_fences.sh ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(Architecture.ModuleFences PROPERTIES LABELS unit)
# apex loads OpenImageIO (its ~260 shared libraries take ~0.4 s to load) only as the image module, on the first
# texture stb cannot read: the binary itself must not need it, or every command starts 0.4 s later.
add_test(NAME Architecture.ApexDoesNotLinkOpenImageIO
         COMMAND sh -c "! readelf -d \"$1\" | grep -i openimageio && test -f \"$2\"" sh $<TARGET_FILE:apex>
                 $<TARGET_FILE:apex_image_oiio>)
set_tests_properties(Architecture.ApexDoesNotLinkOpenImageIO PROPERTIES LABELS unit)
apex_test(test_lap scenario test_lap.cpp)
apex_test(test_lap_timer unit test_lap_timer.cpp)
# Track limits on the simulation's own wheel and body contacts (a ring of asphalt, curbs and grass; a wall), and
# the rules file.
apex_test(test_track_limits scenario test_track_limits.cpp)
# `apex run --driver lap`: one line per timed lap, `lap N: TIME s` with three decimals (issue 14's format).
add_test(NAME Lap.RunDriverLapPrintsOneLinePerLap
         COMMAND $<TARGET_FILE:apex> run --ground skidpad --driver lap --laps 2)
set_tests_properties(Lap.RunDriverLapPrintsOneLinePerLap PROPERTIES LABELS scenario TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "\nlap 1: [0-9]+\\.[0-9][0-9][0-9] s\nlap 2: [0-9]+\\.[0-9][0-9][0-9] s\n")
# `apex race`: one `P<n> NAME TOTAL BEST LAPS PENALTY` line per car in finishing order (issue 15's format, the
# penalty added by issue 16's start procedure), and the results CSV with a header and one row per car.
add_test(NAME Race.CliPrintsOneLinePerCarAndWritesTheResults
         COMMAND sh -c "d=$(mktemp -d) && \"$1\" race --opponents 2 --laps 1 --hz 60 --results \"$d/r.csv\" > \"$d/out\" &&
                        grep -Eq '^P1 corvette_c5-[1-3] [0-9]+\\.[0-9]{3} [0-9]+\\.[0-9]{3} 1 0\\.0$' \"$d/out\" &&
                        grep -Eq '^start: five red lights one a second, out at [0-9.]+ s' \"$d/out\" &&
                        grep -Eq '^P3 corvette_c5-[1-3] ' \"$d/out\" && test $(wc -l < \"$d/r.csv\") -eq 4 &&
                        head -1 \"$d/r.csv\" | grep -q '^position,name,finished,laps,total_time_s,best_lap_s,.*,penalty_s,penalties$' &&
                        rm -r \"$d\"" sh $<TARGET_FILE:apex>)
set_tests_properties(Race.CliPrintsOneLinePerCarAndWritesTheResults PROPERTIES LABELS scenario TIMEOUT 120)
add_test(NAME Race.FieldOfSeveralCarFiles
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/race_mixed_field_test.sh $<TARGET_FILE:apex> ${PROJECT_SOURCE_DIR})
set_tests_properties(Race.FieldOfSeveralCarFiles PROPERTIES LABELS scenario TIMEOUT 120)
add_test(NAME Race.ResultsKeptInTheDataFolderAndABadPathRefusedFirst
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/race_results_path_test.sh $<TARGET_FILE:apex>)
set_tests_properties(Race.ResultsKeptInTheDataFolderAndABadPathRefusedFirst PROPERTIES LABELS scenario TIMEOUT 120)
# Progress lines on a terminal only, --quiet, and Ctrl-C writing what finished (issue 17).
add_test(NAME Progress.TerminalLineQuietAndInterrupt COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/progress_test.sh $<TARGET_FILE:apex>)
set_tests_properties(Progress.TerminalLineQuietAndInterrupt PROPERTIES LABELS scenario TIMEOUT 900)
apex_test(test_force_feedback scenario test_force_feedback.cpp)
apex_test(test_keyboard input test_keyboard.cpp)
apex_test(test_maneuvers scenario test_maneuvers.cpp)
apex_test(test_weight_transfer scenario test_weight_transfer.cpp)
apex_test(test_driver_aids scenario test_driver_aids.cpp)
# Replays: record, re-simulate bit for bit, cut and damaged files, versions (io/replay_*, sim/replay).
apex_test(test_replay determinism test_replay.cpp)
# apex race --record, then apex replay --verify, --from and a cut file through the command line.
add_test(NAME Replay.RaceRecordThenVerify COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_cli_test.sh $<TARGET_FILE:apex>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Replay.RaceRecordThenVerify PROPERTIES LABELS determinism TIMEOUT 120)

# apex validate writes its table (docs/validation.md holds the latest at 250 Hz).
add_test(NAME Validate.WritesTheTable COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validate_test.sh $<TARGET_FILE:apex>)
set_tests_properties(Validate.WritesTheTable PROPERTIES LABELS scenario TIMEOUT 60)
# Issue 12's targets: every published C5 row within +-5 % at 250 Hz and +-7 % at 60 Hz (apex validate --check exits
# 1 on a miss; two of the rows calibrate the tires' grip scales, the others are predictions: docs/tires.md).
add_test(NAME Validate.C5WithinFivePercentAt250Hz
         COMMAND $<TARGET_FILE:apex> validate --check --out ""
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME Validate.C5WithinSevenPercentAt60Hz
         COMMAND $<TARGET_FILE:apex> validate --hz 60 --check --out ""
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Validate.C5WithinFivePercentAt250Hz Validate.C5WithinSevenPercentAt60Hz
                     PROPERTIES LABELS scenario TIMEOUT 120)

# apex sweep: three CG heights, load transfer linear in the height.
add_test(NAME Sweep.LoadTransferLinearInCgHeight COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh $<TARGET_FILE:apex> ${PROJECT_SOURCE_DIR})
set_tests_properties(Sweep.LoadTransferLinearInCgHeight PROPERTIES LABELS scenario TIMEOUT 60)
# apex sweep --plan, --run, --gather (docs/studies.md): the same table as a local sweep; re-runs redo only what is
# missing; timed-out cases listed. Then on a real one-node Slurm cluster the test starts and stops itself (skipped,
# exit code 77, where none can start: needs root and Debian's slurmctld, slurmd, munge).
add_test(NAME Sweep.PlanRunGatherMatchesLocalSweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_plan_test.sh $<TARGET_FILE:apex> ${PROJECT_SOURCE_DIR})
set_tests_properties(Sweep.PlanRunGatherMatchesLocalSweep PROPERTIES LABELS scenario TIMEOUT 120)
add_test(NAME Sweep.SlurmJobArrayMatchesLocalSweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm_test.sh $<TARGET_FILE:apex> ${PROJECT_SOURCE_DIR})
set_tests_properties(Sweep.SlurmJobArrayMatchesLocalSweep PROPERTIES LABELS scenario TIMEOUT 240 SKIP_RETURN_CODE 77)

# apex plot: valid PNG and SVG with the requested channels, a scenario's plots.
add_test(NAME Plot.ValidPngAndSvgWithTheChannels COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.sh $<TARGET_FILE:apex> ${PROJECT_SOURCE_DIR})
set_tests_properties(Plot.ValidPngAndSvgWithTheChannels PROPERTIES LABELS scenario TIMEOUT 60)

# apex telemetry: statistics per channel and per lap.
add_test(NAME Telemetry.SummaryPerChannelAndLap COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/telemetry_summary_test.sh $<TARGET_FILE:apex>)
set_tests_properties(Telemetry.SummaryPerChannelAndLap PROPERTIES LABELS unit TIMEOUT 30)
# apex telemetry --to X.ld: MoTeC i2 logs read back by the test's own reader; a real run converted by the CLI.
apex_test(test_motec_ld unit test_motec_ld.cpp)
target_compile_definitions(test_motec_ld PRIVATE APEX_BINARY="$<TARGET_FILE:apex>")
add_dependencies(test_motec_ld apex)
# Its bad input and failed writes through the command line: exit 2 or 1, one line, no half file.
add_test(NAME Telemetry.MotecExportErrors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/motec_export_test.sh $<TARGET_FILE:apex>)
set_tests_properties(Telemetry.MotecExportErrors PROPERTIES LABELS unit TIMEOUT 60)

# The lap database (issue 16): laps persist, a changed car is another car, an old schema migrates, a newer one is
# refused untouched, and a locked, read-only or unplaceable database costs a run one warning line, not its laps.
apex_test(test_lap_database unit test_lap_database.cpp ${PROJECT_SOURCE_DIR}/src/app/lap_recorder.cpp)
target_link_libraries(test_lap_database PRIVATE apex_store SQLite::SQLite3 CLI11::CLI11)
target_compile_definitions(test_lap_database PRIVATE APEX_BINARY="$<TARGET_FILE:apex>")
add_dependencies(test_lap_database apex)
apex_test(test_lap_database_migration unit test_lap_database_migration.cpp)
target_link_libraries(test_lap_database_migration PRIVATE apex_store SQLite::SQLite3)
# The ghost: sampled laps, their interpolation, and their keeping in the lap database (app/drive_ghost).
apex_test(test_ghost unit test_ghost.cpp ${PROJECT_SOURCE_DIR}/src/app/lap_recorder.cpp
          ${PROJECT_SOURCE_DIR}/src/app/drive_ghost.cpp)
target_link_libraries(test_ghost PRIVATE apex_store CLI11::CLI11)
# The same from the command line: two runs, the better lap listed; a changed copy of the car a second row.
add_test(NAME LapDatabase.CliBestLapAcrossRunsAndChangedCar
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lap_database_test.sh $<TARGET_FILE:apex> ${PROJECT_SOURCE_DIR})
set_tests_properties(LapDatabase.CliBestLapAcrossRunsAndChangedCar PROPERTIES LABELS unit TIMEOUT 180)
# A race's classification back from the lap database: `apex laps --session N` lists the three cars by position,
# the winner without a gap, then the session's laps; a session that is not there is --session's error (exit 2).
add_test(NAME LapDatabase.CliRaceResultsOfASession
         COMMAND sh -c "d=$(mktemp -d) && \"$1\" race --opponents 2 --laps 1 --hz 60 --results \"$d/r.csv\" --database \"$d/db\" > /dev/null &&
                        \"$1\" laps --database \"$d/db\" --session 1 > \"$d/out\" && cat \"$d/out\" &&
                        grep -Eq '^P1 +corvette_c5-[1-3] +Chevrolet Corvette C5 +1 +[0-9]+\\.[0-9]{3} +- +[0-9]+\\.[0-9]{3} ' \"$d/out\" &&
                        grep -Eq '^P3 +corvette_c5-[1-3] +Chevrolet Corvette C5 +1 +[0-9]+\\.[0-9]{3} +[0-9]+\\.[0-9]{3} ' \"$d/out\" &&
                        grep -q '^laps of session 1, oldest first:' \"$d/out\" &&
                        ! \"$1\" laps --database \"$d/db\" --session 2 > /dev/null 2> \"$d/err\" &&
                        grep -q -- '^--session: no session 2 in ' \"$d/err\" && rm -r \"$d\"" _ $<TARGET_FILE:apex>)
set_tests_properties(LapDatabase.CliRaceResultsOfASession PROPERTIES LABELS scenario TIMEOUT 120)

# Render tests: real frames under SDL's offscreen driver (EGL + llvmpipe), no display or GPU needed.
if(APEX_BUILD_APP)
  # Wheels and pedals through SDL virtual joysticks; sound through OpenAL Soft's loopback device.
  apex_test(test_input input test_input.cpp)
  target_link_libraries(test_input PRIVATE apex_input SDL2::SDL2)
  # The calibration screen in an offscreen window, driven by a virtual wheel.
  apex_test(test_calibration_window input test_calibration_window.cpp)
  target_link_libraries(test_calibration_window PRIVATE apex_ui apex_io SDL2::SDL2)
  apex_test(test_audio audio test_audio.cpp)
  target_link_libraries(test_audio PRIVATE apex_audio)
  # apex sound renders a launch into a complete WAV (RIFF header + 48 kHz stereo int16 for the whole run).
  add_test(NAME Audio.SoundVerbWritesAWav COMMAND sh -c "$<TARGET_FILE:apex> sound --launch-s 1.5 --stop-s 0.5 --out sound_test.wav && test $(stat -c %s sound_test.wav) -eq $((44 + 2 * 48000 * 4))")
  set_tests_properties(Audio.SoundVerbWritesAWav PROPERTIES LABELS audio TIMEOUT 60)

  # HUD: gauges, the rear-view mirror and the lap panel visible in a frame apex drive renders offscreen.
  add_executable(test_hud test_hud.cpp)
  target_link_libraries(test_hud PRIVATE apex_ui GTest::gtest_main PkgConfig::STB SDL2::SDL2)
  target_compile_definitions(test_hud PRIVATE APEX_BINARY="$<TARGET_FILE:apex>" APEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_hud apex)
  add_test(NAME Hud.GaugesMirrorAndLapsInTheRenderedFrame COMMAND test_hud --gtest_filter=-Hud.DriveRace*)
  set_tests_properties(Hud.GaugesMirrorAndLapsInTheRenderedFrame PROPERTIES LABELS render TIMEOUT 180)
  # The race's start lights in apex drive's frame (200 frames) and a jump start: its own entry for its own time.
  add_test(NAME Hud.DriveRaceStartLights COMMAND test_hud --gtest_filter=Hud.DriveRace*)
  set_tests_properties(Hud.DriveRaceStartLights PROPERTIES LABELS render TIMEOUT 300)
  # apex drive in a real X window (Xvfb) driven by key events (xdotool); skipped without them. Serial: it runs in
  # real time, and other tests on the same cores would slow its frames.
  add_test(NAME Drive.RealWindowKeyboardPullsAway COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/drive_xvfb.sh $<TARGET_FILE:apex>)
  set_tests_properties(Drive.RealWindowKeyboardPullsAway PROPERTIES LABELS render TIMEOUT 240 SKIP_RETURN_CODE 77
                       RUN_SERIAL TRUE)
  # apex drive --replay in a real X window: seeks, the next lap, pause, slow motion and the next car by key events.
  add_test(NAME Drive.ReplayPlaybackKeysInARealWindow COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/drive_replay_xvfb.sh $<TARGET_FILE:apex>)
  set_tests_properties(Drive.ReplayPlaybackKeysInARealWindow PROPERTIES LABELS render TIMEOUT 300 SKIP_RETURN_CODE 77
                       RUN_SERIAL TRUE)

  # The terrain's level of detail on the CPU: bounded triangles as the view distance doubles, crack-free seams.
  apex_test(test_terrain_lod render test_terrain_lod.cpp)
  target_link_libraries(test_terrain_lod PRIVATE apex_render)
  # The hill climb's terrain in real frames: drawn, splatted by slope and height, coarser far away.
  add_executable(test_terrain_render test_terrain_render.cpp)
  target_link_libraries(test_terrain_render PRIVATE apex_render apex_platform apex_assets apex_io GTest::gtest_main)
  target_compile_definitions(test_terrain_render PRIVATE APEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME Render.TerrainFrames COMMAND test_terrain_render)
  set_tests_properties(Render.TerrainFrames PROPERTIES LABELS render TIMEOUT 120
                       ENVIRONMENT "SDL_VIDEODRIVER=offscreen;LP_NUM_THREADS=2")
  add_executable(test_render test_render.cpp ac3d_track_fixture.cpp)
  target_link_libraries(test_render PRIVATE apex_render apex_platform apex_assets apex_io GTest::gtest_main
                        PkgConfig::OIIO)
  target_compile_definitions(test_render PRIVATE APEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The cameras, the sky model and the settings file: no GL.
  apex_test(test_render_units render test_render_units.cpp)
  target_link_libraries(test_render_units PRIVATE apex_render)
  # One process for all of them: the track and shaders load once (~3 s) instead of once per test.
  add_test(NAME Render.OffscreenFrames COMMAND test_render)
  set_tests_properties(Render.OffscreenFrames PROPERTIES LABELS render TIMEOUT 120
                       ENVIRONMENT "SDL_VIDEODRIVER=offscreen;LP_NUM_THREADS=2")
endif()

# Height-map terrain (issue 16): heightfield collision against the PNG, the road mesh over it, the shipped hill
# climb driven at 60 Hz, bad height maps and scales.
apex_test(test_terrain track test_terrain.cpp)
target_link_libraries(test_terrain PRIVATE PkgConfig::STB)
add_test(NAME Terrain.SidecarIsATrackAndBadOnesExitTwo
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/terrain_cli_test.sh $<TARGET_FILE:apex> ${PROJECT_SOURCE_DIR})
set_tests_properties(Terrain.SidecarIsATrackAndBadOnesExitTwo PROPERTIES LABELS track TIMEOUT 60)

# Time budgets scale under the sanitizers (the asan preset: ASan + UBSan at -O1 run the physics several times
# slower); the checks themselves do not change. The TIMEOUT values above are for the optimised build.
if(APEX_SANITIZE)
  get_property(apex_tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS apex_tests)
    get_test_property(${t} TIMEOUT seconds)
    if(seconds)
      math(EXPR seconds "${seconds} * 6")
      set_tests_properties(${t} PROPERTIES TIMEOUT ${seconds})
    endif()
  endforeach()
endif()

# Every test above that is not a discovered GoogleTest gets the scratch lap database and TMPDIR too (apex_test's get
# them there), and, as apex drive records every session into $XDG_DATA_HOME/apex/replays, a data folder in the build
# folder.
get_property(apex_all_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${apex_all_tests} APPEND PROPERTY ENVIRONMENT "${APEX_TEST_DATABASE}")
set_property(TEST ${apex_all_tests} APPEND PROPERTY ENVIRONMENT "TMPDIR=${APEX_TEST_TMPDIR}")
foreach(t IN LISTS apex_all_tests)
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg_data")
endforeach()
