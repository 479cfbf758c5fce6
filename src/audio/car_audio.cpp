#include "audio/car_audio.h"

#include <AL/al.h>
#include <AL/alc.h>
#include <AL/alext.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "audio/synth.h"
#include "core/units.h"

namespace apex {
namespace {

ALuint make_buffer(const std::vector<int16_t>& pcm) {
  ALuint b = 0;
  alGenBuffers(1, &b);
  alBufferData(b, AL_FORMAT_MONO16, pcm.data(), static_cast<ALsizei>(pcm.size() * sizeof(int16_t)), audio::kSampleRate);
  return b;
}

ALuint make_source(ALuint buffer) {
  ALuint s = 0;
  alGenSources(1, &s);
  alSourcei(s, AL_BUFFER, static_cast<ALint>(buffer));
  alSourcei(s, AL_LOOPING, AL_TRUE);
  alSourcef(s, AL_GAIN, 0.0f);
  alSourcef(s, AL_REFERENCE_DISTANCE, 5.0f);  // full level within 5 m: cockpit and chase cameras
  alSourcePlay(s);
  return s;
}

void place(ALuint s, const Vec3& p) { alSource3f(s, AL_POSITION, float(p.x()), float(p.y()), float(p.z())); }

// Whether the kernel has an ALSA sound card. Without one, OpenAL Soft's ALSA backend only makes libasound print
// its "cannot find card '0'" lines (nine of them) before apex's own one-line "no audio device".
bool has_alsa_card() {
  std::ifstream cards("/proc/asound/cards");
  std::string first;
  return cards && std::getline(cards, first) && first.find("no soundcards") == std::string::npos;
}

}  // namespace

std::unique_ptr<AudioDevice> AudioDevice::open_default() {
  std::unique_ptr<AudioDevice> d(new AudioDevice);
  if (!has_alsa_card()) setenv("ALSOFT_DRIVERS", "-alsa", 0);  // the other backends (PulseAudio, ...) still tried
  ALCdevice* dev = alcOpenDevice(nullptr);
  if (!dev) {
    d->warning_ = "no audio device (alcOpenDevice failed); running silently";
    return d;
  }
  ALCcontext* ctx = alcCreateContext(dev, nullptr);
  if (!ctx || !alcMakeContextCurrent(ctx)) {
    if (ctx) alcDestroyContext(ctx);
    alcCloseDevice(dev);
    d->warning_ = "cannot create an OpenAL context; running silently";
    return d;
  }
  d->device_ = dev, d->context_ = ctx, d->silent_ = false;
  ALCint rate = 0;
  alcGetIntegerv(dev, ALC_FREQUENCY, 1, &rate);
  d->rate_ = rate;
  return d;
}

std::unique_ptr<AudioDevice> AudioDevice::open_loopback(int rate) {
  std::unique_ptr<AudioDevice> d(new AudioDevice);
  auto open = reinterpret_cast<LPALCLOOPBACKOPENDEVICESOFT>(alcGetProcAddress(nullptr, "alcLoopbackOpenDeviceSOFT"));
  ALCdevice* dev = open ? open(nullptr) : nullptr;
  if (!dev) {
    d->warning_ = "OpenAL Soft loopback device unavailable";
    return d;
  }
  const ALCint attrs[] = {ALC_FORMAT_CHANNELS_SOFT, ALC_STEREO_SOFT, ALC_FORMAT_TYPE_SOFT, ALC_SHORT_SOFT,
                          ALC_FREQUENCY, rate, ALC_HRTF_SOFT, ALC_FALSE, 0};
  ALCcontext* ctx = alcCreateContext(dev, attrs);
  alcMakeContextCurrent(ctx);
  d->device_ = dev, d->context_ = ctx, d->silent_ = false, d->loopback_ = true, d->rate_ = rate;
  return d;
}

AudioDevice::~AudioDevice() {
  if (context_) {
    alcMakeContextCurrent(nullptr);
    alcDestroyContext(static_cast<ALCcontext*>(context_));
  }
  if (device_) alcCloseDevice(static_cast<ALCdevice*>(device_));
}

std::vector<int16_t> AudioDevice::render(int frames) {
  std::vector<int16_t> out(2 * static_cast<size_t>(frames), 0);
  if (!loopback_) return out;
  auto render = reinterpret_cast<LPALCRENDERSAMPLESSOFT>(alcGetProcAddress(nullptr, "alcRenderSamplesSOFT"));
  render(static_cast<ALCdevice*>(device_), out.data(), frames);
  return out;
}

struct CarAudio::Impl {
  bool silent = true;
  CarAudioSettings set;
  double idle_rpm = 0.0, redline_rpm = 0.0;
  int cylinders = 8;  // the car's engine.cylinders
  std::vector<ALuint> buffers;
  ALuint engine_on = 0, engine_off = 0, horn = 0, wind = 0;
  std::array<ALuint, kNumWheels> skid{};
};

double CarAudio::combined_slip(const WheelSnapshot& w) {
  if (!w.contact) return 0.0;
  // Normalised by typical road-tire peaks (slip ratio ~0.1, slip angle ~6 deg): 1 is at the grip limit.
  return std::hypot(w.slip_ratio / 0.1, std::tan(w.slip_angle) / std::tan(units::deg_to_rad(6.0)));
}

CarAudio::CarAudio(AudioDevice& device, const CarAudioSettings& s, const CarParams& car) : impl_(new Impl) {
  Impl& m = *impl_;
  m.set = s;
  m.silent = device.silent();
  m.idle_rpm = units::rad_per_s_to_rpm(car.engine.idle_speed);
  m.redline_rpm = units::rad_per_s_to_rpm(car.engine.redline_speed);
  m.cylinders = car.engine.cylinders;
  if (m.silent) return;
  alDistanceModel(AL_INVERSE_DISTANCE_CLAMPED);
  alListenerf(AL_GAIN, 0.8f);  // headroom: engine, four skids and wind together stay below full scale
  m.buffers = {make_buffer(audio::engine_loop(0.6)), make_buffer(audio::engine_loop(1.6)),
               make_buffer(audio::noise_loop(1400.0, 4.0, 12345u)), make_buffer(audio::horn_loop(440.0, 554.0)),
               make_buffer(audio::noise_loop(250.0, 0.7, 777u))};
  m.engine_on = make_source(m.buffers[0]);
  m.engine_off = make_source(m.buffers[1]);
  for (ALuint& k : m.skid) k = make_source(m.buffers[2]);
  m.horn = make_source(m.buffers[3]);
  m.wind = make_source(m.buffers[4]);
}

CarAudio::~CarAudio() {
  Impl& m = *impl_;
  if (m.silent) return;
  std::vector<ALuint> src = {m.engine_on, m.engine_off, m.horn, m.wind};
  src.insert(src.end(), m.skid.begin(), m.skid.end());
  alSourceStopv(static_cast<ALsizei>(src.size()), src.data());
  alDeleteSources(static_cast<ALsizei>(src.size()), src.data());
  alDeleteBuffers(static_cast<ALsizei>(m.buffers.size()), m.buffers.data());
}

void CarAudio::update(const SimSnapshot& s, bool horn, const Vec3& listener, const Vec3& forward) {
  Impl& m = *impl_;
  if (m.silent) return;
  const CarAudioSettings& c = m.set;
  const double rpm = std::max(units::rad_per_s_to_rpm(s.engine_speed), 1.0);
  const float pitch = static_cast<float>(audio::firing_frequency(rpm, m.cylinders) / audio::kEngineBaseHz);
  // Load: the effective throttle (zero while the limiter cuts fuel or during a shift).
  const double load = std::clamp(s.engine_throttle, 0.0, 1.0);
  const double level = c.engine_gain * (0.35 + 0.65 * std::clamp((rpm - m.idle_rpm) / (m.redline_rpm - m.idle_rpm), 0.0, 1.0));
  alSourcef(m.engine_on, AL_PITCH, pitch);
  alSourcef(m.engine_off, AL_PITCH, pitch);
  alSourcef(m.engine_on, AL_GAIN, static_cast<float>(level * std::sqrt(load)));
  alSourcef(m.engine_off, AL_GAIN, static_cast<float>(level * std::sqrt(1.0 - load) * 0.7));
  const Vec3 fwd = s.chassis.orientation * Vec3::UnitX();
  place(m.engine_on, s.chassis.position + 1.2 * fwd);
  place(m.engine_off, s.chassis.position + 1.2 * fwd);
  for (int i = 0; i < kNumWheels; ++i) {
    const double slip = combined_slip(s.wheels[i]);
    const double v = std::clamp((slip - c.skid_cutoff) / (c.skid_full - c.skid_cutoff), 0.0, 1.0);
    alSourcef(m.skid[i], AL_GAIN, static_cast<float>(c.skid_gain * v));
    alSourcef(m.skid[i], AL_PITCH, static_cast<float>(0.85 + 0.3 * std::min(slip, 3.0) / 3.0));
    place(m.skid[i], s.wheels[i].center);
  }
  alSourcef(m.horn, AL_GAIN, horn ? static_cast<float>(c.horn_gain) : 0.0f);
  place(m.horn, s.chassis.position + 1.8 * fwd);
  const double wv = std::clamp(s.speed / 60.0, 0.0, 1.0);
  alSourcef(m.wind, AL_GAIN, static_cast<float>(c.wind_gain * wv * wv));
  alSourcef(m.wind, AL_PITCH, static_cast<float>(0.8 + 0.6 * wv));
  place(m.wind, s.chassis.position);
  alListener3f(AL_POSITION, float(listener.x()), float(listener.y()), float(listener.z()));
  const float orient[6] = {float(forward.x()), float(forward.y()), float(forward.z()), 0.0f, 0.0f, 1.0f};
  alListenerfv(AL_ORIENTATION, orient);
}

}  // namespace apex
