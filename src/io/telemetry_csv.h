// Telemetry files: one row per sample, channel names quantity_unit (wheels suffixed fl fr rl rr).
//   - TelemetryCsv: CSV with the names as the header. Rows are buffered and written whole, so a file cut short by
//     Ctrl-C (the runner closes it on SIGINT) or by a crash ends on a complete row and stays parseable.
//   - TelemetryHdf5 (.h5): one extendible 1-D dataset per channel under the root group, written in chunks and
//     flushed after each, so an interrupted run leaves a file that h5py, pandas or MATLAB open, every channel the
//     same length.
// Both take a TelemetrySelection: which channels (time_s always) and at what rate. Both write what they buffered
// at least once per second of simulated time (a killed run loses at most that) and check every write: a full disk,
// a quota or an I/O error stops the writer (failed(), error()), the file keeps every complete row up to the
// failure, and rows() counts the rows in the file, never the ones lost.
#pragma once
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
  /// Writes a row if it is due at the selection's rate (after a failure: nothing).
  void write(const SimSnapshot& s);
  /// Writes what is buffered and closes the file; safe to call twice. Check failed() after it.
  void close();
  /// Complete rows in the file (written and checked), not counting the header.
  size_t rows() const { return rows_saved_; }
  bool failed() const { return !error_.empty(); }
  /// "FILE: write failed after N complete rows: No space left on device"; "" while all is well.
  const std::string& error() const { return error_; }
  const std::vector<std::string>& names() const { return names_; }  ///< selected channels

 protected:
  virtual void write_row(const std::vector<double>& selected) = 0;  ///< into the buffer
  virtual bool buffer_full() const = 0;
  /// Writes the buffered rows; on a failure calls fail() after counting the complete rows that made it.
  virtual void flush_buffer() = 0;
  virtual void close_file() = 0;
  size_t rows_buffered() const { return rows_buffered_; }
  /// The flush wrote n of the buffered rows (all of them unless it failed).
  void saved(size_t n) { rows_saved_ += n; rows_buffered_ = 0; }
  void fail(const std::string& path, const std::string& why);

 private:
  std::vector<size_t> index_;
  std::vector<std::string> names_;
  std::vector<double> all_, row_;
  double period_ = 0.0, next_ = -1e300, last_flush_ = -1e300;
  size_t rows_buffered_ = 0, rows_saved_ = 0;
  std::string error_;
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
  static std::vector<std::string> columns() { return telemetry_channels(); }

 private:
  void write_row(const std::vector<double>& selected) override;
  bool buffer_full() const override;
  void flush_buffer() override;
  void close_file() override;
  int fd_ = -1;
  long long committed_ = 0;  // [bytes] complete rows (and the header) in the file
  std::string path_, buf_;
};

}  // namespace apex
