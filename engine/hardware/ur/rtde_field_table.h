#pragma once
// The RTDE fields by name, with their types: what a setup request may ask for. Every field the UR RTDE
// guide lists for CB3, plus the rest of URCL's name-to-type table (e-Series fields too), so that the
// default recipes of UR's Python client, URCL and ur_rtde are all served. Unknown names are NOT_FOUND.

#include <optional>
#include <string_view>

#include "engine/hardware/ur/rtde_protocol.h"

namespace slip::hw {

struct RtdeFieldInfo {
  RtdeType type = RtdeType::kDouble;
  bool input = false;   ///< a client may write it (CONTROL_PACKAGE_SETUP_INPUTS)
  bool output = false;  ///< a client may read it (CONTROL_PACKAGE_SETUP_OUTPUTS)
};

std::optional<RtdeFieldInfo> LookupRtdeField(std::string_view name) noexcept;

/// Register fields: kind and index from a name ("input_int_register_24" -> kInputInt, 24).
enum class RtdeRegisterKind { kInputInt, kInputDouble, kInputBit, kOutputInt, kOutputDouble, kOutputBit };
struct RtdeRegisterRef {
  RtdeRegisterKind kind;
  int index;  ///< 0..47 for int and double registers, 64..127 for single bits
};
std::optional<RtdeRegisterRef> ParseRtdeRegister(std::string_view name) noexcept;

}  // namespace slip::hw
