// apex drive: the driving window. Fixed-step simulation with an accumulator; rendering interpolates between
// the last two snapshots, so render rate and physics rate are independent. --offscreen renders N frames with
// SDL's offscreen driver (EGL) at a fixed 60 Hz frame clock and writes PNGs: how tests and benchmarks see it.
#include <CLI/CLI.hpp>
#include <SDL.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "app/drive_ghost.h"
#include "app/drive_options.h"
#include "app/drive_playback.h"
#include "app/drive_race.h"
#include "app/drive_support.h"
#include "app/lap_recorder.h"
#include "app/live_options.h"
#include "app/paths.h"
#include "app/replay_setup.h"
#include "app/session_options.h"
#include "app/sim_options.h"
#include "app/track_options.h"
#include "assets/mesh_import.h"
#include "core/error.h"
#include "core/units.h"
#include "audio/car_audio.h"
#include "input/haptic.h"
#include "input/joystick_set.h"
#include "input/sdl_wheel.h"
#include "io/atomic_file.h"
#include "io/car_loader.h"
#include "io/keyboard_loader.h"
#include "io/wheel_loader.h"
#include "sim/force_feedback.h"
#include "sim/keyboard_driver.h"
#include "sim/lap_session.h"
#include "sim/race.h"
#include "io/racing_line_file.h"
#include "io/replay_codec.h"
#include "platform/window.h"
#include "render/renderer.h"
#include "render/snapshot_pose.h"
#include "sim/watchdog.h"
#include "ui/calibration_screen.h"
#include "ui/hud.h"
#include "ui/imgui_layer.h"

