#include "engine/dpm/dpm_dataset_file.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <fmt/format.h>

#include "engine/core/config_error.h"
#include "engine/dpm/hdf5_io.h"
#include "engine/dpm/randomization_attrs.h"
#include "slip_build_info.h"

namespace slip {
namespace {

using hdf5::Fail;
using hdf5::Handle;
using hdf5::HasAttr;
using hdf5::QuietErrors;
using hdf5::ReadNumberAttr;
using hdf5::ReadStringAttr;

constexpr const char* kFormat = "slipsim-dpm-dataset";

void Check(herr_t status, const std::string& path, const std::string& what) {
  if (status < 0) Fail(path, "cannot write " + what);
}

// --- writing

void WriteAttr(hid_t obj, const char* name, hid_t mem_type, hid_t file_type, const void* value, const std::string& path) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) Fail(path, std::string("cannot write attribute ") + name);
  Check(H5Awrite(attr, mem_type, value), path, name);
}
void WriteAttr(hid_t obj, const char* name, double v, const std::string& path) {
  WriteAttr(obj, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &v, path);
}
void WriteAttr(hid_t obj, const char* name, int64_t v, const std::string& path) {
  WriteAttr(obj, name, H5T_NATIVE_INT64, H5T_STD_I64LE, &v, path);
}
void WriteAttr(hid_t obj, const char* name, uint64_t v, const std::string& path) {
  WriteAttr(obj, name, H5T_NATIVE_UINT64, H5T_STD_U64LE, &v, path);
}
void WriteAttr(hid_t obj, const char* name, const std::string& v, const std::string& path) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, v.empty() ? 1 : v.size());
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  H5Tset_cset(type, H5T_CSET_UTF8);
  WriteAttr(obj, name, type, type, v.c_str(), path);
}

