#include "engine/hardware/ur/rtde_field_table.h"

namespace slip::hw {
namespace {

struct Named {
  std::string_view name;
  RtdeType type;
  bool input;
};

constexpr bool kIn = true;
constexpr bool kOut = false;

// Fixed-name fields. Registers (input/output int, double, bit) are parsed by ParseRtdeRegister.
constexpr Named kFields[] = {
    // inputs
    {"speed_slider_mask", RtdeType::kUint32, kIn},
    {"speed_slider_fraction", RtdeType::kDouble, kIn},
    {"standard_digital_output_mask", RtdeType::kUint8, kIn},
    {"standard_digital_output", RtdeType::kUint8, kIn},
    {"configurable_digital_output_mask", RtdeType::kUint8, kIn},
    {"configurable_digital_output", RtdeType::kUint8, kIn},
    {"tool_digital_output_mask", RtdeType::kUint8, kIn},
    {"tool_digital_output", RtdeType::kUint8, kIn},
    {"standard_analog_output_mask", RtdeType::kUint8, kIn},
    {"standard_analog_output_type", RtdeType::kUint8, kIn},
    {"standard_analog_output_0", RtdeType::kDouble, kIn},
    {"standard_analog_output_1", RtdeType::kDouble, kIn},
    {"external_force_torque", RtdeType::kVector6D, kIn},
    // outputs
    {"timestamp", RtdeType::kDouble, kOut},
    {"target_q", RtdeType::kVector6D, kOut},
    {"target_qd", RtdeType::kVector6D, kOut},
    {"target_qdd", RtdeType::kVector6D, kOut},
    {"target_current", RtdeType::kVector6D, kOut},
    {"target_moment", RtdeType::kVector6D, kOut},
    {"actual_q", RtdeType::kVector6D, kOut},
    {"actual_qd", RtdeType::kVector6D, kOut},
    {"actual_current", RtdeType::kVector6D, kOut},
    {"joint_control_output", RtdeType::kVector6D, kOut},
    {"actual_TCP_pose", RtdeType::kVector6D, kOut},
    {"actual_TCP_speed", RtdeType::kVector6D, kOut},
    {"actual_TCP_force", RtdeType::kVector6D, kOut},
    {"target_TCP_pose", RtdeType::kVector6D, kOut},
    {"target_TCP_speed", RtdeType::kVector6D, kOut},
    {"actual_digital_input_bits", RtdeType::kUint64, kOut},
    {"actual_digital_output_bits", RtdeType::kUint64, kOut},
    {"joint_temperatures", RtdeType::kVector6D, kOut},
    {"actual_execution_time", RtdeType::kDouble, kOut},
    {"robot_mode", RtdeType::kInt32, kOut},
    {"joint_mode", RtdeType::kVector6Int32, kOut},
    {"safety_mode", RtdeType::kInt32, kOut},
    {"safety_status", RtdeType::kInt32, kOut},
    {"actual_tool_accelerometer", RtdeType::kVector3D, kOut},
    {"speed_scaling", RtdeType::kDouble, kOut},
    {"target_speed_fraction", RtdeType::kDouble, kOut},
    {"actual_momentum", RtdeType::kDouble, kOut},
    {"actual_main_voltage", RtdeType::kDouble, kOut},
    {"actual_robot_voltage", RtdeType::kDouble, kOut},
    {"actual_robot_current", RtdeType::kDouble, kOut},
    {"actual_joint_voltage", RtdeType::kVector6D, kOut},
    {"runtime_state", RtdeType::kUint32, kOut},
    {"elbow_position", RtdeType::kVector3D, kOut},
    {"elbow_velocity", RtdeType::kVector3D, kOut},
    {"robot_status_bits", RtdeType::kUint32, kOut},
    {"safety_status_bits", RtdeType::kUint32, kOut},
    {"analog_io_types", RtdeType::kUint32, kOut},
    {"standard_analog_input0", RtdeType::kDouble, kOut},
    {"standard_analog_input1", RtdeType::kDouble, kOut},
    {"standard_analog_output0", RtdeType::kDouble, kOut},
    {"standard_analog_output1", RtdeType::kDouble, kOut},
    {"io_current", RtdeType::kDouble, kOut},
    {"euromap67_input_bits", RtdeType::kUint32, kOut},
    {"euromap67_output_bits", RtdeType::kUint32, kOut},
    {"euromap67_24V_voltage", RtdeType::kDouble, kOut},
    {"euromap67_24V_current", RtdeType::kDouble, kOut},
    {"tool_mode", RtdeType::kUint32, kOut},
    {"tool_analog_input_types", RtdeType::kUint32, kOut},
    {"tool_analog_input0", RtdeType::kDouble, kOut},
    {"tool_analog_input1", RtdeType::kDouble, kOut},
    {"tool_output_voltage", RtdeType::kInt32, kOut},
    {"tool_output_current", RtdeType::kDouble, kOut},
    {"tool_temperature", RtdeType::kDouble, kOut},
    {"tool_output_mode", RtdeType::kUint8, kOut},
    {"tool_digital_output0_mode", RtdeType::kUint8, kOut},
    {"tool_digital_output1_mode", RtdeType::kUint8, kOut},
    {"tcp_force_scalar", RtdeType::kDouble, kOut},
    {"output_bit_registers0_to_31", RtdeType::kUint32, kOut},
    {"output_bit_registers32_to_63", RtdeType::kUint32, kOut},
    {"payload", RtdeType::kDouble, kOut},
    {"payload_cog", RtdeType::kVector3D, kOut},
    {"payload_inertia", RtdeType::kVector6D, kOut},
    {"script_control_line", RtdeType::kUint32, kOut},
    {"tcp_offset", RtdeType::kVector6D, kOut},
    {"actual_current_window", RtdeType::kVector6D, kOut},
    {"actual_current_as_torque", RtdeType::kVector6D, kOut},
    {"actual_TCP_acceleration", RtdeType::kVector6D, kOut},
    {"target_TCP_acceleration", RtdeType::kVector6D, kOut},
    {"actual_configurable_digital_input_bits", RtdeType::kUint64, kOut},
    {"actual_configurable_digital_output_bits", RtdeType::kUint64, kOut},
    {"target_execution_time", RtdeType::kDouble, kOut},
    {"actual_robot_energy_consumed", RtdeType::kDouble, kOut},
    {"actual_robot_braking_energy_dissipated", RtdeType::kDouble, kOut},
    {"encoder0_raw", RtdeType::kInt32, kOut},
    {"encoder1_raw", RtdeType::kInt32, kOut},
    {"joint_position_deviation_ratio", RtdeType::kDouble, kOut},
    {"collision_detection_ratio", RtdeType::kDouble, kOut},
    {"ft_raw_wrench", RtdeType::kVector6D, kOut},
    {"wrench_calc_from_currents", RtdeType::kVector6D, kOut},
    {"time_scale_source", RtdeType::kInt32, kOut},
    {"target_gravity", RtdeType::kVector3D, kOut},
    {"target_base_acceleration", RtdeType::kVector6D, kOut},
    {"target_base_wrench", RtdeType::kVector6D, kOut},
    {"control_step", RtdeType::kUint64, kOut},
    // inputs a client may also read back
    {"input_bit_registers0_to_31", RtdeType::kUint32, kIn},
    {"input_bit_registers32_to_63", RtdeType::kUint32, kIn},
};

// "prefix<N>" with N a plain decimal in [lo, hi].
std::optional<int> Index(std::string_view name, std::string_view prefix, int lo, int hi) {
  if (name.substr(0, prefix.size()) != prefix) return std::nullopt;
  const std::string_view digits = name.substr(prefix.size());
  if (digits.empty() || digits.size() > 3 || (digits.size() > 1 && digits[0] == '0')) return std::nullopt;
  int value = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  if (value < lo || value > hi) return std::nullopt;
  return value;
}

}  // namespace

std::optional<RtdeRegisterRef> ParseRtdeRegister(std::string_view name) noexcept {
  struct Pattern {
    std::string_view prefix;
    RtdeRegisterKind kind;
    int lo, hi;
  };
  static constexpr Pattern kPatterns[] = {
      {"input_int_register_", RtdeRegisterKind::kInputInt, 0, 47},
      {"input_double_register_", RtdeRegisterKind::kInputDouble, 0, 47},
      {"input_bit_register_", RtdeRegisterKind::kInputBit, 64, 127},
      {"output_int_register_", RtdeRegisterKind::kOutputInt, 0, 47},
      {"output_double_register_", RtdeRegisterKind::kOutputDouble, 0, 47},
      {"output_bit_register_", RtdeRegisterKind::kOutputBit, 64, 127},
  };
  for (const Pattern& p : kPatterns) {
    if (auto i = Index(name, p.prefix, p.lo, p.hi)) return RtdeRegisterRef{p.kind, *i};
  }
  return std::nullopt;
}

std::optional<RtdeFieldInfo> LookupRtdeField(std::string_view name) noexcept {
  for (const Named& f : kFields) {
    if (f.name == name) {
      const bool readback = name.substr(0, 6) == "input_";
      return RtdeFieldInfo{f.type, f.input, !f.input || readback};
    }
  }
  if (auto reg = ParseRtdeRegister(name)) {
    switch (reg->kind) {
      case RtdeRegisterKind::kInputInt: return RtdeFieldInfo{RtdeType::kInt32, true, true};
      case RtdeRegisterKind::kInputDouble: return RtdeFieldInfo{RtdeType::kDouble, true, true};
      case RtdeRegisterKind::kInputBit: return RtdeFieldInfo{RtdeType::kBool, true, true};
      case RtdeRegisterKind::kOutputInt: return RtdeFieldInfo{RtdeType::kInt32, false, true};
      case RtdeRegisterKind::kOutputDouble: return RtdeFieldInfo{RtdeType::kDouble, false, true};
      case RtdeRegisterKind::kOutputBit: return RtdeFieldInfo{RtdeType::kBool, false, true};
    }
  }
  return std::nullopt;
}

}  // namespace slip::hw
