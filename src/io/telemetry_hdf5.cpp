#include "io/telemetry_hdf5.h"

#include <hdf5.h>

#include <sys/resource.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace apex {
namespace {

constexpr hsize_t kChunk = 1024;

/// The unit part of a quantity_unit name, as written in docs/telemetry.md ("" when the channel has none).
std::string unit_of(const std::string& name) {
  for (const char* u : {"_m_per_s2", "_m_per_s", "_rad_per_s", "_N_m", "_rad", "_N", "_m", "_s"}) {
    const std::string s(u);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) return s.substr(1);
  }
  return name == "engine_rpm" ? "rpm" : "";
}

// The innermost message of libhdf5's error stack (its automatic printing is off), or the system's errno text.
std::string hdf5_reason() {
  std::string msg;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD,
           [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
             if (e->desc && static_cast<std::string*>(out)->empty()) *static_cast<std::string*>(out) = e->desc;
             return 0;
           },
           &msg);
  if (errno != 0) msg += std::string(msg.empty() ? "" : "; ") + std::strerror(errno);
  return msg.empty() ? "unknown error" : msg;
}

}  // namespace

TelemetryHdf5::TelemetryHdf5(const std::string& path, const TelemetrySelection& sel)
    : TelemetryWriter(sel), path_(path) {
  // No library clean-up at exit: after a failed write (a full disk) H5Fclose fails, and libhdf5 1.10's own
  // clean-up of that file at exit then crashes. apex closes every file it opens itself.
  H5dont_atexit();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become InputError, not libhdf5's stack print
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw InputError(Error{path, 0, "", "cannot create the HDF5 file"});
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  const hid_t space = H5Screate_simple(1, &zero, &unlimited);
  const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(props, 1, &kChunk);
  const hid_t str = H5Tcopy(H5T_C_S1);
  const hid_t scalar = H5Screate(H5S_SCALAR);
  for (const std::string& n : names()) {
    const hid_t d = H5Dcreate2(file_, n.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, props, H5P_DEFAULT);
    const std::string unit = unit_of(n);
    H5Tset_size(str, std::max<size_t>(1, unit.size()));
    const hid_t a = H5Acreate2(d, "unit", str, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, str, unit.empty() ? " " : unit.c_str());
    H5Aclose(a);
    datasets_.push_back(d);
  }
  H5Sclose(scalar);
  H5Tclose(str);
  H5Pclose(props);
  H5Sclose(space);
  buf_.resize(names().size());
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) {
    const std::string why = hdf5_reason();
    close_file();
    throw InputError(Error{path, 0, "", "cannot write the HDF5 file (" + why + ")"});
  }
}

TelemetryHdf5::~TelemetryHdf5() { close(); }

void TelemetryHdf5::write_row(const std::vector<double>& v) {
  for (size_t i = 0; i < v.size(); ++i) buf_[i].push_back(v[i]);
}

bool TelemetryHdf5::buffer_full() const { return !buf_.empty() && buf_[0].size() >= kChunk; }

void TelemetryHdf5::flush_buffer() {
  const hsize_t n = buf_.empty() ? 0 : buf_[0].size();
  if (file_ < 0 || n == 0) return;
  // libhdf5 cannot take back a write that fails half way (the file's end-of-allocation is already past the end of
  // the file, and it no longer opens), so the room for this flush is checked first: with too little left the
  // writer stops here and the file stays whole with every row so far.
  if (const std::string short_of = room_for_flush(); !short_of.empty()) {
    saved(0);
    fail(path_, short_of + " (stopped before the write, the file is intact)");
    return;
  }
  errno = 0;
  const hsize_t total = written_ + n;
  const hid_t mem = H5Screate_simple(1, &n, nullptr);
  bool ok = mem >= 0;
  for (size_t i = 0; i < datasets_.size() && ok; ++i) {
    ok = H5Dset_extent(datasets_[i], &total) >= 0;
    const hid_t fs = ok ? H5Dget_space(datasets_[i]) : -1;
    ok = ok && fs >= 0 && H5Sselect_hyperslab(fs, H5S_SELECT_SET, &written_, nullptr, &n, nullptr) >= 0 &&
         H5Dwrite(datasets_[i], H5T_NATIVE_DOUBLE, mem, fs, H5P_DEFAULT, buf_[i].data()) >= 0;
    if (fs >= 0) H5Sclose(fs);
  }
  if (mem >= 0) H5Sclose(mem);
  ok = ok && H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0;
  for (auto& b : buf_) b.clear();
  if (ok) {
    written_ = total;
    saved(n);
    return;
  }
  // Back to the rows that were flushed before, so no channel claims samples it does not hold.
  for (long long d : datasets_) H5Dset_extent(d, &written_);
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
  saved(0);
  fail(path_, std::string("HDF5 write or flush failed (") + hdf5_reason() +
                  "); a file cut by a failed write may not open");
}

std::string TelemetryHdf5::room_for_flush() const {
  // A flush can start a new chunk in every dataset, and grow each one's chunk index.
  const unsigned long long need = datasets_.size() * (kChunk * sizeof(double) + 4096) + 65536;
  hsize_t size = 0;
  H5Fget_filesize(file_, &size);
  struct rlimit lim {};
  if (::getrlimit(RLIMIT_FSIZE, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY && size + need > lim.rlim_cur)
    return "the file size limit (ulimit -f, " + std::to_string(lim.rlim_cur) + " bytes) leaves no room for the next " +
           std::to_string(need) + " bytes";
  struct statvfs fs {};
  if (::statvfs(path_.c_str(), &fs) == 0 && static_cast<unsigned long long>(fs.f_bavail) * fs.f_frsize < need)
    return "no space left on the device for the next " + std::to_string(need) + " bytes";
  return "";
}

void TelemetryHdf5::close_file() {
  if (file_ < 0) return;
  for (long long d : datasets_) H5Dclose(d);
  datasets_.clear();
  if (H5Fclose(file_) < 0 && !failed()) fail(path_, std::string("HDF5 close failed (") + hdf5_reason() + ")");
  file_ = -1;
}

void TelemetryHdf5::read(const std::string& path, std::vector<std::string>& names,
                         std::vector<std::vector<double>>& cols) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(Error{path, 0, "", "not an HDF5 file"});
  H5G_info_t info;
  H5Gget_info(f, &info);
  names.clear();
  cols.clear();
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char name[256];
    // Creation order is not tracked; read in name order and put time_s first.
    H5Lget_name_by_idx(f, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    if (d < 0) continue;
    const hid_t s = H5Dget_space(d);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(s, &n, nullptr);
    std::vector<double> v(n);
    if (n) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(s);
    H5Dclose(d);
    if (std::string(name) == "time_s") {
      names.insert(names.begin(), name);
      cols.insert(cols.begin(), std::move(v));
    } else {
      names.push_back(name);
      cols.push_back(std::move(v));
    }
  }
  H5Fclose(f);
}

}  // namespace apex
