// Telemetry as HDF5 (libhdf5): one extendible, chunked 1-D float64 dataset per channel at the file's root, named
// as the CSV columns (quantity_unit), each with a "unit" attribute. Rows are buffered and appended a chunk at a
// time, then the file is flushed, so an interrupted run leaves every channel the same length.
#pragma once
#include <string>
#include <vector>

#include "io/telemetry_csv.h"

namespace apex {

class TelemetryHdf5 : public TelemetryWriter {
 public:
  /// Creates (truncates) the file. Throws InputError if it cannot.
  explicit TelemetryHdf5(const std::string& path, const TelemetrySelection& sel = {});
  ~TelemetryHdf5() override;
  TelemetryHdf5(const TelemetryHdf5&) = delete;
  TelemetryHdf5& operator=(const TelemetryHdf5&) = delete;

  /// Reads every dataset of an apex HDF5 telemetry file: names and columns of equal length. Throws InputError.
  static void read(const std::string& path, std::vector<std::string>& names, std::vector<std::vector<double>>& cols);

 private:
  void write_row(const std::vector<double>& v) override;
  bool buffer_full() const override;
  void flush_buffer() override;
  void close_file() override;
  std::string room_for_flush() const;  ///< "" when the disk and the file size limit allow the next flush
  std::string path_;
  long long file_ = -1;               // hid_t
  std::vector<long long> datasets_;   // hid_t per channel
  std::vector<std::vector<double>> buf_;
  unsigned long long written_ = 0;
};

}  // namespace apex
