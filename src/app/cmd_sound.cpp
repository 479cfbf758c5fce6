// apex sound: hear the simulation without a window. Runs a maneuver headless (a full-throttle launch through the
// gears with a driver's feel for wheelspin, then a locked-wheel stop, on the drag strip) and renders the car's sound
// through OpenAL's loopback device into a WAV file, the listener where a chase camera would be.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <memory>

#include "app/commands.h"
#include "app/sim_options.h"
#include "audio/car_audio.h"
#include "core/error.h"
#include "io/car_loader.h"
#include "sim/driver_model.h"

namespace apex {
namespace {

struct SoundOptions {
  SimOptions sim;
  std::string out = "apex_sound.wav";
  double launch_s = 14.0, stop_s = 6.0;
};

void write_wav(const std::string& path, const std::vector<int16_t>& stereo, int rate) {
  std::ofstream f(path, std::ios::binary);
  const auto u32 = [&](uint32_t v) { f.write(reinterpret_cast<const char*>(&v), 4); };
  const auto u16 = [&](uint16_t v) { f.write(reinterpret_cast<const char*>(&v), 2); };
  const uint32_t bytes = static_cast<uint32_t>(stereo.size() * 2);
  f.write("RIFF", 4), u32(36 + bytes), f.write("WAVEfmt ", 8), u32(16), u16(1), u16(2), u32(rate),
      u32(rate * 4), u16(4), u16(16), f.write("data", 4), u32(bytes);
  f.write(reinterpret_cast<const char*>(stereo.data()), bytes);
  if (!f) throw InputError(Error{path, 0, "", "cannot write file"});
}

int run(const SoundOptions& o) {
  const CarParams car = load_car(o.sim.car);
  SimSettings s = o.sim.settings();
  Simulation sim(car, make_ground("dragstrip"), s);
  std::unique_ptr<AudioDevice> dev = AudioDevice::open_loopback(48000);
  if (dev->silent()) throw InputError(Error{"", 0, "audio", dev->warning()});
  CarAudio audio(*dev, CarAudioSettings{}, car);
  std::vector<int16_t> wav;
  const double frame = 1.0 / 60.0;  // audio is updated at a display's rate, as in the driving window
  double t_audio = 0.0;
  DriverInputs in;
  in.gear = 1;
  in.throttle = 1.0;
  const long steps = static_cast<long>((o.launch_s + o.stop_s) * s.rate_hz);
  double vmax = 0.0, rpm_max = 0.0;
  DriverModel driver;  // a driver's feet: throttle backed off at wheelspin, as in the demo's launch
  for (long i = 0; i < steps; ++i) {
    DriverInputs feet = in;
    if (sim.snapshot().time >= o.launch_s) {
      feet.throttle = 0.0, feet.brake = 1.0;  // then stamp on the brakes without ABS: the tires lock and squeal
    } else {
      driver.pedals(sim.snapshot(), feet, sim.dt());
    }
    if (sim.step(feet) != kStepOk) break;
    in.gear = kGearKeep;
    vmax = std::max(vmax, sim.snapshot().speed);
    rpm_max = std::max(rpm_max, sim.snapshot().engine_speed * 60.0 / (2.0 * M_PI));
    while (t_audio + frame <= sim.snapshot().time) {
      const SimSnapshot& sn = sim.snapshot();
      const Vec3 ear = sn.chassis.position + Vec3(-6.0, 3.0, 1.2);  // a chase camera's position
      audio.update(sn, false, ear, sn.chassis.orientation * Vec3::UnitX());
      const std::vector<int16_t> block = dev->render(800);  // 1/60 s at 48 kHz
      wav.insert(wav.end(), block.begin(), block.end());
      t_audio += frame;
    }
  }
  write_wav(o.out, wav, 48000);
  std::printf("wrote %s: %.1f s of 48 kHz stereo; launch to %.0f km/h (engine up to %.0f rpm), then a "
              "locked-wheel stop\n", o.out.c_str(), wav.size() / 2.0 / 48000.0, vmax * 3.6, rpm_max);
  return 0;
}

}  // namespace

Command add_sound_command(CLI::App& app) {
  auto o = std::make_shared<SoundOptions>();
  CLI::App* cmd = app.add_subcommand("sound", "render the car's sound for a launch and stop into a WAV file");
  o->sim.add_to(*cmd);
  cmd->add_option("--out", o->out, "WAV file to write")->capture_default_str();
  cmd->add_option("--launch-s", o->launch_s, "full-throttle time [s]")->capture_default_str()
      ->check(CLI::Range(0.0, 120.0));
  cmd->add_option("--stop-s", o->stop_s, "braking time [s]")->capture_default_str()->check(CLI::Range(0.0, 60.0));
  return [o] {
    if (!(o->launch_s + o->stop_s >= 0.1))  // a WAV of no samples is no sound to listen to
      throw InputError(Error{"", 0, "--launch-s", "with --stop-s gives no sound: together at least 0.1 s"});
    return run(*o);
  };
}

}  // namespace apex
