#include "engine/hardware/ur/ur_script_sender.h"

#include "engine/hardware/hardware_links.h"
#include "engine/hardware/net/tcp_stream.h"

namespace slip::hw {

void SendUrScript(const std::string& host, std::uint16_t port, const std::string& program, double timeout_s) {
  if (program.empty() || program.back() != '\n') {
    throw HardwareError("ur script " + host + ":" + std::to_string(port) + ": the program must end with a newline");
  }
  TcpStream stream = TcpStream::Connect(host, port, timeout_s);
  if (!stream.WriteAll(program.data(), program.size(), timeout_s)) {
    throw HardwareError(std::string("ur script: ") + stream.error());
  }
}

}  // namespace slip::hw
