// Writes a DPM plain weight file for the bridge's end-to-end test when no trained model is at hand:
// zero weights with output biases, so v[k] = 0.5 + 0.05 k rad whatever the frames (the same decision
// on the bridge and in the direct run).
#include <cstdio>
#include <exception>

#include "engine/dpm/dpm_weight_file.h"
#include "tests/controllers/test_dpm_models.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.weights.json\n", argv[0]);
    return 2;
  }
  try {
    slip::WriteDpmWeightFile(argv[1], *slip::testing::MakeRampDpmModel());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
