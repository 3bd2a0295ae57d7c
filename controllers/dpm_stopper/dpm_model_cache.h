#pragma once
// Loaded DPM models shared by every controller that names the same file (evaluation trials run in
// parallel and must not each read the model), plus models registered in memory under a name
// (tests, or a model trained in the same process). Thread-safe.

#include <memory>
#include <string>

namespace slip {

class DpmModel;

/// The model for `path`: a name registered with RegisterDpmModel, else the file, loaded once
/// (reloaded when its size or modification time changed). Throws ConfigError like LoadDpmModel.
std::shared_ptr<const DpmModel> SharedDpmModel(const std::string& path);

/// Makes `model` available under `name` (e.g. "memory:test") to SharedDpmModel.
void RegisterDpmModel(const std::string& name, std::shared_ptr<const DpmModel> model);

}  // namespace slip
