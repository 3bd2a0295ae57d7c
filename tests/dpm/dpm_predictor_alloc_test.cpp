// Push / Predict / Belief never allocate: counts malloc calls (glibc: this executable's malloc interposes
// the C library's, and operator new goes through it) while the predictor runs.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "engine/dpm/dpm_predictor.h"
#include "engine/dpm/dpm_weight_file.h"
#include "tests/dpm/dpm_test_data.h"
#include "tests/support/temp_dir.h"

extern "C" void* __libc_malloc(size_t size);
extern "C" void* __libc_calloc(size_t n, size_t size);
extern "C" void* __libc_realloc(void* p, size_t size);

namespace {
std::atomic<bool> counting{false};
std::atomic<int> allocations{0};
}  // namespace

extern "C" void* malloc(size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}
extern "C" void* calloc(size_t n, size_t size) {
  if (counting) ++allocations;
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, size_t size) {
  if (counting) ++allocations;
  return __libc_realloc(p, size);
}

namespace slip {
namespace {

TEST(DpmPredictorAlloc, CyclicCallsDoNotAllocate) {
  testing::TempDir dir;
  WriteDpmWeightFile(dir.Path("m.weights.json"), testing::RandomModel(DpmArchitecture{}));
  DpmPredictor p(LoadDpmModel(dir.Path("m.weights.json")));
  const DpmDemonstration d = testing::RampDemo("a", 40, 0.2, 2.0, 4);
  p.Reset(d.BaselineFrame());
  // the counter itself works
  counting = true;
  void* probe = std::malloc(16);
  counting = false;
  std::free(probe);
  ASSERT_EQ(allocations.exchange(0), 1);

  double sink = 0.0;
  counting = true;
  for (int t = 0; t < 30; ++t) {
    p.Push(d.Frame(t));
    if (!p.Ready()) continue;
    sink += p.Predict()[19];
    sink += p.Belief(500, static_cast<uint64_t>(t)).sigma[19];
    sink += p.Belief(DpmPredictor::kMaxPasses, 1).mean[0];
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace slip
