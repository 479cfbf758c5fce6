#include "io/telemetry_csv.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "core/frame.h"
#include "core/units.h"
#include "io/telemetry_hdf5.h"
#include "sim/simulation.h"

namespace apex {
namespace {

constexpr size_t kFlushBytes = 1 << 16;

// Per-wheel channels: name, unit.
const char* const kWheelChannels[][2] = {
    {"fz", "N"},       {"fx", "N"},         {"fy", "N"},         {"mz", "N_m"},
    {"slip_ratio", ""}, {"slip_angle", "rad"}, {"travel", "m"},  {"wheel_speed", "rad_per_s"},
    {"steer", "rad"},   {"camber", "rad"},   {"drive_torque", "N_m"}, {"brake_torque", "N_m"},
    {"tire_blend", ""}, {"arb_force", "N"},      {"abs_active", ""},  {"on_road", ""},
    {"surface", ""},
};

}  // namespace

std::vector<std::string> telemetry_channels() {
  std::vector<std::string> c = {
      "time_s", "pos_x_m", "pos_y_m", "pos_z_m", "speed_m_per_s", "vel_x_m_per_s", "vel_y_m_per_s",
      "vel_z_m_per_s", "accel_x_m_per_s2", "accel_y_m_per_s2", "accel_z_m_per_s2", "yaw_rate_rad_per_s",
      "roll_rad", "pitch_rad", "yaw_rad"};
  for (const auto& ch : kWheelChannels)
    for (int w = 0; w < kNumWheels; ++w) {
      std::string n = std::string(ch[0]) + "_" + kWheelSuffix[w];
      if (ch[1][0]) n += std::string("_") + ch[1];
      c.push_back(n);
    }
  for (const char* n : {"steer_axis_torque_fl_N_m", "steer_axis_torque_fr_N_m", "steering_wheel_torque_N_m", "engine_rpm", "engine_torque_N_m",
                        "engine_throttle", "gear", "clutch_engagement", "clutch_torque_N_m", "tc_active",
                        "tc_throttle_factor", "throttle", "brake",
                        "clutch", "handbrake", "steer_input_rad", "status"})
    c.push_back(n);
  return c;
}

void telemetry_values(const SimSnapshot& s, std::vector<double>& v) {
  v.clear();
  auto put = [&](double x) { v.push_back(x); };
  put(s.time);
  put(s.chassis.position.x()); put(s.chassis.position.y()); put(s.chassis.position.z());
  put(s.speed);
  put(s.velocity_body.x()); put(s.velocity_body.y()); put(s.velocity_body.z());
  put(s.accel_body.x()); put(s.accel_body.y()); put(s.accel_body.z());
  put(s.angular_velocity_body.z());
  put(s.roll); put(s.pitch); put(s.yaw);
  const auto per_wheel = [&](auto get) { for (const auto& w : s.wheels) put(get(w)); };
  per_wheel([](const WheelSnapshot& w) { return w.fz; });
  per_wheel([](const WheelSnapshot& w) { return w.force.fx; });
  per_wheel([](const WheelSnapshot& w) { return w.force.fy; });
  per_wheel([](const WheelSnapshot& w) { return w.force.mz; });
  per_wheel([](const WheelSnapshot& w) { return w.slip_ratio; });
  per_wheel([](const WheelSnapshot& w) { return w.slip_angle; });
  per_wheel([](const WheelSnapshot& w) { return w.travel; });
  per_wheel([](const WheelSnapshot& w) { return w.spin; });
  per_wheel([](const WheelSnapshot& w) { return w.steer; });
  per_wheel([](const WheelSnapshot& w) { return w.camber; });
  per_wheel([](const WheelSnapshot& w) { return w.drive_torque; });
  per_wheel([](const WheelSnapshot& w) { return w.brake_torque; });
  per_wheel([](const WheelSnapshot& w) { return w.tire_blend; });
  per_wheel([](const WheelSnapshot& w) { return w.arb_force; });
  per_wheel([](const WheelSnapshot& w) { return w.abs_active ? 1.0 : 0.0; });
  per_wheel([](const WheelSnapshot& w) { return w.on_road ? 1.0 : 0.0; });
  per_wheel([](const WheelSnapshot& w) { return static_cast<double>(w.surface); });
  put(s.steer_axis_torque[0]); put(s.steer_axis_torque[1]);
  put(s.steering_wheel_torque);
  put(units::rad_per_s_to_rpm(s.engine_speed));
  put(s.engine_torque); put(s.engine_throttle);
  put(s.gear); put(s.clutch_engagement); put(s.clutch_torque);
  put(s.tc_active ? 1.0 : 0.0); put(s.tc_throttle_factor);
  put(s.inputs.throttle); put(s.inputs.brake); put(s.inputs.clutch); put(s.inputs.handbrake);
  put(s.inputs.steer_angle);
  put(static_cast<double>(s.status));
}

TelemetryWriter::TelemetryWriter(const TelemetrySelection& sel) {
  const std::vector<std::string> all = telemetry_channels();
  std::vector<bool> take(all.size(), sel.channels.empty());
  take[0] = true;  // time_s
  for (const std::string& p : sel.channels) {
    bool any = false;
    for (size_t i = 0; i < all.size(); ++i)
      if (all[i] == p || all[i].rfind(p + "_", 0) == 0) take[i] = any = true;
    if (!any) throw InputError(Error{sel.origin, 0, p, "no such telemetry channel (docs/telemetry.md lists them)"});
  }
  for (size_t i = 0; i < all.size(); ++i)
    if (take[i]) { index_.push_back(i); names_.push_back(all[i]); }
  period_ = sel.rate_hz > 0.0 ? 1.0 / sel.rate_hz : 0.0;
}

void TelemetryWriter::write(const SimSnapshot& s) {
  if (failed() || (period_ > 0.0 && s.time < next_ - 1e-9)) return;
  next_ = (period_ > 0.0 && next_ > -1e299 ? next_ : s.time) + period_;
  telemetry_values(s, all_);
  row_.resize(index_.size());
  for (size_t i = 0; i < index_.size(); ++i) row_[i] = all_[index_[i]];
  write_row(row_);
  ++rows_buffered_;
  if (last_flush_ < -1e299) last_flush_ = s.time;
  // At most one second of simulated time in memory: a killed run loses no more.
  if (buffer_full() || s.time - last_flush_ >= 1.0) {
    flush_buffer();
    last_flush_ = s.time;
  }
}

void TelemetryWriter::close() {
  if (!failed() && rows_buffered_ > 0) flush_buffer();
  close_file();
}

void TelemetryWriter::fail(const std::string& path, const std::string& why) {
  rows_buffered_ = 0;
  error_ = path + ": write failed after " + std::to_string(rows_saved_) + " complete rows: " + why;
}

std::unique_ptr<TelemetryWriter> open_telemetry(const std::string& path, const TelemetrySelection& sel) {
  // The format by the name's extension, in any case (run.H5 is HDF5); a name without one (/dev/stdout) is CSV.
  const size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".h5" || ext == ".hdf5") return std::make_unique<TelemetryHdf5>(path, sel);
  if (ext.empty() || ext == ".csv" || ext == ".txt") return std::make_unique<TelemetryCsv>(path, sel);
  throw InputError(Error{path, 0, "",
                         "no telemetry format is written as '" + ext +
                             "': CSV is .csv (or no extension), HDF5 .h5 or .hdf5; a MoTeC log comes from "
                             "`apex telemetry FILE --to LOG.ld`"});
}

