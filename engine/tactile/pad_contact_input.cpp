#include "engine/tactile/pad_contact_input.h"

#include <limits>

namespace slip {

PadContactInput PadContactInput::NoContact() {
  PadContactInput in;
  in.gap.fill(std::numeric_limits<double>::infinity());
  return in;
}

}  // namespace slip
