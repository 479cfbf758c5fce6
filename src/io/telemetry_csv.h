// Telemetry files: one row per sample, channel names quantity_unit (wheels suffixed fl fr rl rr).
//   - TelemetryCsv: CSV with the names as the header. Rows are buffered and written whole, so a file cut short by
//     Ctrl-C (the runner closes it on SIGINT) or by a crash ends on a complete row and stays parseable.
//   - TelemetryHdf5 (.h5): one extendible 1-D dataset per channel under the root group, written in chunks and
//     flushed after each, so an interrupted run leaves a file that h5py, pandas or MATLAB open, every channel the
//     same length.
// Both take a TelemetrySelection: which channels (time_s always) and at what rate.
#pragma once
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace apex {

struct SimSnapshot;

struct TelemetrySelection {
  /// Channel names or name prefixes ("fz" selects fz_fl_N .. fz_rr_N, "speed" selects speed_m_per_s); empty = all.
  std::vector<std::string> channels;
  double rate_hz = 0.0;  ///< [Hz] samples per second; 0 = every step
  std::string origin = "--channels";  ///< names the option or file key in error messages
};

/// Every channel's name, in row order.
std::vector<std::string> telemetry_channels();
/// The values of every channel for a snapshot, in telemetry_channels() order (SI; engine speed in rpm).
void telemetry_values(const SimSnapshot& s, std::vector<double>& out);

class TelemetryWriter {
 public:
  /// Throws InputError for a selection that matches no channel.
  explicit TelemetryWriter(const TelemetrySelection& sel);
  virtual ~TelemetryWriter() = default;
  /// Writes a row if it is due at the selection's rate.
  void write(const SimSnapshot& s);
  virtual void close() = 0;
  size_t rows() const { return rows_; }
  const std::vector<std::string>& names() const { return names_; }  ///< selected channels

 protected:
  virtual void write_row(const std::vector<double>& selected) = 0;

 private:
  std::vector<size_t> index_;
  std::vector<std::string> names_;
  std::vector<double> all_, row_;
  double period_ = 0.0, next_ = -1e300;
  size_t rows_ = 0;
};

/// A CSV file, or an HDF5 file when the path ends in .h5 or .hdf5.
std::unique_ptr<TelemetryWriter> open_telemetry(const std::string& path, const TelemetrySelection& sel = {});

class TelemetryCsv : public TelemetryWriter {
 public:
  /// Opens (truncates) the file and writes the header. Throws InputError if it cannot be opened.
  explicit TelemetryCsv(const std::string& path, const TelemetrySelection& sel = {});
  ~TelemetryCsv() override;
  TelemetryCsv(const TelemetryCsv&) = delete;
  TelemetryCsv& operator=(const TelemetryCsv&) = delete;
  /// Writes what is buffered and closes; safe to call twice.
  void close() override;
  static std::vector<std::string> columns() { return telemetry_channels(); }

 private:
  void write_row(const std::vector<double>& selected) override;
  void flush_buffer();
  std::FILE* f_ = nullptr;
  std::string path_, buf_;
};

}  // namespace apex
