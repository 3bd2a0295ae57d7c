// Writes a synthetic demonstrations file of any size for the streaming-training memory test
// (dpm_stream_memory_test.sh): random tactile frames about a per-demo baseline and label angles that
// ramp from near upright past 180 deg, like collected demos, without the simulator.
//   slip_dpm_synthetic_dataset OUT.h5 DEMOS FRAMES [SEED]
// FRAMES is the mean length; each demo draws its own within +-30 %.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_dataset_file.h"
#include "engine/dpm/draw_stream.h"

namespace {

slip::DpmDemonstration Demo(int k, int mean_frames, slip::DrawStream& rng) {
  slip::DpmDemonstration d;
  d.object = k % 2 ? "train_b" : "train_a";
  d.seed = rng.Next();
  const int frames = static_cast<int>(mean_frames * (0.7 + 0.6 * rng.Unit()));
  for (int i = 0; i < slip::kFrameTaxels; ++i) d.baseline[i] = static_cast<uint16_t>(900 + rng.Next() % 200);
  const double from = 0.05 + 0.2 * rng.Unit(), to = 2.5 + 0.8 * rng.Unit();
  d.static_frames.resize(frames);
  d.dynamic_frames.resize(frames);
  for (int t = 0; t < frames; ++t) {
    const double a = from + (to - from) * t / std::max(1, frames - 1);
    for (int i = 0; i < slip::kFrameTaxels; ++i)
      d.static_frames[t][i] = static_cast<uint16_t>(d.baseline[i] + rng.Next() % 400);
    for (int p = 0; p < slip::kTactilePads; ++p) d.dynamic_frames[t][p] = static_cast<int16_t>(rng.Next() % 2000) - 1000;
    d.label_angle.push_back(a);
    d.true_angle.push_back(a + 0.01 * (rng.Unit() - 0.5));
    d.time.push_back(0.01 * (t + 1));
  }
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::fprintf(stderr, "usage: %s OUT.h5 DEMOS FRAMES [SEED]\n", argv[0]);
    return 2;
  }
  const int demos = std::atoi(argv[2]), frames = std::atoi(argv[3]);
  if (demos < 1 || frames < 30) {
    std::fprintf(stderr, "%s: DEMOS must be >= 1 and FRAMES >= 30\n", argv[0]);
    return 2;
  }
  const uint64_t seed = argc == 5 ? std::strtoull(argv[4], nullptr, 10) : 1u;
  slip::DrawStream rng(seed);
  // demo by demo: a file far larger than memory can be written
  try {
    slip::DpmDatasetWriter writer(argv[1], {100.0, seed});
    for (int k = 0; k < demos; ++k) writer.Append(Demo(k, frames, rng));
    writer.Finish();
  } catch (const slip::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