void WriteData(hid_t group, const char* name, hid_t mem_type, hid_t file_type, int rank, const hsize_t* dims,
               const void* data, const std::string& path) {
  Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  // no modification times: the same demonstrations give the same bytes
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl, false);
  Handle set(H5Dcreate2(group, name, file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
  if (!set.ok()) Fail(path, std::string("cannot create dataset ") + name);
  if (dims[0] > 0) Check(H5Dwrite(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path, name);
}

// --- reading

// reads a dataset of `rank` dims; dims[0] frames, the others checked against `inner`
template <typename T>
std::vector<T> ReadData(hid_t group, const char* name, hid_t mem_type, int rank, hsize_t inner, hsize_t& frames,
                        const std::string& where) {
  if (H5Lexists(group, name, H5P_DEFAULT) <= 0) Fail(where, std::string("missing dataset ") + name);
  Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(set), H5Sclose);
  hsize_t dims[2] = {0, 0};
  if (!space.ok() || H5Sget_simple_extent_ndims(space) != rank) Fail(where, std::string(name) + ": wrong rank");
  H5Sget_simple_extent_dims(space, dims, nullptr);
  if (rank == 2 && dims[1] != inner)
    Fail(where, fmt::format("{}: {} columns, expected {}", name, dims[1], inner));
  frames = dims[0];
  std::vector<T> out(dims[0] * (rank == 2 ? dims[1] : 1));
  if (!out.empty() && H5Dread(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    Fail(where, std::string(name) + ": unreadable");
  return out;
}

}  // namespace

struct DpmDatasetWriter::Impl {
  std::string path;
  DpmDatasetHeader header;
  hid_t file = -1, demos = -1, gcpl = -1;
  int64_t count = 0;
  std::vector<std::string> objects;  // in order of first appearance
  std::vector<std::pair<std::string, std::string>> attributes;
};

DpmDatasetWriter::DpmDatasetWriter(const std::string& path, const DpmDatasetHeader& header)
    : impl_(std::make_unique<Impl>()) {
  QuietErrors quiet;
  impl_->path = path;
  impl_->header = header;
  impl_->file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (impl_->file < 0) Fail(path, "cannot create the file (does the folder exist?)");
  // no modification times: the same demonstrations give the same bytes
  impl_->gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(impl_->gcpl, false);
  impl_->demos = H5Gcreate2(impl_->file, "demos", H5P_DEFAULT, impl_->gcpl, H5P_DEFAULT);
  if (impl_->demos < 0) Fail(path, "cannot create group demos");
}

DpmDatasetWriter::~DpmDatasetWriter() {
  if (impl_->demos >= 0) H5Gclose(impl_->demos);
  if (impl_->gcpl >= 0) H5Pclose(impl_->gcpl);
  if (impl_->file >= 0) H5Fclose(impl_->file);
}

void DpmDatasetWriter::Append(const DpmDemonstration& d) {
  QuietErrors quiet;
  const std::string& path = impl_->path;
  const std::string name = fmt::format("{:04d}", impl_->count++);
  if (std::find(impl_->objects.begin(), impl_->objects.end(), d.object) == impl_->objects.end())
    impl_->objects.push_back(d.object);
  Handle g(H5Gcreate2(impl_->demos, name.c_str(), H5P_DEFAULT, impl_->gcpl, H5P_DEFAULT), H5Gclose);
  if (!g.ok()) Fail(path, "cannot create group demos/" + name);
  WriteAttr(g, "object", d.object, path);
  WriteAttr(g, "opening_units", int64_t{d.opening_units}, path);
  WriteAttr(g, "seed", d.seed, path);
  WriteAttr(g, "grasp_offset_m", d.grasp_offset, path);
  WriteAttr(g, "object_tilt_rad", d.object_tilt, path);
  WriteAttr(g, "friction_scale", d.friction_scale, path);
  WriteAttr(g, "baseline_spread_counts", d.baseline_spread, path);
  WriteAttr(g, "time_to_180_s", d.time_to_180, path);
  WriteRandomizationAttrs(g, d, path);
  const hsize_t n = static_cast<hsize_t>(d.frames());
  const hsize_t ds_static[2] = {n, kFrameTaxels}, ds_dyn[2] = {n, kTactilePads}, ds_1[1] = {n},
                ds_base[1] = {kFrameTaxels};
  WriteData(g, "static_frames", H5T_NATIVE_UINT16, H5T_STD_U16LE, 2, ds_static, d.static_frames.data(), path);
  WriteData(g, "dynamic_frames", H5T_NATIVE_INT16, H5T_STD_I16LE, 2, ds_dyn, d.dynamic_frames.data(), path);
  WriteData(g, "label_angle", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, 1, ds_1, d.label_angle.data(), path);
  WriteData(g, "true_angle", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, 1, ds_1, d.true_angle.data(), path);
  WriteData(g, "time", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, 1, ds_1, d.time.data(), path);
  WriteData(g, "baseline", H5T_NATIVE_UINT16, H5T_STD_U16LE, 1, ds_base, d.baseline.data(), path);
}

void DpmDatasetWriter::SetAttribute(const std::string& name, const std::string& value) {
  impl_->attributes.emplace_back(name, value);
}

int64_t DpmDatasetWriter::demos() const { return impl_->count; }

void DpmDatasetWriter::Finish() {
  QuietErrors quiet;
  const std::string& path = impl_->path;
  std::string objects;
  for (const std::string& o : impl_->objects) objects += (objects.empty() ? "" : ",") + o;
  const hid_t file = impl_->file;
  WriteAttr(file, "format", std::string(kFormat), path);
  WriteAttr(file, "format_version", int64_t{kDpmDatasetFormatVersion}, path);
  WriteAttr(file, "frame_rate_hz", impl_->header.frame_rate_hz, path);
  WriteAttr(file, "collect_seed", impl_->header.collect_seed, path);
  WriteAttr(file, "objects", objects, path);
  WriteAttr(file, "demos", impl_->count, path);
  WriteAttr(file, "generator", std::string("slipsim collect " SLIP_VERSION), path);
  for (const auto& [name, value] : impl_->attributes) WriteAttr(file, name.c_str(), value, path);
  H5Gclose(impl_->demos);
  impl_->demos = -1;
  H5Pclose(impl_->gcpl);
  impl_->gcpl = -1;
  const herr_t closed = H5Fclose(impl_->file);
  impl_->file = -1;
  Check(closed, path, "the file (disk full?)");
}

void WriteDpmDataset(const std::string& path, const DpmDataset& ds) {
  DpmDatasetWriter writer(path, {ds.frame_rate_hz, ds.collect_seed});
  for (const DpmDemonstration& d : ds.demos) writer.Append(d);
  writer.Finish();
}

std::string ReadDpmDatasetAttribute(const std::string& path, const std::string& name) {
  QuietErrors quiet;
  if (H5Fis_hdf5(path.c_str()) <= 0) Fail(path, "not an HDF5 file (corrupt or truncated?)");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) Fail(path, "not an HDF5 file (corrupt or truncated?)");
  if (!HasAttr(file, name.c_str())) return "";
  return ReadStringAttr(file, name.c_str(), path);
}

DpmDataset ReadDpmDataset(const std::string& path) {
  QuietErrors quiet;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    Fail(path, "cannot open the dataset file");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) Fail(path, "not an HDF5 file (corrupt or truncated?)");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) Fail(path, "not an HDF5 file (corrupt or truncated?)");
  if (!HasAttr(file, "format") || ReadStringAttr(file, "format", path) != kFormat)
    Fail(path, std::string("not a slipsim DPM dataset (attribute format != ") + kFormat + ")");
  const int64_t version = ReadNumberAttr<int64_t>(file, "format_version", H5T_NATIVE_INT64, path);
  if (version != kDpmDatasetFormatVersion)
    Fail(path, fmt::format("dataset format version {}, this slipsim reads {}", version, kDpmDatasetFormatVersion));
  DpmDataset ds;
  ds.frame_rate_hz = ReadNumberAttr<double>(file, "frame_rate_hz", H5T_NATIVE_DOUBLE, path);
  ds.collect_seed = ReadNumberAttr<uint64_t>(file, "collect_seed", H5T_NATIVE_UINT64, path);
  const int64_t count = ReadNumberAttr<int64_t>(file, "demos", H5T_NATIVE_INT64, path);
  if (H5Lexists(file, "demos", H5P_DEFAULT) <= 0) Fail(path, "missing group demos");
  Handle demos(H5Gopen2(file, "demos", H5P_DEFAULT), H5Gclose);
  for (int64_t k = 0; k < count; ++k) {
    const std::string name = fmt::format("{:04d}", k);
    const std::string where = path + ": demos/" + name;
    if (H5Lexists(demos, name.c_str(), H5P_DEFAULT) <= 0) Fail(path, "missing group demos/" + name);
    Handle g(H5Gopen2(demos, name.c_str(), H5P_DEFAULT), H5Gclose);
    DpmDemonstration d;
    d.object = ReadStringAttr(g, "object", where);
    d.opening_units = static_cast<int>(ReadNumberAttr<int64_t>(g, "opening_units", H5T_NATIVE_INT64, where));
    d.seed = ReadNumberAttr<uint64_t>(g, "seed", H5T_NATIVE_UINT64, where);
    d.grasp_offset = ReadNumberAttr<double>(g, "grasp_offset_m", H5T_NATIVE_DOUBLE, where);
    d.object_tilt = ReadNumberAttr<double>(g, "object_tilt_rad", H5T_NATIVE_DOUBLE, where);
    d.friction_scale = ReadNumberAttr<double>(g, "friction_scale", H5T_NATIVE_DOUBLE, where);
    d.baseline_spread = ReadNumberAttr<double>(g, "baseline_spread_counts", H5T_NATIVE_DOUBLE, where);
    d.time_to_180 = ReadNumberAttr<double>(g, "time_to_180_s", H5T_NATIVE_DOUBLE, where);
    ReadRandomizationAttrs(g, d, where);
    hsize_t n_static = 0, n_dyn = 0, n_label = 0, n_true = 0, n_time = 0, n_base = 0;
    const auto s = ReadData<uint16_t>(g, "static_frames", H5T_NATIVE_UINT16, 2, kFrameTaxels, n_static, where);
    const auto dy = ReadData<int16_t>(g, "dynamic_frames", H5T_NATIVE_INT16, 2, kTactilePads, n_dyn, where);
    d.label_angle = ReadData<double>(g, "label_angle", H5T_NATIVE_DOUBLE, 1, 0, n_label, where);
    d.true_angle = ReadData<double>(g, "true_angle", H5T_NATIVE_DOUBLE, 1, 0, n_true, where);
    d.time = ReadData<double>(g, "time", H5T_NATIVE_DOUBLE, 1, 0, n_time, where);
    const auto b = ReadData<uint16_t>(g, "baseline", H5T_NATIVE_UINT16, 1, 0, n_base, where);
    if (n_base != kFrameTaxels) Fail(where, fmt::format("baseline has {} values, expected {}", n_base, kFrameTaxels));
    if (n_dyn != n_static || n_label != n_static || n_true != n_static || n_time != n_static)
      Fail(where, "static_frames, dynamic_frames, label_angle, true_angle and time differ in length");
    std::copy(b.begin(), b.end(), d.baseline.begin());
    d.static_frames.resize(n_static);
    d.dynamic_frames.resize(n_static);
    for (hsize_t i = 0; i < n_static; ++i) {
      std::copy_n(s.begin() + i * kFrameTaxels, kFrameTaxels, d.static_frames[i].begin());
      std::copy_n(dy.begin() + i * kTactilePads, kTactilePads, d.dynamic_frames[i].begin());
    }
    ds.demos.push_back(std::move(d));
  }
  return ds;
}

}  // namespace slip
