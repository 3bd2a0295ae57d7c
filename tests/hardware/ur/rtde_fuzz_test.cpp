// The RTDE fuzz target's function over a seeded corpus: valid packages of every type, then random
// mutations of them (bit flips, truncations, spliced sizes), in every chunking.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "engine/hardware/ur/rtde_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace slip::hw {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::vector<Bytes> Seeds() {
  std::vector<Bytes> seeds;
  Bytes b;
  EncodeRequestProtocolVersion(b, 2);
  seeds.push_back(b);
  EncodeAccepted(b, RtdePackageType::kRequestProtocolVersion, true);
  seeds.push_back(b);
  EncodeGetUrControlVersion(b);
  seeds.push_back(b);
  EncodeControllerVersion(b, {3, 15, 8, 106339});
  seeds.push_back(b);
  EncodeTextMessage(b, {"SafetySetup has not been confirmed yet", "Controller", 2});
  seeds.push_back(b);
  EncodeTextMessageV1(b, {"v1 text", "", 1});
  seeds.push_back(b);
  EncodeSetupOutputs(b, 2, {125.0, {"timestamp", "actual_q", "actual_qd", "target_q", "actual_TCP_pose",
                                    "robot_mode", "safety_mode", "runtime_state", "speed_scaling",
                                    "output_int_register_24"}});
  seeds.push_back(b);
  EncodeSetupOutputs(b, 1, {0.0, {"timestamp", "no_such"}});
  seeds.push_back(b);
  EncodeSetupInputs(b, {"input_int_register_24", "input_int_register_25", "input_double_register_24"});
  seeds.push_back(b);
  EncodeSetupReply(b, RtdePackageType::kSetupInputs, true, {1, {"INT32", "IN_USE", "NOT_FOUND"}});
  seeds.push_back(b);
  EncodeEmpty(b, RtdePackageType::kStart);
  seeds.push_back(b);
  EncodeAccepted(b, RtdePackageType::kPause, true);
  seeds.push_back(b);
  RtdeWriter w(b, RtdePackageType::kDataPackage);
  w.U8(1);
  w.F64(42.0);
  for (int i = 0; i < 24; ++i) w.F64(0.1 * i);
  w.I32(7);
  w.I32(1);
  w.U32(2);
  w.F64(1.0);
  w.I32(1);
  w.Finish();
  seeds.push_back(b);
  return seeds;
}

TEST(RtdeFuzzTest, SeedsInEveryChunkingAndBothProtocols) {
  const std::vector<Bytes> seeds = Seeds();
  Bytes all;
  for (const Bytes& s : seeds) all.insert(all.end(), s.begin(), s.end());
  for (int mode = 0; mode < 256; ++mode) {
    Bytes input{static_cast<std::uint8_t>(mode)};
    input.insert(input.end(), all.begin(), all.end());
    EXPECT_EQ(LLVMFuzzerTestOneInput(input.data(), input.size()), 0);
  }
}

TEST(RtdeFuzzTest, RandomMutationsOfTheSeeds) {
  const std::vector<Bytes> seeds = Seeds();
  std::mt19937 rng(20180521);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int round = 0; round < 20000; ++round) {
    Bytes input{static_cast<std::uint8_t>(byte(rng))};
    const int packages = 1 + round % 4;
    for (int k = 0; k < packages; ++k) {
      const Bytes& s = seeds[static_cast<std::size_t>(rng() % seeds.size())];
      input.insert(input.end(), s.begin(), s.end());
    }
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && input.size() > 1; ++e) {
      const std::size_t at = 1 + rng() % (input.size() - 1);
      switch (rng() % 4) {
        case 0: input[at] = static_cast<std::uint8_t>(byte(rng)); break;
        case 1: input[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
        case 2: input.resize(at); break;
        case 3: input.insert(input.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(byte(rng))); break;
      }
    }
    ASSERT_EQ(LLVMFuzzerTestOneInput(input.data(), input.size()), 0);
  }
}

TEST(RtdeFuzzTest, PureNoise) {
  std::mt19937 rng(7);
  for (int round = 0; round < 5000; ++round) {
    Bytes input(static_cast<std::size_t>(rng() % 300));
    for (auto& b : input) b = static_cast<std::uint8_t>(rng());
    ASSERT_EQ(LLVMFuzzerTestOneInput(input.data(), input.size()), 0);
  }
}

}  // namespace
}  // namespace slip::hw
