#include "engine/hardware/robotiq/gripper_register_bank.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace slip::hw {
namespace {

TEST(GripperRegisterBankTest, StartsAsAGripperAfterPowerUp) {
  GripperRegisterBank bank;
  const GripperBlock status = bank.ReadStatusBytes();
  EXPECT_EQ(status, GripperBlock{});  // gACT 0, gSTA 0
  EXPECT_EQ(bank.RequestBytes(), GripperBlock{});
  EXPECT_EQ(bank.request_writes(), 0u);
  EXPECT_EQ(bank.status_reads(), 1u);
}

TEST(GripperRegisterBankTest, WritesPastTheBlockAreIgnoredAndCounted) {
  GripperRegisterBank bank;
  const std::uint8_t bytes[4] = {1, 2, 3, 4};
  bank.WriteRequestBytes(14, bytes, 4);
  const GripperBlock r = bank.RequestBytes();
  EXPECT_EQ(r[14], 1);
  EXPECT_EQ(r[15], 2);
  EXPECT_EQ(bank.request_writes(), 1u);
  EXPECT_FALSE(bank.EditRequestBytes([](GripperBlock& b) {
    b[0] = 0xFF;
    return false;  // dropped: nothing changes, nothing counted
  }));
  EXPECT_EQ(bank.RequestBytes()[0], 0);
  EXPECT_EQ(bank.request_writes(), 1u);
}

TEST(GripperRegisterBankTest, ConcurrentEditsAreNotLost) {
  GripperRegisterBank bank;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) {
        bank.EditRequestBytes([](GripperBlock& b) {
          const int v = b[6] << 8 | b[7];
          b[6] = static_cast<std::uint8_t>((v + 1) >> 8);
          b[7] = static_cast<std::uint8_t>((v + 1) & 0xFF);
          return true;
        });
      }
    });
  }
  for (auto& t : threads) t.join();
  const GripperBlock r = bank.RequestBytes();
  EXPECT_EQ(r[6] << 8 | r[7], 4000);
  EXPECT_EQ(bank.request_writes(), 4000u);
}

TEST(GripperRegisterBankTest, StatusAndRequestDecode) {
  GripperRegisterBank bank;
  RobotiqGripperStatus s;
  s.g_po = 77;
  bank.SetStatus(s, 9);
  const GripperBlock b = bank.ReadStatusBytes();
  EXPECT_EQ(b[4], 77);
  EXPECT_EQ(b[5], 9);
  const std::uint8_t req[6] = {0x09, 0, 0, 120, 30, 40};
  bank.WriteRequestBytes(0, req, 6);
  EXPECT_EQ(bank.Request().r_pr, 120);
  EXPECT_EQ(bank.Request().r_fr, 40);
}

}  // namespace
}  // namespace slip::hw
