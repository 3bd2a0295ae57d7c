#pragma once
// What the dataset files' writer and readers share of HDF5's C API: a handle closed at scope exit,
// HDF5's own error printing silenced (every failure is one ConfigError line), scalar attributes read
// with the file and element named. Internal to engine/dpm.

#include <hdf5.h>

#include <algorithm>
#include <string>

#include "engine/core/config_error.h"

namespace slip::hdf5 {

/// "<where>: <problem>" as a ConfigError.
[[noreturn]] inline void Fail(const std::string& where, const std::string& problem) {
  throw ConfigError(where + ": " + problem);
}

/// An HDF5 identifier closed at scope exit.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

/// HDF5 prints its error stack to stderr unless told not to.
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

inline bool HasAttr(hid_t obj, const char* name) { return H5Aexists(obj, name) > 0; }

template <typename T>
T ReadNumberAttr(hid_t obj, const char* name, hid_t mem_type, const std::string& where) {
  if (!HasAttr(obj, name)) Fail(where, std::string("missing attribute ") + name);
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  T v{};
  if (!attr.ok() || H5Aread(attr, mem_type, &v) < 0) Fail(where, std::string("unreadable attribute ") + name);
  return v;
}

inline std::string ReadStringAttr(hid_t obj, const char* name, const std::string& where) {
  if (!HasAttr(obj, name)) Fail(where, std::string("missing attribute ") + name);
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) Fail(where, std::string("unreadable attribute ") + name);
  Handle type(H5Aget_type(attr), H5Tclose);
  if (!type.ok() || H5Tget_class(type) != H5T_STRING) Fail(where, std::string("attribute ") + name + " is not a string");
  if (H5Tis_variable_str(type) > 0) {
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem, H5T_VARIABLE);
    char* s = nullptr;
    if (H5Aread(attr, mem, &s) < 0) Fail(where, std::string("unreadable attribute ") + name);
    std::string out(s ? s : "");
    H5free_memory(s);
    return out;
  }
  std::string out(H5Tget_size(type), '\0');
  if (H5Aread(attr, type, out.data()) < 0) Fail(where, std::string("unreadable attribute ") + name);
  out.resize(std::min(out.size(), out.find('\0')));
  return out;
}

}  // namespace slip::hdf5
