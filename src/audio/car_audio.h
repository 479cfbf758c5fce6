// The car's sound through OpenAL: engine (two synthesised loops cross-faded by load, pitched to the firing
// frequency, so the rev limiter's fuel cut is heard as the on-load loop dropping out), tire skid per wheel
// (volume and pitch from combined slip above a cut-off), horn, and wind rising with speed; sources sit on the car
// for external cameras. No audio device: a warning and silence, never an error.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/simulation.h"

namespace apex {

struct CarAudioSettings {
  double engine_gain = 0.7;     ///< [-] master levels per group
  double skid_gain = 0.8;
  double horn_gain = 0.6;
  double wind_gain = 0.5;
  double skid_cutoff = 0.6;     ///< [-] combined slip (1 = at the tire's peak) below which tires are silent
  double skid_full = 1.5;       ///< [-] combined slip at full skid volume
};

class AudioDevice {
 public:
  /// The default output device; on failure (no sound card) a silent device whose warning() says why.
  static std::unique_ptr<AudioDevice> open_default();
  /// OpenAL Soft's loopback device: nothing is played, render() returns the mix (tests, WAV export).
  static std::unique_ptr<AudioDevice> open_loopback(int sample_rate);
  ~AudioDevice();
  bool silent() const { return silent_; }
  const std::string& warning() const { return warning_; }
  /// Loopback only: the next `frames` stereo frames, interleaved int16.
  std::vector<int16_t> render(int frames);
  int sample_rate() const { return rate_; }

 private:
  AudioDevice() = default;
  void* device_ = nullptr;   // ALCdevice*
  void* context_ = nullptr;  // ALCcontext*
  bool silent_ = true, loopback_ = false;
  std::string warning_;
  int rate_ = 0;
};

class CarAudio {
 public:
  CarAudio(AudioDevice& device, const CarAudioSettings& settings, const CarParams& car);
  ~CarAudio();
  CarAudio(const CarAudio&) = delete;
  CarAudio& operator=(const CarAudio&) = delete;
  /// Sets every source from the snapshot; the listener at `listener` (world) looking along `forward`, up +z.
  void update(const SimSnapshot& s, bool horn, const Vec3& listener, const Vec3& forward);
  /// Combined slip of a wheel, 1 at the tire's peak (for the skid level and the overlay).
  static double combined_slip(const WheelSnapshot& w);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace apex
