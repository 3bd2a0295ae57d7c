#include "engine/dpm/dpm_dataset_index.h"

namespace slip {

DpmDatasetIndex DpmIndexOf(const DpmDataset& dataset) {
  DpmDatasetIndex index;
  index.frame_rate_hz = dataset.frame_rate_hz;
  index.collect_seed = dataset.collect_seed;
  index.demos.reserve(dataset.demos.size());
  for (const DpmDemonstration& d : dataset.demos) index.demos.push_back({d.object, d.label_angle});
  return index;
}

}  // namespace slip
