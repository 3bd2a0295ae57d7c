#include "engine/hardware/robotiq/robotiq_register_codec.h"

#include <gtest/gtest.h>

#include <array>

namespace slip::hw {
namespace {

TEST(RobotiqRegisterCodecTest, CloseRequestPacksAsTheManualsFrame) {
  RobotiqGripperRequest r;
  r.r_act = 1;
  r.r_gto = 1;
  r.r_pr = 255;
  r.r_sp = 255;
  r.r_fr = 255;
  std::array<std::uint8_t, 6> b{};
  PackRobotiqRequest(r, b.data());
  EXPECT_EQ(b, (std::array<std::uint8_t, 6>{0x09, 0x00, 0x00, 0xFF, 0xFF, 0xFF}));
  std::array<std::uint16_t, 3> regs{};
  RobotiqBytesToRegisters(b.data(), 3, regs.data());
  EXPECT_EQ(regs, (std::array<std::uint16_t, 3>{0x0900, 0x00FF, 0xFFFF}));
  const RobotiqGripperRequest back = UnpackRobotiqRequest(b.data());
  EXPECT_EQ(back.r_act, 1);
  EXPECT_EQ(back.r_gto, 1);
  EXPECT_EQ(back.r_pr, 255);
  EXPECT_EQ(back.r_sp, 255);
  EXPECT_EQ(back.r_fr, 255);
}

TEST(RobotiqRegisterCodecTest, AutoReleaseBitsAndResetRequest) {
  RobotiqGripperRequest r;
  r.r_act = 0;
  r.r_gto = 0;
  std::array<std::uint8_t, 6> b{};
  PackRobotiqRequest(r, b.data());
  EXPECT_EQ(b, (std::array<std::uint8_t, 6>{}));
  r.r_act = 1;
  PackRobotiqRequest(r, b.data(), 1, 1);
  EXPECT_EQ(b[0], 0x31);
}

TEST(RobotiqRegisterCodecTest, StatusBytesOfTheManualsFrames) {
  // 0x11 activating, 0x31 activated, 0xB9 contact while closing, 0xF9 at position
  std::array<std::uint8_t, 6> b{0x11};
  EXPECT_EQ(UnpackRobotiqStatus(b.data()).g_sta, 1);
  b[0] = 0x31;
  EXPECT_EQ(UnpackRobotiqStatus(b.data()).g_sta, 3);
  EXPECT_EQ(UnpackRobotiqStatus(b.data()).g_gto, 0);
  b = {0xB9, 0x00, 0x00, 0xFF, 0xBD, 0x00};  // "grasped" reply of the manual
  RobotiqGripperStatus s = UnpackRobotiqStatus(b.data());
  EXPECT_EQ(s.g_act, 1);
  EXPECT_EQ(s.g_gto, 1);
  EXPECT_EQ(s.g_sta, 3);
  EXPECT_EQ(s.g_obj, static_cast<std::uint8_t>(GripperObjectStatus::kStoppedClosing));
  EXPECT_EQ(s.g_flt, 0);
  EXPECT_EQ(s.g_pr, 0xFF);
  EXPECT_EQ(s.g_po, 0xBD);
  std::array<std::uint8_t, 6> packed{};
  PackRobotiqStatus(s, packed.data());
  EXPECT_EQ(packed, b);
  b[0] = 0xF9;
  EXPECT_EQ(UnpackRobotiqStatus(b.data()).g_obj, static_cast<std::uint8_t>(GripperObjectStatus::kAtRequested));
}

TEST(RobotiqRegisterCodecTest, FaultByteAndCurrent) {
  RobotiqGripperStatus s;
  s.g_flt = 0x0B;
  std::array<std::uint8_t, 6> b{};
  PackRobotiqStatus(s, b.data(), 42);
  EXPECT_EQ(b[2], 0x0B);
  EXPECT_EQ(b[5], 42);
  b[2] = 0xA0;  // a controller fault in the high nibble still reads as a fault
  EXPECT_EQ(UnpackRobotiqStatus(b.data()).g_flt, 0xA0);
}

TEST(RobotiqRegisterCodecTest, RegistersAreHighByteFirst) {
  const std::uint16_t regs[2] = {0x1234, 0xABCD};
  std::uint8_t b[4];
  RobotiqRegistersToBytes(regs, 2, b);
  EXPECT_EQ(b[0], 0x12);
  EXPECT_EQ(b[1], 0x34);
  EXPECT_EQ(b[2], 0xAB);
  EXPECT_EQ(b[3], 0xCD);
}

}  // namespace
}  // namespace slip::hw
