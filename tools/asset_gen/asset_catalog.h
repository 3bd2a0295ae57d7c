#pragma once
// Every asset slip_asset_gen makes, in memory.

#include <vector>

#include "tools/asset_gen/asset_files.h"
#include "tools/asset_gen/object_assets.h"

namespace slip::asset_gen {

/// The complete generated tree (paths relative to assets/). Fills `objects` when given.
AssetFiles GenerateAllAssets(std::vector<ObjectSummary>* objects = nullptr);

}  // namespace slip::asset_gen
