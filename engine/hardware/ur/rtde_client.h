#pragma once
// The client's side of RTDE for UrArmLink: the setup exchange (protocol v2 with a v1 fallback,
// controller version, output and input recipes, start), then data packages in and input packages out
// on the caller's thread, allocation-free. While it waits for a setup reply it skips data packages and
// logs text messages, as UR's own client does.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/hardware/net/tcp_stream.h"
#include "engine/hardware/ur/rtde_protocol.h"

namespace slip::hw {

class RtdeClient {
 public:
  /// `log` gets the robot's text messages ("rtde HOST:PORT: robot says (error): ..."); empty = stderr.
  explicit RtdeClient(std::function<void(const char* line)> log = {});

  /// Connects and negotiates the protocol (V 2, else V 1). Throws HardwareError.
  void Connect(const std::string& host, std::uint16_t port, double timeout_s);
  void Close() noexcept;

  RtdeControllerVersion GetControllerVersion();
  /// Sets up the output recipe; NOT_FOUND for any field -> HardwareError naming the fields.
  /// `frequency_hz` is sent in v2 only.
  const RtdeRecipe& SetupOutputs(const std::vector<std::string>& names, double frequency_hz);
  /// Sets up an input recipe; NOT_FOUND or IN_USE -> HardwareError naming the fields.
  const RtdeRecipe& SetupInputs(const std::vector<std::string>& names);
  void Start();
  void Pause();

  enum class Receive { kData, kTimeout, kFailed };
  /// Waits up to `timeout_s` [s] for the next data package of the output recipe and decodes it into
  /// `values` (six slots per field, in recipe order). kFailed: error() says why.
  Receive ReceiveData(double* values, double timeout_s) noexcept;
  /// Sends one input data package of input recipe `index` (in SetupInputs order) from `values` (six
  /// slots per field).
  bool SendInputs(std::size_t index, const double* values) noexcept;

  int protocol() const noexcept { return protocol_; }
  const RtdeRecipe& outputs() const noexcept { return outputs_; }
  const char* error() const noexcept { return error_; }
  std::string where() const;

 private:
  RtdePackage Request(std::vector<std::uint8_t>& request, RtdePackageType reply, double timeout_s);
  void HandleText(const RtdePackage& p) noexcept;
  bool Fail(const char* problem, const char* detail) noexcept;

  std::function<void(const char*)> log_;
  TcpStream stream_;
  std::string host_;
  std::uint16_t port_ = 0;
  double timeout_s_ = 2.0;
  RtdeReframer reframer_;
  int protocol_ = 2;
  RtdeRecipe outputs_;
  std::vector<RtdeRecipe> inputs_;
  std::vector<std::uint8_t> out_;
  char error_[200] = {};
  char line_[400] = {};
};

}  // namespace slip::hw
