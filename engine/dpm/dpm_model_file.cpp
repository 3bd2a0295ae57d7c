#include "engine/core/config_error.h"
#include "engine/dpm/dpm_predictor.h"

namespace slip {

std::shared_ptr<const DpmModel> LoadDpmModel(const std::string& path) {
  throw ConfigError(path + ": DPM model files are not readable yet");
}

}  // namespace slip
