#include "engine/hardware/ur/rtde_client.h"

#include <chrono>
#include <cstdio>
#include <cstring>

#include "engine/hardware/hardware_links.h"

namespace slip::hw {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsLeft(Clock::time_point deadline) {
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}

}  // namespace

RtdeClient::RtdeClient(std::function<void(const char*)> log) : log_(std::move(log)) { out_.reserve(4096); }

std::string RtdeClient::where() const { return "rtde " + host_ + ":" + std::to_string(port_); }

void RtdeClient::Connect(const std::string& host, std::uint16_t port, double timeout_s) {
  host_ = host;
  port_ = port;
  timeout_s_ = timeout_s;
  reframer_.Reset();
  stream_ = TcpStream::Connect(host, port, timeout_s);
  for (std::uint16_t version : {std::uint16_t{2}, std::uint16_t{1}}) {
    EncodeRequestProtocolVersion(out_, version);
    const RtdePackage reply = Request(out_, RtdePackageType::kRequestProtocolVersion, timeout_s);
    bool accepted = false;
    try {
      accepted = DecodeAccepted(reply);
    } catch (const RtdeError& e) {
      throw HardwareError(where() + ": " + e.what());
    }
    if (accepted) {
      protocol_ = version;
      return;
    }
  }
  throw HardwareError(where() + ": the controller accepts neither RTDE protocol version 2 nor 1");
}

void RtdeClient::Close() noexcept { stream_.Close(); }

RtdePackage RtdeClient::Request(std::vector<std::uint8_t>& request, RtdePackageType reply, double timeout_s) {
  if (!stream_.WriteAll(request.data(), request.size(), timeout_s)) throw HardwareError(stream_.error());
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  while (true) {
    RtdePackage p;
    const RtdeReframer::Next next = reframer_.Pop(p);
    if (next == RtdeReframer::Next::kError) throw HardwareError(where() + ": " + reframer_.error());
    if (next == RtdeReframer::Next::kPackage) {
      if (p.type == reply) return p;
      if (p.type == RtdePackageType::kTextMessage) HandleText(p);
      continue;
    }
    const double left = SecondsLeft(deadline);
    if (left <= 0.0) {
      throw HardwareError(where() + ": no reply to " + std::string(1, static_cast<char>(request[2])) + " within " +
                          std::to_string(timeout_s) + " s");
    }
    const std::ptrdiff_t n = stream_.ReadSome(reframer_.space(), reframer_.space_size(), left);
    if (n < 0) throw HardwareError(stream_.error());
    reframer_.Commit(static_cast<std::size_t>(n));
  }
}

RtdeControllerVersion RtdeClient::GetControllerVersion() {
  EncodeGetUrControlVersion(out_);
  const RtdePackage p = Request(out_, RtdePackageType::kGetUrControlVersion, timeout_s_);
  try {
    return DecodeControllerVersion(p);
  } catch (const RtdeError& e) {
    throw HardwareError(where() + ": " + e.what());
  }
}

namespace {

std::string Refused(const std::vector<std::string>& names, const std::vector<std::string>& types,
                    std::string_view marker) {
  std::string list;
  for (std::size_t i = 0; i < names.size() && i < types.size(); ++i) {
    if (types[i] == marker) list += (list.empty() ? "" : ", ") + names[i];
  }
  return list;
}

RtdeRecipe CheckReply(const std::string& where, const char* what, const std::vector<std::string>& names,
                      const RtdeSetupReply& reply) {
  if (reply.types.size() != names.size()) {
    throw HardwareError(where + ": " + what + ": " + std::to_string(reply.types.size()) + " types for " +
                        std::to_string(names.size()) + " fields");
  }
  const std::string not_found = Refused(names, reply.types, kRtdeNotFound);
  if (!not_found.empty()) throw HardwareError(where + ": " + what + ": fields NOT_FOUND: " + not_found);
  const std::string in_use = Refused(names, reply.types, kRtdeInUse);
  if (!in_use.empty()) {
    throw HardwareError(where + ": " + what + ": fields IN_USE (another client or a fieldbus holds them): " + in_use);
  }
  RtdeRecipe recipe;
  recipe.id = reply.recipe_id;
  recipe.names = names;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto type = ParseRtdeType(reply.types[i]);
    if (!type) throw HardwareError(where + ": " + what + ": unknown type '" + reply.types[i] + "' for " + names[i]);
    recipe.types.push_back(*type);
  }
  return recipe;
}

}  // namespace

const RtdeRecipe& RtdeClient::SetupOutputs(const std::vector<std::string>& names, double frequency_hz) {
  EncodeSetupOutputs(out_, protocol_, RtdeSetupOutputs{frequency_hz, names});
  const RtdePackage p = Request(out_, RtdePackageType::kSetupOutputs, timeout_s_);
  try {
    outputs_ = CheckReply(where(), "output recipe", names, DecodeSetupReply(p, protocol_ >= 2));
  } catch (const RtdeError& e) {
    throw HardwareError(where() + ": " + e.what());
  }
  return outputs_;
}

