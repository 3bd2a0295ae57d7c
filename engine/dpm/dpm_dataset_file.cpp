#include "engine/dpm/dpm_dataset_file.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <fmt/format.h>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_dataset_reader.h"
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

DpmDataset ReadDpmDataset(const std::string& path) { return DpmDatasetReader(path).ReadAll(); }

}  // namespace slip
