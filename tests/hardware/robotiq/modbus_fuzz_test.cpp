// A short seeded run of the Modbus fuzz target (modbus_fuzz.cpp): the manual's frames, random
// bytes and mutations of the frames, in every chunking. The target aborts on a protocol breach.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace slip::hw {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::vector<Bytes> Seeds() {
  return {
      {0x09, 0x10, 0x03, 0xE8, 0x00, 0x03, 0x06, 0x09, 0x00, 0x00, 0xFF, 0xFF, 0xFF, 0x42, 0x29},
      {0x09, 0x10, 0x03, 0xE8, 0x00, 0x03, 0x06, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x73, 0x30},
      {0x09, 0x03, 0x07, 0xD0, 0x00, 0x03, 0x04, 0x0E},
      {0x09, 0x04, 0x07, 0xD0, 0x00, 0x03, 0xB1, 0xCE},
  };
}

Bytes Mutate(Bytes b, std::mt19937& rng) {
  std::uniform_int_distribution<int> op(0, 4), byte(0, 255);
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = b.empty() ? 0 : rng() % b.size();
    switch (op(rng)) {
      case 0: if (!b.empty()) b[at] = static_cast<std::uint8_t>(b[at] ^ (1u << (rng() % 8))); break;
      case 1: b.insert(b.begin() + static_cast<long>(at), static_cast<std::uint8_t>(byte(rng))); break;
      case 2: if (!b.empty()) b.erase(b.begin() + static_cast<long>(at)); break;
      case 3: b.resize(at); break;
      default: {
        const Bytes other = Seeds()[rng() % Seeds().size()];
        b.insert(b.end(), other.begin(), other.end());
      }
    }
  }
  return b;
}

TEST(ModbusFuzzTest, SeededCorpusRunsWithoutABreach) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> byte(0, 255);
  int runs = 0;
  for (int i = 0; i < 20000; ++i) {
    Bytes input;
    input.push_back(static_cast<std::uint8_t>(byte(rng)));  // chunk size
    if (i % 3 == 0) {
      const std::size_t n = rng() % 300;
      for (std::size_t k = 0; k < n; ++k) input.push_back(static_cast<std::uint8_t>(byte(rng)));
    } else {
      Bytes m = Mutate(Seeds()[rng() % Seeds().size()], rng);
      if (i % 3 == 2) {
        const Bytes more = Mutate(Seeds()[rng() % Seeds().size()], rng);
        m.insert(m.end(), more.begin(), more.end());
      }
      input.insert(input.end(), m.begin(), m.end());
    }
    ASSERT_EQ(LLVMFuzzerTestOneInput(input.data(), input.size()), 0);
    ++runs;
  }
  EXPECT_EQ(runs, 20000);
}

}  // namespace
}  // namespace slip::hw
