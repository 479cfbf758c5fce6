#include "io/telemetry_hdf5.h"

#include <hdf5.h>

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

}  // namespace

TelemetryHdf5::TelemetryHdf5(const std::string& path, const TelemetrySelection& sel)
    : TelemetryWriter(sel), path_(path) {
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
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

TelemetryHdf5::~TelemetryHdf5() { close(); }

void TelemetryHdf5::write_row(const std::vector<double>& v) {
  for (size_t i = 0; i < v.size(); ++i) buf_[i].push_back(v[i]);
  if (buf_[0].size() >= kChunk) flush_buffer();
}

void TelemetryHdf5::flush_buffer() {
  const hsize_t n = buf_.empty() ? 0 : buf_[0].size();
  if (file_ < 0 || n == 0) return;
  const hsize_t total = written_ + n;
  const hid_t mem = H5Screate_simple(1, &n, nullptr);
  for (size_t i = 0; i < datasets_.size(); ++i) {
    H5Dset_extent(datasets_[i], &total);
    const hid_t fs = H5Dget_space(datasets_[i]);
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, &written_, nullptr, &n, nullptr);
    H5Dwrite(datasets_[i], H5T_NATIVE_DOUBLE, mem, fs, H5P_DEFAULT, buf_[i].data());
    H5Sclose(fs);
    buf_[i].clear();
  }
  H5Sclose(mem);
  written_ = total;
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

void TelemetryHdf5::close() {
  if (file_ < 0) return;
  flush_buffer();
  for (long long d : datasets_) H5Dclose(d);
  datasets_.clear();
  H5Fclose(file_);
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