namespace apex {
namespace {

int drive(const DriveOptions& o) {
  if (!o.offscreen && !display_available()) {
    std::fprintf(stderr,
                 "apex drive: no display (DISPLAY and WAYLAND_DISPLAY are unset), so no window can open.\n"
                 "  Render without one: apex drive --offscreen --frames 60 --screenshot shots/\n");
    return 2;
  }
  if (o.offscreen && o.frames <= 0)
    throw InputError(Error{"", 0, "--frames", "--offscreen needs --frames N (N > 0)"});
  if (!o.opponent_cars.empty() && o.opponents == 0)
    throw InputError(Error{"", 0, "--opponent-car", "needs --opponents N (the cars it gives race you)"});
  // Everything that can fail on input is loaded before the window opens.
  // --replay: the recorded session's track and cars, stepped with its inputs (app/drive_playback), nothing recorded.
  std::unique_ptr<DrivePlayback> playback;
  if (!o.replay.empty()) playback = std::make_unique<DrivePlayback>(o.replay, o.replay_car, o.playback);
  const CarParams car = load_car(playback ? playback->car_file() : o.sim.car.empty() ? default_car_path() : o.sim.car);
  const std::unique_ptr<LiveTelemetry> live = o.live.open(car, "apex drive");
  TrackOptions topt = playback ? playback->track_options() : o.track;
  if (topt.file.empty()) topt.file = default_track_path();
  LoadedTrack track = topt.load(true);
  const std::string model_dir = data_path("models/apex_car");
  const MeshData body = import_mesh(model_dir + "/apex_car.gltf");
  const MeshData wheel = import_mesh(model_dir + "/wheel.gltf");
  RenderSettings rs = o.slow ? RenderSettings::slow_machine() : RenderSettings{};
  const std::string settings_file = o.settings.empty() ? data_path("params/render/default.toml") : o.settings;
  if (!o.settings.empty() || std::filesystem::exists(settings_file)) rs = load_render_settings(settings_file, rs);
  if (o.slow) apply_slow_quality(rs);  // --slow wins over the file's quality keys
  if (o.time_of_day >= 0) rs.time_of_day = static_cast<float>(o.time_of_day);
  if (o.day_speed > -1000) rs.day_speed = static_cast<float>(o.day_speed);
  if (o.no_vsync) rs.vsync = false;
  if (!o.mirror) rs.mirror = false;
  if (!o.screenshot_dir.empty())
    if (const std::string why = make_folder(o.screenshot_dir); !why.empty())
      throw InputError(Error{"", 0, "--screenshot", o.screenshot_dir + ": cannot make the folder: " + why});

  // The ground's arrays once, shared by the simulation and its physics (its name stays for the title). Alone, a
  // Simulation; with --opponents, a Race: the AI field on the grid, the driver at the back (checked before the
  // window opens: a race needs a closed centreline).
  const std::string track_name = track.track.ground.name;
  const bool time_trial = !playback && o.opponents == 0 && o.session.type(SessionType::kPractice) == SessionType::kTimeTrial;
  if (time_trial && topt.spawn.empty() && topt.area.empty() && time_trial_spawn(track.track))
    std::printf("apex drive: time trial: out lap from 20 m past the line; laps timed from the first crossing\n");
  auto ground = std::make_shared<const GroundMesh>(std::move(track.track.ground));
  std::unique_ptr<Simulation> solo;
  std::unique_ptr<Race> race;
  CarId me_id = 0;
  if (playback) {
    playback->start(ground, std::move(track.index), track.track);  // at --from / --lap
    me_id = playback->followed();
  } else if (o.opponents > 0) {
    std::vector<FieldCar> others;
    for (const std::string& f : o.opponent_cars) others.push_back({load_car(f), std::filesystem::path(f).stem().string()});
    race = make_drive_race(car, others, o.opponents, o.laps, o.session, topt.file, track, ground, o.sim.settings());
    me_id = o.opponents;
  } else {
    solo = std::make_unique<Simulation>(car, ground, o.sim.settings(), std::move(track.index));
  }
  World& world = playback ? playback->world() : race ? race->world() : solo->world();
  SimCar& me = world.car(me_id);
  if (o.speed_kmh != 0 && !playback) me.set_initial_speed(units::kmh_to_m_per_s(o.speed_kmh), 3);
  // Lap timing at the track's start/finish gate (the sidecar's or across the extracted centreline) with the
  // session's track limits: on the HUD and one `lap N: TIME s` line per lap on stdout. A race times every car itself.
  std::optional<LapSession> lap_session;
  if (!race && !playback && track.track.has_start_finish) {
    lap_session.emplace(track.track.start_finish, track.track.sectors, o.session.load(SessionType::kPractice),
                        ground->path, track.track.finish);  // point to point: runs from the start to the finish
    if (time_trial) lap_session->start_flying(me.snapshot());  // hot laps: the out lap is not timed
    else lap_session->start(me.snapshot());
  }
  const LapSession* session = race ? &race->session(me_id) : lap_session ? &*lap_session : nullptr;
  const LapTimer* timer = session ? &session->timer() : nullptr;
  // The driver's laps into the lap database, each as it completes (opened before the window, so a warning about
  // it is seen). A write waits at most a quarter second for another apex's lock: a frame must not stall longer.
  std::unique_ptr<LapRecorder> laps_db;
  int laps_car = -1;
  if (timer && !playback) {  // a replay played back is not a session of laps
    const char* kind = race ? "race" : session_type_name(o.session.type(SessionType::kPractice));
    laps_db = std::make_unique<LapRecorder>(o.database, session_record(kind, o.sim), TrackSource{topt.file, track_name},
                                             250);
    laps_car = laps_db->car(car);
  }
  // A race's classification names each car's own file: the handle of car id k's.
  std::vector<int> laps_car_of;
  if (race && laps_db)
    for (CarId k = 0; k < world.car_count(); ++k) laps_car_of.push_back(laps_db->car(world.car(k).params()));
  // The best lap on this car and track as a ghost, in practice and time trial (app/drive_ghost.h).
  std::unique_ptr<DriveGhost> ghost;
  if (lap_session && o.session.type(SessionType::kPractice) != SessionType::kRace) {
    ghost = std::make_unique<DriveGhost>(laps_db.get(), laps_car);
    if (ghost->has_ghost()) std::printf("apex drive: %s\n", ghost->label().c_str());
  }
  // Beside the road at its height, or above the ground there (a hillside): never inside the terrain.
  TracksideCameras trackside(trackside_line(track.track, *ground), 120.0f, 14.0f, 5.0f, [&](float x, float y, float z) {
    const auto hit = world.ground_index().below(x, y, z);
    return hit ? static_cast<float>(hit->z) : std::nanf("");
  });
  CameraRig rig;
  rig.set_trackside(&trackside);
  rig.set_mode(camera_mode(o.camera));

  WindowOptions wo;
  wo.width = o.width, wo.height = o.height, wo.offscreen = o.offscreen, wo.vsync = rs.vsync;
  wo.fullscreen = o.fullscreen, wo.title = "apex: " + car.name + " at " + track_name;
  Window window(wo);
  const std::string gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (software_renderer(gl_renderer) && !o.slow && o.settings.empty()) {
    // Full quality on a CPU rasteriser is seconds a frame (anisotropic filtering above all): not drivable.
    apply_slow_quality(rs);
    std::printf("apex drive: %s is a software renderer: using the slow preset (--settings FILE keeps a file's "
                "quality)\n", gl_renderer.c_str());
  }
  Renderer renderer(rs, data_path("shaders"), track.mesh, body, wheel, car_model_placement(car));
  // Each car's model on its own chassis and wheels (an opponent of another car file sits differently).
  std::vector<CarModelPlacement> placement_of;
  for (CarId k = 0; k < world.car_count(); ++k) placement_of.push_back(car_model_placement(world.car(k).params()));
  if (ground->terrain) renderer.set_terrain(*ground->terrain);

  ImGuiLayer ui(window);

  // Keyboard (params/input/keyboard.toml), a wheel set if one is plugged in (params/input/wheel.toml), force
  // feedback to it, and the car's sound (silent with a warning when there is no audio device).
  const KeyBindings bindings = load_key_bindings(o.keys.empty() ? data_path("params/input/keyboard.toml") : o.keys);
  const auto keycodes = resolve_keys(bindings);
  KeyboardSteering ksteer = bindings.steering;
  ksteer.lock = car.steering.max_steer * car.steering.steering_ratio;  // the car's own rim lock
  KeyboardDriver keys(ksteer);
  bool held[kNumKeyActions] = {};
  const auto is = [&](int a, SDL_Keycode k) {
    return std::find(keycodes[a].begin(), keycodes[a].end(), k) != keycodes[a].end();
  };
  SDL_InitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_HAPTIC);
  const std::string wheel_file = o.wheel.empty() ? data_path("params/input/wheel.toml") : o.wheel;
  WheelMapping wheel_map = load_wheel_mapping(wheel_file);
  auto wheelset = std::make_unique<SdlWheel>(wheel_map);
  const bool wheel_given = !o.wheel.empty();
  WheelMapState wheel_state;
  FfbState ffb_state;
  auto ffb_out = std::make_unique<FfbOutput>(wheelset->haptic(), wheel_map.ffb.max_torque);
  bool want_calibrate = false;
  std::string calibration_message;
  double ffb_torque = 0.0, last_rim = 0.0, step_us = 0.0;
  bool hud = o.hud, telemetry = o.telemetry;
  std::unique_ptr<AudioDevice> audio_dev = AudioDevice::open_default();
  if (audio_dev->silent()) std::fprintf(stderr, "apex drive: %s\n", audio_dev->warning().c_str());
  CarAudio audio(*audio_dev, CarAudioSettings{}, car);
  SimSnapshot prev = me.snapshot(), cur = me.snapshot();
  std::array<float, 4> spin{};
  // The other cars' last two snapshots and wheel angles, for their interpolated poses.
  std::vector<SimSnapshot> prev_o, cur_o;
  for (CarId k = 0; k < world.car_count(); ++k) prev_o.push_back(world.car(k).snapshot());
  cur_o = prev_o;
  std::vector<std::array<float, 4>> spin_o(prev_o.size());
  const double dt = world.dt();
  double acc = 0, time_of_day = rs.time_of_day;
  bool running = true, paused = false, want_shot = false, info = true, mouse_look = false;
  int frame = 0, shots = 0, rc = 0;
  CameraControls cc;
  DriveRaceScreens race_screens;  // lights, JUMP START, the flag, the results
  RaceGaps race_gaps;             // the HUD's gaps to the cars ahead and behind, timed at distance marks
  auto last = std::chrono::steady_clock::now();
  double frame_ms_avg = 0, bench_total_ms = 0;
  std::vector<double> bench_ms;
  // After a step: the last two snapshots of every car, for the interpolated poses; after a seek, both the same.
  const auto shift_snapshots = [&](bool jump) {
    prev = jump ? world.car(me_id).snapshot() : cur, cur = world.car(me_id).snapshot();
    for (size_t k = 0; k < cur_o.size(); ++k) {
      const SimSnapshot now = world.car(static_cast<CarId>(k)).snapshot();
      prev_o[k] = jump ? now : cur_o[k], cur_o[k] = now;
    }
  };
  // The driver's reset (key, pause menu, or the watchdog): back where the car last stood on its four wheels. The
  // restart (key, pause menu; not in a race): back where the drive began, at rest, the run or lap under way
  // abandoned: the next run of a point-to-point road.
  const SpawnPose start_pose{cur.chassis.position, cur.yaw};
  // Standing at the start the car is held on its parking brake until the driver opens the throttle, as a driver
  // holds a car on the brake: on a slope (the hill climb's start) it would otherwise roll off by itself, over the
  // start line that starts the clock, or creep off a race's grid into a jump start.
  bool on_hold = !playback;
  const auto reset_me = [&](bool to_start = false) {
    if (playback) return;  // a replay's resets are in it
    on_hold = on_hold || to_start;
    me.reset(to_start ? start_pose : me.last_valid_pose());
    prev = cur = me.snapshot();
    if (lap_session) to_start ? lap_session->restart(cur) : lap_session->relocate(cur);
    if (race) race->relocated(me_id);
    acc = 0;
    renderer.reset_history();
  };
  const auto restart_me = [&] {
    if (playback || race) return;  // a race has no restarts
    std::printf("apex drive: back to the start (from %.0f m away, at %.0f km/h)\n",
                (cur.chassis.position - start_pose.position).head<2>().norm(), units::m_per_s_to_kmh(cur.speed));
    reset_me(true);
    rig.snap({cur.chassis.position.cast<float>(), cur.chassis.orientation.cast<float>(), {0, 0, 0}});
  };
  // Every drive is recorded (docs/racing.md, "Replays"): into the data directory unless --record or --no-record;
  // opened once the window is up, so a drive that cannot start leaves no file.
  std::unique_ptr<ReplayRecorder> recording;
  if (!o.no_record && !playback)
    recording = open_drive_recorder(o.record, o.sim, topt, car, world, race.get(), race ? o.laps : 0);
  while (running) {
    const auto now = std::chrono::steady_clock::now();
    double frame_dt = o.offscreen ? 1.0 / 60.0 : std::chrono::duration<double>(now - last).count();
    last = now;
    frame_dt = std::min(frame_dt, 0.25);  // after a stall, slow down rather than spiral
    cc = CameraControls{};
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      ui.process(e);
      wheelset->handle_event(&e);
      if (e.type == SDL_QUIT) running = false;
      if (e.type == SDL_MOUSEMOTION && mouse_look) {
        cc.yaw_delta += 0.003f * e.motion.xrel;
        cc.pitch_delta += 0.003f * e.motion.yrel;
      }
      if (e.type != SDL_KEYDOWN && e.type != SDL_KEYUP) continue;
      const bool down = e.type == SDL_KEYDOWN;
      const SDL_Keycode k = e.key.keysym.sym;
      for (int a = 0; a < kNumKeyActions; ++a)
        if (is(a, k)) held[a] = down;
      if (!down || e.key.repeat) continue;
      if (is(kActPause, k)) paused = !paused;
      if (playback && playback->key([&](int a) { return is(a, k); })) {  // a seek, or another car followed
        me_id = playback->followed();
        shift_snapshots(true);
        rig.snap({cur.chassis.position.cast<float>(), cur.chassis.orientation.cast<float>(), {0, 0, 0}});
        renderer.reset_history();
      }
      if (k == SDLK_F11) window.toggle_fullscreen();
      if (k == SDLK_F12) want_shot = true;
      if (k == SDLK_F3) info = !info;
      if (k == SDLK_F1) telemetry = !telemetry;
      if (k == SDLK_F2) hud = !hud;
      if (is(kActCameraCycle, k)) rig.cycle(), renderer.reset_history();
      if (is(kActReset, k) && rig.mode() != CameraRig::Mode::kFree) reset_me();
      if (is(kActRestart, k)) restart_me();
      if (is(kActMouseLook, k)) {
        mouse_look = !mouse_look;
        if (mouse_look && rig.mode() != CameraRig::Mode::kFree) rig.set_mode(CameraRig::Mode::kFree);
        SDL_SetRelativeMouseMode(mouse_look ? SDL_TRUE : SDL_FALSE);
      }
      if (k == SDLK_t) time_of_day = std::fmod(time_of_day + ((e.key.keysym.mod & KMOD_SHIFT) ? 23.0 : 1.0), 24.0);
      if (k == SDLK_p) renderer.settings().day_speed = renderer.settings().day_speed == 0.0f ? 0.2f : 0.0f;
      if (k == SDLK_RIGHTBRACKET) renderer.settings().exposure *= 1.25f;
      if (k == SDLK_LEFTBRACKET) renderer.settings().exposure /= 1.25f;
      if (k == SDLK_v) window.set_vsync(renderer.settings().vsync = !renderer.settings().vsync);
      for (const Toggle& t : kToggles)
        if (k == t.key) {
          bool& f = renderer.settings().*(t.flag);
          f = !f;
          std::printf("apex drive: %s %s\n", t.name, f ? "on" : "off");
        }
    }
    if (wheelset->connected(wheel_map.steering.device) && !paused) {
      const WheelCommands wc = wheel_commands(wheel_map, wheelset->read(), wheel_state);
      if (wc.reset) reset_me();
      if (wc.restart) restart_me();
    }
    if (rig.mode() == CameraRig::Mode::kFree) {
      const Uint8* st = SDL_GetKeyboardState(nullptr);
      cc.forward = static_cast<float>(st[SDL_SCANCODE_W] - st[SDL_SCANCODE_S]);
      cc.right = static_cast<float>(st[SDL_SCANCODE_D] - st[SDL_SCANCODE_A]);
      cc.up = static_cast<float>(st[SDL_SCANCODE_R] - st[SDL_SCANCODE_F]);
      cc.fast = st[SDL_SCANCODE_LSHIFT];
    }

