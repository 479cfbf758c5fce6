// Telemetry as CSV: one row per sample, column names quantity_unit (wheels suffixed fl fr rl rr), units in the
// header. Rows are buffered and written whole, so a file cut short by Ctrl-C (the runner closes it on SIGINT)
// or by a crash ends on a complete row and stays parseable.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace apex {

struct SimSnapshot;

class TelemetryCsv {
 public:
  /// Opens (truncates) the file and writes the header. Throws InputError if it cannot be opened.
  explicit TelemetryCsv(const std::string& path);
  ~TelemetryCsv();
  TelemetryCsv(const TelemetryCsv&) = delete;
  TelemetryCsv& operator=(const TelemetryCsv&) = delete;

  void write(const SimSnapshot& s);
  /// Writes what is buffered and closes; safe to call twice.
  void close();
  static std::vector<std::string> columns();
  size_t rows() const { return rows_; }

 private:
  void flush_buffer();
  std::FILE* f_ = nullptr;
  std::string path_, buf_;
  size_t rows_ = 0;
};

}  // namespace apex
