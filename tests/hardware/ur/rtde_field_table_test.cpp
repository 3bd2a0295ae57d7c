#include "engine/hardware/ur/rtde_field_table.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace slip::hw {
namespace {

std::vector<std::string> Words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

void ExpectAllOutputs(const std::string& recipe) {
  for (const std::string& name : Words(recipe)) {
    const auto info = LookupRtdeField(name);
    ASSERT_TRUE(info) << name;
    EXPECT_TRUE(info->output) << name;
  }
}

TEST(RtdeFieldTableTest, TheBridgesFieldsHaveTheGuidesTypes) {
  EXPECT_EQ(LookupRtdeField("timestamp")->type, RtdeType::kDouble);
  EXPECT_EQ(LookupRtdeField("actual_q")->type, RtdeType::kVector6D);
  EXPECT_EQ(LookupRtdeField("actual_TCP_pose")->type, RtdeType::kVector6D);
  EXPECT_EQ(LookupRtdeField("robot_mode")->type, RtdeType::kInt32);
  EXPECT_EQ(LookupRtdeField("safety_mode")->type, RtdeType::kInt32);
  EXPECT_EQ(LookupRtdeField("runtime_state")->type, RtdeType::kUint32);
  EXPECT_EQ(LookupRtdeField("speed_scaling")->type, RtdeType::kDouble);
  EXPECT_EQ(LookupRtdeField("joint_mode")->type, RtdeType::kVector6Int32);
  EXPECT_EQ(LookupRtdeField("actual_tool_accelerometer")->type, RtdeType::kVector3D);
  EXPECT_EQ(LookupRtdeField("actual_digital_input_bits")->type, RtdeType::kUint64);
  EXPECT_EQ(LookupRtdeField("tool_output_mode")->type, RtdeType::kUint8);
}

TEST(RtdeFieldTableTest, RegistersByNameAndRange) {
  EXPECT_EQ(LookupRtdeField("input_int_register_24")->type, RtdeType::kInt32);
  EXPECT_EQ(LookupRtdeField("input_double_register_47")->type, RtdeType::kDouble);
  EXPECT_EQ(LookupRtdeField("input_bit_register_64")->type, RtdeType::kBool);
  EXPECT_EQ(LookupRtdeField("output_int_register_0")->type, RtdeType::kInt32);
  EXPECT_FALSE(LookupRtdeField("input_int_register_48"));
  EXPECT_FALSE(LookupRtdeField("input_int_register_024"));
  EXPECT_FALSE(LookupRtdeField("input_int_register_"));
  EXPECT_FALSE(LookupRtdeField("input_bit_register_63"));
  EXPECT_FALSE(LookupRtdeField("output_int_register_1x"));
  const auto ref = ParseRtdeRegister("input_double_register_29");
  ASSERT_TRUE(ref);
  EXPECT_EQ(ref->kind, RtdeRegisterKind::kInputDouble);
  EXPECT_EQ(ref->index, 29);
}

TEST(RtdeFieldTableTest, InputsAndOutputsAreSeparate) {
  EXPECT_TRUE(LookupRtdeField("input_int_register_0")->input);
  EXPECT_TRUE(LookupRtdeField("input_int_register_0")->output);  // registers can be read back
  EXPECT_FALSE(LookupRtdeField("output_int_register_0")->input);
  EXPECT_FALSE(LookupRtdeField("actual_q")->input);
  EXPECT_TRUE(LookupRtdeField("speed_slider_fraction")->input);
  EXPECT_FALSE(LookupRtdeField("speed_slider_fraction")->output);
  EXPECT_TRUE(LookupRtdeField("input_bit_registers0_to_31")->output);
}

TEST(RtdeFieldTableTest, UnknownIsNotFound) {
  EXPECT_FALSE(LookupRtdeField("actual_Q"));
  EXPECT_FALSE(LookupRtdeField(""));
  EXPECT_FALSE(LookupRtdeField("no_such_field"));
}

TEST(RtdeFieldTableTest, URCLsDefaultOutputRecipe) {
  ExpectAllOutputs(
      "timestamp actual_q actual_qd speed_scaling target_speed_fraction runtime_state actual_TCP_force "
      "actual_TCP_pose actual_digital_input_bits actual_digital_output_bits standard_analog_input0 "
      "standard_analog_input1 standard_analog_output0 standard_analog_output1 analog_io_types tool_mode "
      "tool_analog_input_types tool_analog_input0 tool_analog_input1 tool_output_voltage tool_output_current "
      "tool_temperature robot_mode safety_mode robot_status_bits safety_status_bits actual_current tcp_offset");
}

TEST(RtdeFieldTableTest, URCLsDefaultInputRecipe) {
  for (const std::string& name :
       Words("speed_slider_mask speed_slider_fraction standard_digital_output_mask standard_digital_output "
             "configurable_digital_output_mask configurable_digital_output tool_digital_output_mask "
             "tool_digital_output standard_analog_output_mask standard_analog_output_type "
             "standard_analog_output_0 standard_analog_output_1")) {
    ASSERT_TRUE(LookupRtdeField(name)) << name;
    EXPECT_TRUE(LookupRtdeField(name)->input) << name;
  }
}

TEST(RtdeFieldTableTest, UrRtdesReceiveRecipe) {
  ExpectAllOutputs(
      "timestamp target_q target_qd target_qdd target_current target_moment actual_q actual_qd actual_current "
      "joint_control_output actual_TCP_pose actual_TCP_speed actual_TCP_force target_TCP_pose target_TCP_speed "
      "actual_digital_input_bits joint_temperatures actual_execution_time robot_mode joint_mode safety_mode "
      "actual_tool_accelerometer speed_scaling target_speed_fraction actual_momentum actual_main_voltage "
      "actual_robot_voltage actual_robot_current actual_joint_voltage actual_digital_output_bits runtime_state "
      "standard_analog_input0 standard_analog_input1 standard_analog_output0 standard_analog_output1 "
      "robot_status_bits safety_status_bits payload payload_cog payload_inertia output_int_register_2 "
      "output_int_register_12 output_double_register_19");
}

TEST(RtdeFieldTableTest, UrPythonClientsRecordExample) {
  ExpectAllOutputs(
      "timestamp target_q target_qd target_qdd target_current target_moment actual_q actual_qd actual_current "
      "joint_control_output actual_TCP_pose actual_TCP_speed actual_TCP_force target_TCP_pose target_TCP_speed "
      "actual_digital_input_bits joint_temperatures actual_execution_time robot_mode joint_mode safety_status "
      "actual_tool_accelerometer speed_scaling target_speed_fraction actual_momentum actual_main_voltage "
      "actual_robot_voltage actual_robot_current actual_joint_voltage actual_digital_output_bits runtime_state "
      "joint_position_deviation_ratio payload payload_cog payload_inertia ft_raw_wrench script_control_line "
      "actual_current_window elbow_position elbow_velocity robot_status_bits safety_status_bits safety_mode "
      "io_current tool_mode tcp_force_scalar tcp_offset analog_io_types euromap67_input_bits "
      "euromap67_output_bits euromap67_24V_voltage euromap67_24V_current actual_configurable_digital_input_bits "
      "actual_configurable_digital_output_bits encoder0_raw encoder1_raw output_bit_registers0_to_31 "
      "output_bit_registers32_to_63 output_bit_register_64 output_bit_register_127 input_bit_register_100");
}

}  // namespace
}  // namespace slip::hw
