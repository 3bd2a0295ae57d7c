#include "engine/dpm/randomization_attrs.h"

#include <cstring>
#include <vector>

#include "engine/core/config_error.h"

namespace slip {
namespace {

[[noreturn]] void Fail(const std::string& where, const std::string& problem) { throw ConfigError(where + ": " + problem); }

herr_t CollectName(hid_t, const char* name, const H5A_info_t*, void* data) {
  if (std::strncmp(name, kRandomizedAttrPrefix, std::strlen(kRandomizedAttrPrefix)) == 0)
    static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

}  // namespace

void WriteRandomizationAttrs(hid_t group, const DpmDemonstration& demo, const std::string& path) {
  for (const auto& [name, value] : demo.randomization) {
    const std::string attr_name = kRandomizedAttrPrefix + name;
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(group, attr_name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t status = attr >= 0 ? H5Awrite(attr, H5T_NATIVE_DOUBLE, &value) : -1;
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    if (status < 0) Fail(path, "cannot write attribute " + attr_name);
  }
}

void ReadRandomizationAttrs(hid_t group, DpmDemonstration& demo, const std::string& where) {
  std::vector<std::string> names;
  hsize_t at = 0;
  if (H5Aiterate2(group, H5_INDEX_NAME, H5_ITER_INC, &at, CollectName, &names) < 0)
    Fail(where, "cannot list the attributes");
  demo.randomization.clear();
  for (const std::string& name : names) {
    const hid_t attr = H5Aopen(group, name.c_str(), H5P_DEFAULT);
    if (attr < 0) Fail(where, "cannot read attribute " + name);
    const hid_t space = H5Aget_space(attr);
    const hid_t type = H5Aget_type(attr);
    const bool scalar_number = space >= 0 && type >= 0 && H5Sget_simple_extent_npoints(space) == 1 &&
                               H5Tget_class(type) == H5T_FLOAT;
    double value = 0.0;
    const herr_t status = scalar_number ? H5Aread(attr, H5T_NATIVE_DOUBLE, &value) : -1;
    if (type >= 0) H5Tclose(type);
    if (space >= 0) H5Sclose(space);
    H5Aclose(attr);
    if (!scalar_number) Fail(where, "attribute " + name + " is not one floating-point number");
    if (status < 0) Fail(where, "cannot read attribute " + name);
    demo.randomization[name.substr(std::strlen(kRandomizedAttrPrefix))] = value;
  }
}

}  // namespace slip
