# Simulation library: core + vehicle + track + physics + sim. Links ODE and Eigen only; ODE is included only
# under physics/ (checked by tests/check_fences.sh).
add_library(apex_sim STATIC
  core/assert.cpp
  vehicle/pacejka89.cpp
  vehicle/magic_formula.cpp
  vehicle/tire.cpp
  vehicle/engine.cpp
  vehicle/clutch.cpp
  vehicle/gearbox.cpp
  vehicle/differential.cpp
  vehicle/driveline.cpp
  vehicle/steering.cpp
  vehicle/aero.cpp
  vehicle/driver_aids.cpp
  vehicle/suspension.cpp
  track/ground.cpp
  track/ground_query.cpp
  track/triangle_grid.cpp
  track/terrain.cpp
  track/track_build.cpp
  track/centerline.cpp
  track/stage.cpp
  physics/ode_library.cpp
  physics/ode_world.cpp
  physics/ground_probe.cpp
  physics/ode_ground.cpp
  physics/wheel_ground.cpp
  physics/quarter_car_rig.cpp
  physics/bare_ode_car.cpp
  physics/ode_car_build.cpp
  sim/simulation.cpp
  sim/sim_car.cpp
  sim/world.cpp
  sim/racing_line.cpp
  sim/ai_driver.cpp
  sim/race.cpp
  sim/race_gaps.cpp
  sim/race_start.cpp
  sim/watchdog.cpp
  sim/driver_model.cpp
  sim/demo.cpp
  sim/lap.cpp
  sim/lap_timer.cpp
  sim/lap_delta.cpp
  sim/lap_session.cpp
  sim/track_limits.cpp
  sim/speed_profile.cpp
  sim/force_feedback.cpp
  sim/wheel_mapping.cpp
  sim/keyboard_driver.cpp
  sim/maneuver.cpp
  sim/maneuvers_straight.cpp
  sim/maneuvers_handling.cpp
  sim/weight_transfer.cpp
  sim/study_car.cpp
  sim/stability_metrics.cpp
  sim/stability.cpp
  sim/replay.cpp
  sim/replay_player.cpp
  sim/ghost.cpp
)
target_include_directories(apex_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(apex_sim PUBLIC Eigen3::Eigen Threads::Threads PRIVATE PkgConfig::ODE)

# Parameter files, input scripts and telemetry: adds toml++.
add_library(apex_io STATIC
  io/toml_reader.cpp
  io/car_loader.cpp
  io/tire_loader.cpp
  io/tir_reader.cpp
  io/inputs_loader.cpp
  io/telemetry_csv.cpp
  io/telemetry_hdf5.cpp
  io/motec_ld.cpp
  io/telemetry_motec.cpp
  io/surfaces_loader.cpp
  io/track_sidecar.cpp
  io/terrain_sidecar.cpp
  io/wheel_loader.cpp
  io/keyboard_loader.cpp
  io/stability_thresholds.cpp
  io/rules_loader.cpp
  io/solver_text.cpp
  io/scenario_loader.cpp
  io/racing_line_file.cpp
  io/atomic_file.cpp
  io/file_bytes.cpp
  io/replay_file.cpp
  io/replay_codec.cpp
  io/replay_recorder.cpp
)
target_include_directories(apex_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apex_io PUBLIC apex_sim tomlplusplus::tomlplusplus PRIVATE PkgConfig::HDF5 ZLIB::ZLIB)

# Live telemetry over UDP: LFS OutGauge and OutSim packets from a snapshot, non-blocking senders, its settings file
# (read through io's TOML reader). The simulation core never sees a socket (tests/check_fences.sh).
add_library(apex_net STATIC
  net/lfs_packets.cpp
  net/udp_sender.cpp
  net/live_telemetry.cpp
)
target_include_directories(apex_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apex_net PUBLIC apex_io apex_sim)

# The lap database: best laps, sessions and race results in SQLite, cars and tracks by the content hash of their
# files. Only src/store includes <sqlite3.h> (tests/check_fences.sh); it knows nothing of the simulation.
add_library(apex_store STATIC
  store/sqlite.cpp
  store/content_hash.cpp
  store/lap_database.cpp
)
target_include_directories(apex_store PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apex_store PRIVATE SQLite::SQLite3)

# Mesh import (assimp), image files (stb; OpenImageIO for SGI .rgb and the other formats stb lacks, through a
# module loaded on first use: linking OpenImageIO's ~260 libraries costs every command ~0.4 s at start) and tracks
# from mesh files; no GL.
add_library(apex_image_oiio MODULE assets/image_oiio.cpp)
target_link_libraries(apex_image_oiio PRIVATE PkgConfig::OIIO)
target_include_directories(apex_image_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(apex_assets STATIC
  assets/mesh_import.cpp
  assets/image_file.cpp
  assets/stb_decode.cpp
  assets/texture_lookup.cpp
  assets/track_loader.cpp
  assets/terrain_loader.cpp
)
target_include_directories(apex_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apex_assets PUBLIC apex_io PRIVATE assimp::assimp ${CMAKE_DL_LIBS})
# stb_image is compiled into stb_decode.cpp (the header from Debian's libstb-dev; no stbi_* from a shared library).
target_include_directories(apex_assets PRIVATE ${STB_INCLUDE_DIRS})
add_dependencies(apex_assets apex_image_oiio)  # found next to the binary or in the build tree's src/ (image_file.cpp)
# mesh_import.cpp's Assimp::aiAssertViolation (throws where the library's aborts) must be in the binary's dynamic
# symbol table to take the library's place.
target_link_options(apex_assets INTERFACE "LINKER:--export-dynamic-symbol=_ZN6Assimp17aiAssertViolationEPKcS1_i")

# The one binary. Without APEX_BUILD_APP it has only the headless verbs and links no SDL, GL or OpenAL.
add_executable(apex
  app/main.cpp
  app/cmd_run.cpp
  app/cmd_race.cpp
  app/interrupt.cpp
  app/progress.cpp
  app/cmd_tire.cpp
  app/cmd_demo.cpp
  app/cmd_bench.cpp
  app/cmd_track.cpp
  app/track_options.cpp
  app/cmd_bench_stability.cpp
  app/cmd_bench_soak.cpp
  app/paths.cpp
  app/sim_options.cpp
  app/scenario_run.cpp
  app/weight_transfer_report.cpp
  app/cmd_validate.cpp
  app/cmd_sweep.cpp
  app/process_pool.cpp
  app/sweep_case.cpp
  app/sweep_plan.cpp
  app/sweep_run.cpp
  app/sweep_table.cpp
  app/cmd_telemetry.cpp
  app/telemetry_file.cpp
  app/cmd_plot.cpp
  app/live_options.cpp
  app/lap_recorder.cpp
  app/drive_ghost.cpp
  app/cmd_laps.cpp
  app/replay_setup.cpp
  app/cmd_replay.cpp
  app/session_options.cpp
)
target_link_libraries(apex PRIVATE apex_assets apex_io apex_net apex_store CLI11::CLI11 Threads::Threads)
# The version a replay's header and the lap database's sessions record: the project's.
target_compile_definitions(apex PRIVATE APEX_VERSION="${PROJECT_VERSION}")


# The window, the renderer, wheels, sound: `apex drive`, `calibrate`, `sound` (APEX_BUILD_APP). The libraries
# above never see SDL, GL or OpenAL.
if(APEX_BUILD_APP)
  # Wheels, pedals and force feedback through SDL2's joystick and haptic APIs (no video).
  add_library(apex_input STATIC
    input/haptic.cpp
    input/sdl_wheel.cpp
    input/calibrate.cpp
    input/joystick_set.cpp
  )
  target_include_directories(apex_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(apex_input PUBLIC apex_sim PRIVATE SDL2::SDL2)

  # Car sound through OpenAL (synthesised loops; a silent device when there is no sound card).
  add_library(apex_audio STATIC
    audio/synth.cpp
    audio/car_audio.cpp
  )
  target_include_directories(apex_audio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(apex_audio PUBLIC apex_sim PRIVATE OpenAL::OpenAL)

  add_library(apex_platform STATIC platform/window.cpp)
  target_include_directories(apex_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(apex_platform PUBLIC SDL2::SDL2 GLEW::GLEW OpenGL::GL)
  target_include_directories(apex_platform PRIVATE ${STB_INCLUDE_DIRS})  # stb_image_write, compiled in window.cpp

  add_library(apex_render STATIC
    render/shader.cpp
    render/texture.cpp
    render/targets.cpp
    render/gpu_mesh.cpp
    render/settings.cpp
    render/sky.cpp
    render/camera.cpp
    render/renderer.cpp
    render/post.cpp
    render/snapshot_pose.cpp
    render/terrain_lod.cpp
    render/terrain_mesh.cpp
  )
  target_include_directories(apex_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(apex_render PUBLIC apex_io apex_sim GLEW::GLEW OpenGL::GL PRIVATE apex_assets)

  # Dear ImGui screens over the window: the HUD (gauges, mirror, telemetry overlay) and the wheel calibration.
  add_library(apex_ui STATIC
    ui/imgui_layer.cpp
    ui/hud.cpp
    ui/lap_panel.cpp
    ui/replay_bar.cpp
    ui/race_screens.cpp
    ui/calibration_screen.cpp
  )
  target_include_directories(apex_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(apex_ui PUBLIC apex_platform apex_input apex_sim imgui_backends)

  target_sources(apex PRIVATE app/cmd_drive.cpp app/drive_options.cpp app/drive_race.cpp app/drive_support.cpp
                 app/drive_playback.cpp app/cmd_calibrate.cpp app/cmd_sound.cpp)
  target_link_libraries(apex PRIVATE apex_ui apex_render apex_platform apex_input apex_audio SDL2::SDL2)
  target_compile_definitions(apex PRIVATE APEX_HAVE_DRIVE=1)
endif()
