#include "engine/dpm/dpm_dataset_reader.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <fmt/format.h>

#include "engine/core/config_error.h"
#include "engine/dpm/hdf5_io.h"
#include "engine/dpm/randomization_attrs.h"

namespace slip {
namespace {

using hdf5::Fail;
using hdf5::Handle;
using hdf5::QuietErrors;
using hdf5::ReadNumberAttr;
using hdf5::ReadStringAttr;

constexpr const char* kFormat = "slipsim-dpm-dataset";

// the rows of a dataset of `rank` dims (rank 2: the column count must be `columns`)
hsize_t Rows(hid_t group, const char* name, int rank, hsize_t columns, const std::string& where) {
  if (H5Lexists(group, name, H5P_DEFAULT) <= 0) Fail(where, std::string("missing dataset ") + name);
  Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  if (!set.ok()) Fail(where, std::string(name) + ": unreadable");
  Handle space(H5Dget_space(set), H5Sclose);
  if (!space.ok() || H5Sget_simple_extent_ndims(space) != rank) Fail(where, std::string(name) + ": wrong rank");
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  if (rank == 2 && dims[1] != columns) Fail(where, fmt::format("{}: {} columns, expected {}", name, dims[1], columns));
  return dims[0];
}

// reads the whole dataset `name` (`values` elements) into `out`
void ReadInto(hid_t group, const char* name, hid_t mem_type, size_t values, void* out, const std::string& where) {
  if (values == 0) return;
  Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  if (!set.ok() || H5Dread(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    Fail(where, std::string(name) + ": unreadable (truncated file?)");
}

std::string DemoName(int64_t k) { return fmt::format("{:04d}", k); }

}  // namespace

struct DpmDatasetReader::File {
  hid_t file = -1;
  hid_t demos = -1;
  ~File() {
    if (demos >= 0) H5Gclose(demos);
    if (file >= 0) H5Fclose(file);
  }
};

DpmDatasetReader::DpmDatasetReader(const std::string& path) : path_(path), file_(std::make_unique<File>()) {
  QuietErrors quiet;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    Fail(path, "cannot open the dataset file");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) Fail(path, "not an HDF5 file (corrupt or truncated?)");
  // a small, fixed metadata cache: each demo is visited once, and HDF5's default cache (up to 32 MB of
  // header images, ~36 kB a demo once decoded) held 290 MB after reading 8,000 demos
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5AC_cache_config_t mdc{};
  mdc.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  H5Pget_mdc_config(fapl, &mdc);
  mdc.set_initial_size = true;
  mdc.initial_size = 1 << 20;
  mdc.min_size = 1 << 20;
  mdc.max_size = 2 << 20;
  mdc.incr_mode = H5C_incr__off;
  mdc.flash_incr_mode = H5C_flash_incr__off;
  mdc.decr_mode = H5C_decr__off;
  H5Pset_mdc_config(fapl, &mdc);
  file_->file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
  if (file_->file < 0) Fail(path, "not an HDF5 file (corrupt or truncated?)");
  const hid_t file = file_->file;
  if (H5Aexists(file, "format") <= 0 || ReadStringAttr(file, "format", path) != kFormat)
    Fail(path, std::string("not a slipsim DPM dataset (attribute format != ") + kFormat + ")");
  const int64_t version = ReadNumberAttr<int64_t>(file, "format_version", H5T_NATIVE_INT64, path);
  if (version != kDpmDatasetFormatVersion)
    Fail(path, fmt::format("dataset format version {}, this slipsim reads {}", version, kDpmDatasetFormatVersion));
  index_.frame_rate_hz = ReadNumberAttr<double>(file, "frame_rate_hz", H5T_NATIVE_DOUBLE, path);
  index_.collect_seed = ReadNumberAttr<uint64_t>(file, "collect_seed", H5T_NATIVE_UINT64, path);
  const int64_t count = ReadNumberAttr<int64_t>(file, "demos", H5T_NATIVE_INT64, path);
  if (count < 0) Fail(path, fmt::format("attribute demos = {}", count));
  if (H5Lexists(file, "demos", H5P_DEFAULT) <= 0) Fail(path, "missing group demos");
  file_->demos = H5Gopen2(file, "demos", H5P_DEFAULT);
  if (file_->demos < 0) Fail(path, "unreadable group demos");
  index_.demos.resize(static_cast<size_t>(count));
  for (int64_t k = 0; k < count; ++k) {
    const std::string name = DemoName(k);
    const std::string where = path + ": demos/" + name;
    if (H5Lexists(file_->demos, name.c_str(), H5P_DEFAULT) <= 0) Fail(path, "missing group demos/" + name);
    Handle g(H5Gopen2(file_->demos, name.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.ok()) Fail(where, "unreadable group");
    DpmDemoIndex& d = index_.demos[static_cast<size_t>(k)];
    d.object = ReadStringAttr(g, "object", where);
    const hsize_t n = Rows(g, "static_frames", 2, kFrameTaxels, where);
    if (Rows(g, "dynamic_frames", 2, kTactilePads, where) != n || Rows(g, "label_angle", 1, 0, where) != n ||
        Rows(g, "true_angle", 1, 0, where) != n || Rows(g, "time", 1, 0, where) != n)
      Fail(where, "static_frames, dynamic_frames, label_angle, true_angle and time differ in length");
    const hsize_t n_base = Rows(g, "baseline", 1, 0, where);
    if (n_base != kFrameTaxels) Fail(where, fmt::format("baseline has {} values, expected {}", n_base, kFrameTaxels));
    d.label_angle.resize(n);
    ReadInto(g, "label_angle", H5T_NATIVE_DOUBLE, n, d.label_angle.data(), where);
  }
}

DpmDatasetReader::~DpmDatasetReader() = default;

const DpmDemonstration& DpmDatasetReader::Demo(int k) {
  if (k < 0 || k >= static_cast<int>(index_.demos.size()))
    Fail(path_, fmt::format("no demonstration {} (the file holds {})", k, index_.demos.size()));
  QuietErrors quiet;
  const std::string name = DemoName(k);
  const std::string where = path_ + ": demos/" + name;
  Handle g(H5Gopen2(file_->demos, name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.ok()) Fail(where, "unreadable group");
  DpmDemonstration& d = demo_;
  d.object = index_.demos[static_cast<size_t>(k)].object;
  d.opening_units = static_cast<int>(ReadNumberAttr<int64_t>(g, "opening_units", H5T_NATIVE_INT64, where));
  d.seed = ReadNumberAttr<uint64_t>(g, "seed", H5T_NATIVE_UINT64, where);
  d.grasp_offset = ReadNumberAttr<double>(g, "grasp_offset_m", H5T_NATIVE_DOUBLE, where);
  d.object_tilt = ReadNumberAttr<double>(g, "object_tilt_rad", H5T_NATIVE_DOUBLE, where);
  d.friction_scale = ReadNumberAttr<double>(g, "friction_scale", H5T_NATIVE_DOUBLE, where);
  d.baseline_spread = ReadNumberAttr<double>(g, "baseline_spread_counts", H5T_NATIVE_DOUBLE, where);
  d.time_to_180 = ReadNumberAttr<double>(g, "time_to_180_s", H5T_NATIVE_DOUBLE, where);
  ReadRandomizationAttrs(g, d, where);
  // the shapes were checked when the index was read; the arrays of std::array are contiguous rows
  const size_t n = static_cast<size_t>(index_.demos[static_cast<size_t>(k)].frames());
  static_assert(sizeof(d.static_frames[0]) == kFrameTaxels * sizeof(uint16_t));
  static_assert(sizeof(d.dynamic_frames[0]) == kTactilePads * sizeof(int16_t));
  d.static_frames.resize(n);
  d.dynamic_frames.resize(n);
  d.label_angle.resize(n);
  d.true_angle.resize(n);
  d.time.resize(n);
  ReadInto(g, "static_frames", H5T_NATIVE_UINT16, n * kFrameTaxels, d.static_frames.data(), where);
  ReadInto(g, "dynamic_frames", H5T_NATIVE_INT16, n * kTactilePads, d.dynamic_frames.data(), where);
  ReadInto(g, "label_angle", H5T_NATIVE_DOUBLE, n, d.label_angle.data(), where);
  ReadInto(g, "true_angle", H5T_NATIVE_DOUBLE, n, d.true_angle.data(), where);
  ReadInto(g, "time", H5T_NATIVE_DOUBLE, n, d.time.data(), where);
  ReadInto(g, "baseline", H5T_NATIVE_UINT16, kFrameTaxels, d.baseline.data(), where);
  return d;
}

DpmDataset DpmDatasetReader::ReadAll() {
  DpmDataset ds;
  ds.frame_rate_hz = index_.frame_rate_hz;
  ds.collect_seed = index_.collect_seed;
  ds.demos.reserve(index_.demos.size());
  for (int k = 0; k < static_cast<int>(index_.demos.size()); ++k) ds.demos.push_back(Demo(k));
  return ds;
}

}  // namespace slip
