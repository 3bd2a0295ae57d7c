#pragma once
// A demonstration's domain-randomization draws in the dataset file: one f64 attribute per draw on its
// group /demos/NNNN, named "randomized_<draw>" (e.g. randomized_object_mass_kg). A plain demo has none.

#include <hdf5.h>

#include <string>

#include "engine/dpm/dpm_demonstration.h"

namespace slip {

/// The prefix of the draws' attribute names.
constexpr const char* kRandomizedAttrPrefix = "randomized_";

/// Writes demo.randomization onto `group`; throws ConfigError("<path>: ...") when HDF5 fails.
void WriteRandomizationAttrs(hid_t group, const DpmDemonstration& demo, const std::string& path);

/// Reads every "randomized_*" attribute of `group` into demo.randomization; throws
/// ConfigError("<where>: ...") for one that is not a scalar number.
void ReadRandomizationAttrs(hid_t group, DpmDemonstration& demo, const std::string& where);

}  // namespace slip
