// A short seeded run of the fingertip fuzz target (fingertip_fuzz.cpp): encoded data sets and
// commands, random bytes and mutations, in every chunking. The target aborts on a breach.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "engine/hardware/fingertips/fingertip_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace slip::hw {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::vector<Bytes> Seeds() {
  TactileFrame f;
  for (int i = 0; i < kFrameTaxels; ++i) f.s[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(i * 1000);
  f.d = {-300, 300};
  std::uint8_t set[kFingertipSetBytes];
  EncodeFingertipDataSet(f, 0x58, set);
  std::uint8_t cmd[kFingertipMaxPacket];
  const std::uint8_t period = 1;
  const std::size_t n = EncodeFingertipPacket(0x58, &period, 1, cmd);
  const std::uint8_t other[] = {0x30, 1, 2, 3, 4, 5, 6, 0x60, 0, 9, 0x70, 1, 2, 0x24, 0, 1};
  std::uint8_t rec[kFingertipMaxPacket];
  const std::size_t m = EncodeFingertipPacket(0x58, other, sizeof(other), rec);
  return {Bytes(set, set + kFingertipSetBytes), Bytes(cmd, cmd + n), Bytes(rec, rec + m)};
}

Bytes Mutate(Bytes b, std::mt19937& rng, const std::vector<Bytes>& seeds) {
  std::uniform_int_distribution<int> op(0, 4), byte(0, 255);
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = b.empty() ? 0 : rng() % b.size();
    switch (op(rng)) {
      case 0: if (!b.empty()) b[at] = static_cast<std::uint8_t>(b[at] ^ (1u << (rng() % 8))); break;
      case 1: b.insert(b.begin() + static_cast<long>(at), static_cast<std::uint8_t>(rng() % 2 ? 0x9A : byte(rng))); break;
      case 2: if (!b.empty()) b.erase(b.begin() + static_cast<long>(at)); break;
      case 3: b.resize(at); break;
      default: {
        const Bytes& other = seeds[rng() % seeds.size()];
        b.insert(b.end(), other.begin(), other.end());
      }
    }
  }
  return b;
}

TEST(FingertipFuzzTest, SeededCorpusRunsWithoutABreach) {
  const std::vector<Bytes> seeds = Seeds();
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> byte(0, 255);
  int runs = 0;
  for (int i = 0; i < 20000; ++i) {
    Bytes input;
    input.push_back(static_cast<std::uint8_t>(byte(rng)));  // chunk size
    if (i % 3 == 0) {
      const std::size_t n = rng() % 400;
      for (std::size_t k = 0; k < n; ++k) input.push_back(static_cast<std::uint8_t>(byte(rng)));
    } else {
      const Bytes m = Mutate(seeds[rng() % seeds.size()], rng, seeds);
      input.insert(input.end(), m.begin(), m.end());
    }
    ASSERT_EQ(LLVMFuzzerTestOneInput(input.data(), input.size()), 0);
    ++runs;
  }
  EXPECT_EQ(runs, 20000);
}

}  // namespace
}  // namespace slip::hw
