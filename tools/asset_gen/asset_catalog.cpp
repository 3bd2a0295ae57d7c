#include "tools/asset_gen/asset_catalog.h"

#include "tools/asset_gen/gripper_asset.h"
#include "tools/asset_gen/ur5_asset.h"

namespace slip::asset_gen {

AssetFiles GenerateAllAssets(std::vector<ObjectSummary>* objects) {
  AssetFiles files;
  AddUr5Asset(files);
  AddGripperAsset(files);
  std::vector<ObjectSummary> summaries = AddObjectAssets(files);
  if (objects) *objects = std::move(summaries);
  return files;
}

}  // namespace slip::asset_gen
