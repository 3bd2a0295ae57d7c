#include "engine/core/robot_interface.h"

namespace slip {

const char* IoStatusName(IoStatus status) noexcept {
  switch (status) {
    case IoStatus::kOk:
      return "ok";
    case IoStatus::kFinished:
      return "finished";
    case IoStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

}  // namespace slip