namespace {

// write(2) until all of [p, p + n) is written or an error; returns the bytes written, errno set on a short count.
size_t write_all(int fd, const char* p, size_t n) {
  size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, p + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      if (w == 0) errno = ENOSPC;
      break;
    }
    done += static_cast<size_t>(w);
  }
  return done;
}

}  // namespace

TelemetryCsv::TelemetryCsv(const std::string& path, const TelemetrySelection& sel) : TelemetryWriter(sel), path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw InputError(Error{path, 0, "", std::string("cannot open for writing: ") + std::strerror(errno)});
  const auto& c = names();
  std::string header;
  for (size_t i = 0; i < c.size(); ++i) header += (i ? "," : "") + c[i];
  header += '\n';
  if (write_all(fd_, header.data(), header.size()) != header.size()) {
    const std::string why = std::strerror(errno);
    close_file();
    throw InputError(Error{path, 0, "", "cannot write: " + why});
  }
  committed_ = static_cast<long long>(header.size());
}

TelemetryCsv::~TelemetryCsv() { close(); }

void TelemetryCsv::write_row(const std::vector<double>& v) {
  char tmp[64];
  for (size_t i = 0; i < v.size(); ++i) {
    std::snprintf(tmp, sizeof tmp, "%.9g", v[i]);
    if (i) buf_ += ',';
    buf_ += tmp;
  }
  buf_ += '\n';
}

bool TelemetryCsv::buffer_full() const { return buf_.size() > kFlushBytes; }

void TelemetryCsv::flush_buffer() {
  if (fd_ < 0 || buf_.empty()) return;
  const size_t w = write_all(fd_, buf_.data(), buf_.size());
  if (w == buf_.size()) {
    committed_ += static_cast<long long>(w);
    buf_.clear();
    saved(rows_buffered());
    return;
  }
  // Short write (full disk, quota, file size limit, I/O error): keep the complete rows that made it and cut the
  // partial one, so the file still parses.
  std::string why = std::strerror(errno);
  const size_t whole = buf_.rfind('\n', w == 0 ? std::string::npos : w - 1);
  const size_t keep = (w == 0 || whole == std::string::npos) ? 0 : whole + 1;
  saved(static_cast<size_t>(std::count(buf_.begin(), buf_.begin() + static_cast<long>(keep), '\n')));
  committed_ += static_cast<long long>(keep);
  if (keep < w && ::ftruncate(fd_, committed_) != 0) why += " (and the partial last row could not be cut off)";
  buf_.clear();
  fail(path_, why);
}

void TelemetryCsv::close_file() {
  if (fd_ < 0) return;
  if (::close(fd_) != 0 && !failed()) fail(path_, std::strerror(errno));
  fd_ = -1;
}

}  // namespace apex