    float alpha = 1.0f;
    if (!paused) {
      if (playback) playback->advance(frame_dt, [&] { shift_snapshots(false); });
      else acc += frame_dt;
      while (acc >= dt) {
        DriverInputs in = keys.update(held, cur.speed, dt);
        if (wheelset->connected(wheel_map.steering.device)) {
          // A wheel set drives steering and pedals; the keyboard keeps the gearbox mode and the other keys.
          const DriverInputs w = map_wheel(wheel_map, wheelset->read(), wheel_state, keys.automatic());
          in.steering_wheel_angle = w.steering_wheel_angle;
          in.throttle = w.throttle, in.brake = w.brake, in.clutch = w.clutch;
          in.handbrake = std::max(in.handbrake, w.handbrake);
          in.shift_up = in.shift_up || w.shift_up;
          in.shift_down = in.shift_down || w.shift_down;
          if (w.gear != kGearKeep) in.gear = w.gear, in.automatic = false;
        }
        if (o.offscreen || o.throttle > 0) {
          in.throttle = std::max(in.throttle, o.throttle);
          in.steer_angle += units::deg_to_rad(o.steer_deg);
        }
        if (on_hold && in.throttle > 0.0) on_hold = false;
        if (on_hold) in.handbrake = 1.0;
        engage_first_from_neutral(in, cur.gear);
        const auto s0 = std::chrono::steady_clock::now();
        const size_t laps_before = timer ? timer->laps().size() : 0;
        int64_t lap_id = 0;
        uint32_t status = kStepOk;
        if (race) {
          race->set_inputs(me_id, in);
          race->step();
          status = me.snapshot().status;
        } else {
          status = solo->step(in);
        }
        step_us = 0.98 * step_us + 0.02 * std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - s0).count();
        shift_snapshots(false);
        if (live) live->on_step(cur);
        acc -= dt;
        if (lap_session) lap_session->update(cur);
        if (timer && timer->laps().size() > laps_before) {
          std::fputs(lap_line(timer->laps().back(), timer->point_to_point()).c_str(), stdout);
          std::fflush(stdout);
          if (laps_db) lap_id = laps_db->lap(laps_car, race ? race->entry(me_id).name : "you", timer->laps().back());
        }
        if (ghost && ghost->after_step(prev, cur, *timer, lap_id)) std::printf("apex drive: %s\n", ghost->label().c_str());
        if (status != kStepOk) {  // the car left the world: put it back where it last was sound
          std::fprintf(stderr, "apex drive: %s; car reset\n", describe_status(status, cur).c_str());
          reset_me();
        }
        if (recording) recording->after_step();  // after the reset too: the replay saves the car put back
      }
      // Force feedback once per frame from the latest tire forces.
      const double rim = cur.inputs.steering_wheel_angle;
      FfbInput fi{cur.steering_wheel_torque, rim, frame_dt > 0 ? (rim - last_rim) / frame_dt : 0.0, cur.speed};
      last_rim = rim;
      ffb_torque = ffb_output(wheel_map.ffb, ffb_state, fi, frame_dt);
      ffb_out->send(ffb_torque);
      alpha = static_cast<float>(playback ? playback->player().alpha() : acc / dt);
      const float spin_dt = static_cast<float>(frame_dt * (playback ? playback->motion_scale() : 1.0));  // slow motion
      advance_spin(spin, prev, cur, alpha, spin_dt);
      for (size_t k = 0; k < cur_o.size(); ++k) advance_spin(spin_o[k], prev_o[k], cur_o[k], alpha, spin_dt);
      time_of_day = std::fmod(time_of_day + renderer.settings().day_speed * frame_dt + 24.0, 24.0);
    }
    FrameView view;
    view.car = interpolate_pose(prev, cur, alpha, spin);
    for (size_t k = 0; k < cur_o.size(); ++k)
      if (static_cast<CarId>(k) != me_id) {
        view.others.push_back(interpolate_pose(prev_o[k], cur_o[k], alpha, spin_o[k]));
        if (k < placement_of.size()) view.others.back().placement = placement_of[k];
      }
    if (ghost)
      if (const auto g = ghost->at(prev.time + alpha * (cur.time - prev.time))) view.ghost = ghost_pose(*g);
    view.time_of_day = static_cast<float>(time_of_day);
    view.mirror = hud;  // the mirror is part of the HUD (F2), and drawn only when settings().mirror is on (M)
    CameraSubject subject{view.car.position, view.car.orientation,
                          (prev.chassis.velocity + alpha * (cur.chassis.velocity - prev.chassis.velocity)).cast<float>()};
    if (playback) subject.velocity *= static_cast<float>(playback->motion_scale());  // paused, slow motion
    view.camera = rig.update(paused ? 0.0f : static_cast<float>(frame_dt), subject, cc);
    if (rig.mode() != CameraRig::Mode::kTrackside || trackside.empty())  // a trackside camera zooms
      view.camera.fov_deg = renderer.settings().fov_deg;
    {
      const Vec3 ear = view.camera.eye.cast<double>();
      const Vec3 fwd = (view.camera.target - view.camera.eye).cast<double>().normalized();
      audio.update(cur, held[kActHorn] || (wheel_map.horn.mapped() && wheelset->read().button(wheel_map.horn.device, wheel_map.horn.button)),
                   ear, fwd.allFinite() ? fwd : Vec3::UnitX());
    }
    for (const std::string& msg : wheelset->take_messages())
      if (wheel_given || msg.rfind("no device", 0) != 0) std::printf("apex drive: wheel %s\n", msg.c_str());
    const auto r0 = std::chrono::steady_clock::now();
    renderer.render(view, window.width(), window.height());
    if (o.bench) glFinish();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - r0).count();
    frame_ms_avg = frame ? 0.9 * frame_ms_avg + 0.1 * ms : ms;
    if (frame >= 10) bench_total_ms += ms, bench_ms.push_back(ms);  // the first frames warm the driver

    const bool last_frame = o.frames > 0 && frame + 1 >= o.frames;  // in a window too: a timed look
    ui.begin_frame();
    if (info && !o.offscreen) {
      ImGui::SetNextWindowPos(ImVec2(8, static_cast<float>(window.height()) - 8), ImGuiCond_Always, ImVec2(0, 1));
      ImGui::Begin("info", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                        ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoInputs);
      ImGui::Text("%5.1f km/h  gear %d%s  %4.0f rpm  | %s camera | %02d:%02d | %.1f ms", units::m_per_s_to_kmh(cur.speed),
                  cur.gear, keys.automatic() ? " auto" : " manual", units::rad_per_s_to_rpm(cur.engine_speed), rig.mode_name(),
                  static_cast<int>(time_of_day), static_cast<int>(std::fmod(time_of_day, 1.0) * 60), frame_ms_avg);
      if (wheelset->connected(wheel_map.steering.device)) {
        ImGui::Text("wheel: FFB %+5.2f N m (clipping %.1f %%)%s", ffb_torque, 100.0 * ffb_state.clipping_fraction(),
                    ffb_out->message().empty() ? "" : ("  " + ffb_out->message()).c_str());
      }
      ImGui::End();
    }
    HudInfo hi;
    hi.mph = o.mph;
    hi.ffb_torque = ffb_torque;
    hi.ffb_clipping = ffb_state.clipping_fraction();
    hi.physics_hz = 1.0 / dt;
    hi.step_us = step_us;
    if (session) fill_lap_info(*session, cur.time, hi);
    if (race) race_hud(*race, me_id, o.laps, race_gaps, hi);
    if (hud && renderer.settings().mirror)
      draw_mirror(renderer.mirror_texture(), renderer.settings().mirror_width, static_cast<float>(window.width()),
                  static_cast<float>(window.height()));
    if (hud) draw_gauges(cur, car, hi, static_cast<float>(window.width()), static_cast<float>(window.height()));
    if (hud) draw_lap_times(hi, static_cast<float>(window.width()), static_cast<float>(window.height()));
    if (telemetry) draw_telemetry_overlay(cur, car, hi);
    if (playback) playback->draw_bar(rig.mode_name(), static_cast<float>(window.width()), static_cast<float>(window.height()));
    if (race && race_screens.frame(*race, me_id, static_cast<float>(window.width()), static_cast<float>(window.height()),
                                   laps_db.get(), laps_car_of))
      running = false;  // Quit on the results screen
    if (paused) {
      ImGuiIO& io = ImGui::GetIO();
      ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
      ImGui::Begin("Paused", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize);
      if (ImGui::Button("Resume", ImVec2(200, 0))) paused = false;
      if (ImGui::Button("Reset car", ImVec2(200, 0))) {
        reset_me();
        rig.snap({cur.chassis.position.cast<float>(), cur.chassis.orientation.cast<float>(), {0, 0, 0}});
        paused = false;
      }
      if (!race && ImGui::Button("Back to the start", ImVec2(200, 0))) restart_me(), paused = false;
      if (wheelset->connected(wheel_map.steering.device)) {
        if (ImGui::Button("Calibrate wheel", ImVec2(200, 0))) want_calibrate = true;
      } else {
        ImGui::TextDisabled("no wheel connected to calibrate");
      }
      if (ImGui::Button("Quit", ImVec2(200, 0))) running = false;
      if (!calibration_message.empty()) ImGui::TextWrapped("%s", calibration_message.c_str());
      ImGui::TextDisabled("Esc resumes");
      ImGui::End();
    }
    ui.end_frame();
    if (want_shot || (!o.screenshot_dir.empty() && (last_frame || (o.every > 0 && frame % o.every == 0)))) {
      const std::string dir = o.screenshot_dir.empty() ? "screenshots" : o.screenshot_dir;
      make_folder(dir);  // a failure shows as save_png's error below: a screenshot never stops the drive
      const std::string path = o.offscreen ? dir + "/frame_" + std::to_string(frame) + ".png" : timestamp_name(dir, shots++);
      std::string err;
      if (window.save_png(path, err)) std::printf("apex drive: wrote %s\n", path.c_str());
      else std::fprintf(stderr, "apex drive: %s\n", err.c_str());
      want_shot = false;
    }
    window.swap();
    ++frame;
    if (want_calibrate) {
      // The calibration screen takes over the window (the simulation stays paused); the new mapping is written to
      // the wheel file and used at once.
      want_calibrate = false;
      ffb_out->send(0.0);  // no force while the driver turns the wheel to its locks
      JoystickSet joysticks;  // every one attached: the wheel, separate pedals, a shifter
      const auto read_axes = [&] { return joysticks.read_axes(); };
      WindowPrompter prompter(window, ui, read_axes, joysticks.devices());
      try {
        const WheelMapping m = calibrate_wheel(prompter, read_axes, joysticks.devices(), wheel_map);
        save_wheel_mapping(m, wheel_file);
        wheel_map = m;
        ffb_out.reset();
        wheelset = std::make_unique<SdlWheel>(wheel_map);
        ffb_out = std::make_unique<FfbOutput>(wheelset->haptic(), wheel_map.ffb.max_torque);
        wheel_state = WheelMapState{};
        ffb_state = FfbState{};
        calibration_message = "calibrated " + m.devices[0] + ", wrote " + wheel_file;
      } catch (const std::exception& e) {  // a wheel that did not move, cancelled, the file not writable
        calibration_message = std::string("calibration: ") + e.what();
      }
      std::printf("apex drive: %s\n", calibration_message.c_str());
      last = std::chrono::steady_clock::now();
    }
    if (last_frame) running = false;
  }
  std::printf("apex drive: ended after %.1f s of simulated time at %.1f km/h in gear %s, %d frames\n", cur.time,
              units::m_per_s_to_kmh(cur.speed),
              cur.gear < 0 ? "R" : cur.gear == 0 ? "N" : std::to_string(cur.gear).c_str(), frame);
  if (live) std::printf("%s", live->summary().c_str());
  if (recording) {
    recording->close("ended");
    if (recording->failed()) std::fprintf(stderr, "apex drive: replay: %s\n", recording->error().c_str()), rc = 1;
    else std::printf("apex drive: replay %s (apex replay FILE --verify)\n", recording->path().c_str());
  }
  if (o.bench && frame > 10) {
    // The minimum and median resist other load on a shared machine better than the mean.
    std::sort(bench_ms.begin(), bench_ms.end());
    std::printf("apex drive: %d frames at %dx%d (%s), mean %.2f ms, median %.2f ms, min %.2f ms per frame "
                "(frames 10..%d, glFinish each)\n", frame, window.width(), window.height(),
                reinterpret_cast<const char*>(glGetString(GL_RENDERER)), bench_total_ms / (frame - 10),
                bench_ms[bench_ms.size() / 2], bench_ms.front(), frame - 1);
  }
  return rc;
}

int drive_checked(const DriveOptions& o) {
  try {
    return drive(o);
  } catch (const PlatformError& e) {
    std::fprintf(stderr, "apex drive: %s\n", e.what());
    return 2;
  } catch (const RenderError& e) {
    std::fprintf(stderr, "apex drive: %s\n", e.what());
    return 2;
  }
}

}  // namespace

Command add_drive_command(CLI::App& app) {
  auto o = std::make_shared<DriveOptions>();
  CLI::App* cmd = app.add_subcommand("drive", "the driving window (SDL2 + OpenGL 3.3): arrows drive, Esc pauses");
  add_drive_options(*cmd, *o);
  return [o] { return drive_checked(*o); };
}

}  // namespace apex