const RtdeRecipe& RtdeClient::SetupInputs(const std::vector<std::string>& names) {
  EncodeSetupInputs(out_, names);
  const RtdePackage p = Request(out_, RtdePackageType::kSetupInputs, timeout_s_);
  try {
    inputs_.push_back(CheckReply(where(), "input recipe", names, DecodeSetupReply(p, true)));
  } catch (const RtdeError& e) {
    throw HardwareError(where() + ": " + e.what());
  }
  if (inputs_.back().id == 0) throw HardwareError(where() + ": input recipe refused (id 0)");
  return inputs_.back();
}

void RtdeClient::Start() {
  EncodeEmpty(out_, RtdePackageType::kStart);
  const RtdePackage p = Request(out_, RtdePackageType::kStart, timeout_s_);
  bool ok = false;
  try {
    ok = DecodeAccepted(p);
  } catch (const RtdeError& e) {
    throw HardwareError(where() + ": " + e.what());
  }
  if (!ok) throw HardwareError(where() + ": the controller refused to start the RTDE streams");
}

void RtdeClient::Pause() {
  EncodeEmpty(out_, RtdePackageType::kPause);
  Request(out_, RtdePackageType::kPause, timeout_s_);
}

void RtdeClient::HandleText(const RtdePackage& p) noexcept {
  const char* text = "";
  int length = 0;
  int level = 3;
  if (protocol_ >= 2) {
    if (p.payload_size >= 1 && p.payload[0] + 1u <= p.payload_size) {
      length = p.payload[0];
      text = reinterpret_cast<const char*>(p.payload + 1);
      if (p.payload_size >= 1u + length + 1u) {
        const std::size_t src = p.payload[1 + length];
        if (p.payload_size == 1u + length + 1u + src + 1u) level = p.payload[p.payload_size - 1];
      }
    }
  } else if (p.payload_size >= 1) {
    level = p.payload[0];
    text = reinterpret_cast<const char*>(p.payload + 1);
    length = static_cast<int>(p.payload_size - 1);
  }
  static const char* const kLevels[] = {"exception", "error", "warning", "info"};
  std::snprintf(line_, sizeof(line_), "rtde %s:%u: robot says (%s): %.*s", host_.c_str(), port_,
                level >= 0 && level <= 3 ? kLevels[level] : "?", length, text);
  if (log_) {
    log_(line_);
  } else {
    std::fprintf(stderr, "%s\n", line_);
  }
}

bool RtdeClient::Fail(const char* problem, const char* detail) noexcept {
  std::snprintf(error_, sizeof(error_), "rtde %s:%u: %s%s%s", host_.c_str(), port_, problem, detail[0] ? ": " : "",
                detail);
  return false;
}

RtdeClient::Receive RtdeClient::ReceiveData(double* values, double timeout_s) noexcept {
  error_[0] = '\0';
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const std::size_t offset = protocol_ >= 2 ? 1 : 0;
  const std::size_t expected = offset + outputs_.values_size();
  while (true) {
    RtdePackage latest;
    bool have = false;
    RtdePackage p;
    RtdeReframer::Next next;
    while ((next = reframer_.Pop(p)) == RtdeReframer::Next::kPackage) {
      if (p.type == RtdePackageType::kDataPackage) {
        // every package is checked, also one a newer package in the same read replaces
        if (p.payload_size != expected) {
          char detail[96];
          std::snprintf(detail, sizeof(detail), "%zu bytes, the output recipe needs %zu", p.payload_size, expected);
          Fail("data package of the wrong size", detail);
          return Receive::kFailed;
        }
        if (offset == 1 && p.payload[0] != outputs_.id) {
          Fail("data package for another recipe id", "");
          return Receive::kFailed;
        }
        latest = p;
        have = true;
      } else if (p.type == RtdePackageType::kTextMessage) {
        HandleText(p);
      }
    }
    if (next == RtdeReframer::Next::kError) {
      Fail(reframer_.error(), "");
      return Receive::kFailed;
    }
    if (have) {
      RtdeReader r(latest.payload + offset, latest.payload_size - offset);
      for (std::size_t i = 0; i < outputs_.types.size(); ++i) r.Value(outputs_.types[i], values + 6 * i);
      return Receive::kData;
    }
    const double left = SecondsLeft(deadline);
    if (left <= 0.0) {
      std::snprintf(error_, sizeof(error_), "rtde %s:%u: no data package within %.3f s", host_.c_str(), port_,
                    timeout_s);
      return Receive::kTimeout;
    }
    const std::ptrdiff_t n = stream_.ReadSome(reframer_.space(), reframer_.space_size(), left);
    if (n < 0) {
      std::snprintf(error_, sizeof(error_), "%s", stream_.error());
      return Receive::kFailed;
    }
    reframer_.Commit(static_cast<std::size_t>(n));
  }
}

bool RtdeClient::SendInputs(std::size_t index, const double* values) noexcept {
  error_[0] = '\0';
  if (index >= inputs_.size()) return Fail("no such input recipe", "");
  const RtdeRecipe& recipe = inputs_[index];
  RtdeWriter w(out_, RtdePackageType::kDataPackage);
  w.U8(recipe.id);
  for (std::size_t i = 0; i < recipe.types.size(); ++i) w.Value(recipe.types[i], values + 6 * i);
  w.Finish();
  if (!stream_.WriteAll(out_.data(), out_.size(), 0.1)) {
    std::snprintf(error_, sizeof(error_), "%s", stream_.error());
    return false;
  }
  return true;
}

}  // namespace slip::hw
