#include "engine/hardware/robotiq/robotiq_urcap_link.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <utility>

namespace slip::hw {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kActivationPollS = 0.05;

Clock::time_point After(double s) noexcept {
  return Clock::now() + std::chrono::microseconds(static_cast<long long>(s * 1e6));
}

double Left(Clock::time_point deadline) noexcept {
  const double s = std::chrono::duration<double>(deadline - Clock::now()).count();
  return s > 0.0 ? s : 0.0;
}

}  // namespace

RobotiqUrcapLink::RobotiqUrcapLink(RobotiqUrcapLinkConfig config) : config_(std::move(config)) {}

RobotiqUrcapLink::~RobotiqUrcapLink() { Disconnect(); }

void RobotiqUrcapLink::Fail(const char* what, const char* why) noexcept {
  failed_ = true;
  std::snprintf(reason_.data(), reason_.size(), "gripper urcap %s:%d: %s: %s", config_.host.c_str(), config_.port,
                what, why);
}

bool RobotiqUrcapLink::SendAndAwaitAck(const char* line, std::size_t size, const char* what) noexcept {
  if (!stream_.WriteAll(line, size, config_.timeout_s)) {
    Fail(what, stream_.error());
    return false;
  }
  const auto deadline = After(config_.timeout_s);
  char got[3];
  std::size_t have = 0;
  while (have < sizeof(got)) {
    char buf[3];
    const std::ptrdiff_t n = stream_.ReadSome(buf, sizeof(buf) - have, Left(deadline));
    if (n < 0) {
      Fail(what, stream_.error()[0] != '\0' ? stream_.error() : "connection closed");
      return false;
    }
    if (n == 0) {
      Fail(what, "no ack within the timeout");
      return false;
    }
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      // a newline after an earlier ack (some URCap versions send one) is not part of this one
      if (have == 0 && (buf[i] == '\n' || buf[i] == '\r')) continue;
      got[have++] = buf[i];
    }
  }
  if (std::memcmp(got, "ack", 3) != 0) {
    char why[48];
    std::snprintf(why, sizeof(why), "expected 'ack', got '%.3s'", got);
    Fail(what, why);
    return false;
  }
  return true;
}

void RobotiqUrcapLink::Connect() {
  Disconnect();
  const std::string where = "gripper urcap " + config_.host + ":" + std::to_string(config_.port) + ": ";
  if (config_.port <= 0 || config_.port > 65535) throw HardwareError(where + "port outside 1..65535");
  try {
    stream_ = TcpStream::Connect(config_.host, static_cast<std::uint16_t>(config_.port), config_.timeout_s);
  } catch (const HardwareError& e) {
    throw HardwareError(where + e.what());
  }
  failed_ = false;
  reason_[0] = '\0';
  splitter_.Clear();
  auto give_up = [&]() {
    const std::string why = reason_.data();
    Disconnect();
    throw HardwareError(why);
  };
  RobotiqGripperStatus status;
  if (!ReadStatus(status)) give_up();
  if (status.g_act == 1 && status.g_sta == 3) return;
  // activation: reset (ACT 0, ATR 0), then ACT 1; the fingers run their full stroke once
  static constexpr char kReset[] = "SET ACT 0 ATR 0\n";
  static constexpr char kActivate[] = "SET ACT 1\n";
  if (!SendAndAwaitAck(kReset, sizeof(kReset) - 1, "reset") ||
      !SendAndAwaitAck(kActivate, sizeof(kActivate) - 1, "activate")) {
    give_up();
  }
  const auto deadline = After(config_.activation_timeout_s);
  while (ReadStatus(status)) {
    if (status.g_act == 1 && status.g_sta == 3) return;
    if (Clock::now() >= deadline) {
      char msg[160];
      std::snprintf(msg, sizeof(msg), "activation did not complete within %.1f s (STA %u, FLT %u)",
                    config_.activation_timeout_s, unsigned{status.g_sta}, unsigned{status.g_flt});
      Disconnect();
      throw HardwareError(where + msg);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(kActivationPollS));
  }
  give_up();
}

void RobotiqUrcapLink::Disconnect() noexcept { stream_.Close(); }

bool RobotiqUrcapLink::WriteRequest(const RobotiqGripperRequest& request) noexcept {
  if (failed_) return false;
  if (!stream_.is_open()) {
    std::snprintf(reason_.data(), reason_.size(), "gripper urcap %s:%d: not connected", config_.host.c_str(),
                  config_.port);
    return false;
  }
  char line[64];
  const std::size_t n = FormatUrcapSet(request, line, sizeof(line));
  return SendAndAwaitAck(line, n, "write request");
}

bool RobotiqUrcapLink::ReadStatus(RobotiqGripperStatus& out) noexcept {
  if (failed_) return false;
  if (!stream_.is_open()) {
    std::snprintf(reason_.data(), reason_.size(), "gripper urcap %s:%d: not connected", config_.host.c_str(),
                  config_.port);
    return false;
  }
  if (!stream_.WriteAll(kUrcapStatusQuery.data(), kUrcapStatusQuery.size(), config_.timeout_s)) {
    Fail("read status", stream_.error());
    return false;
  }
  const auto deadline = After(config_.timeout_s);
  RobotiqGripperStatus status = out;
  std::size_t lines = 0;
  UrcapLineError bad = UrcapLineError::kNone;
  char bad_line[32] = {};
  while (lines < kUrcapStatusLines) {
    char buf[256];
    const std::ptrdiff_t n = stream_.ReadSome(buf, sizeof(buf), Left(deadline));
    if (n < 0) {
      Fail("read status", stream_.error()[0] != '\0' ? stream_.error() : "connection closed");
      return false;
    }
    if (n == 0) {
      Fail("read status", "no answer within the timeout");
      return false;
    }
    splitter_.Feed(
        buf, static_cast<std::size_t>(n),
        [&](std::string_view line) {
          if (lines >= kUrcapStatusLines) return;
          ++lines;
          UrcapVarValue v;
          UrcapLineError e = ParseUrcapVarLine(line, v);
          if (e == UrcapLineError::kNone) e = ApplyUrcapStatusVar(v, status);
          if (e != UrcapLineError::kNone && bad == UrcapLineError::kNone) {
            bad = e;
            std::snprintf(bad_line, sizeof(bad_line), "%.*s", static_cast<int>(line.size() < 24 ? line.size() : 24),
                          line.data());
          }
        },
        [&](UrcapLineError e) {
          if (bad == UrcapLineError::kNone) bad = e;
        });
  }
  if (bad != UrcapLineError::kNone) {
    char why[96];
    std::snprintf(why, sizeof(why), "%s in answer '%s'", UrcapLineErrorName(bad), bad_line);
    Fail("read status", why);
    return false;
  }
  out = status;
  return true;
}

}  // namespace slip::hw
