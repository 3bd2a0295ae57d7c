#pragma once
// Sends a URScript program to the controller's primary (30001) or secondary (30002) interface: the
// controller runs a program that arrives there at once (replacing a running one).

#include <cstdint>
#include <string>

namespace slip::hw {

/// Connects, writes `program` (which must end with '\n') and closes. Throws HardwareError.
void SendUrScript(const std::string& host, std::uint16_t port, const std::string& program, double timeout_s);

}  // namespace slip::hw
