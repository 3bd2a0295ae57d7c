#include "engine/hardware/ur/ur_dashboard_client.h"

#include <chrono>

#include "engine/hardware/ur/ur_dashboard_protocol.h"

namespace slip::hw {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

std::string UrDashboardClient::where() const { return "dashboard " + host_ + ":" + std::to_string(port_); }

void UrDashboardClient::Connect(const std::string& host, std::uint16_t port, double timeout_s) {
  host_ = host;
  port_ = port;
  timeout_s_ = timeout_s;
  pending_.clear();
  stream_ = TcpStream::Connect(host, port, timeout_s);
  const std::string welcome = Command("");
  if (welcome != dashboard::kWelcome) {
    throw HardwareError(where() + ": not a UR dashboard server (it greeted with '" + welcome + "')");
  }
}

void UrDashboardClient::Close() noexcept { stream_.Close(); }

std::string UrDashboardClient::Command(const std::string& command) {
  if (!command.empty()) {
    const std::string line = command + "\n";
    if (!stream_.WriteAll(line.data(), line.size(), timeout_s_)) throw HardwareError(stream_.error());
  }
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s_));
  while (true) {
    const std::size_t nl = pending_.find('\n');
    if (nl != std::string::npos) {
      std::string reply = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      if (!reply.empty() && reply.back() == '\r') reply.pop_back();
      return reply;
    }
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0) {
      throw HardwareError(where() + ": no reply to '" + (command.empty() ? "<connect>" : command) + "' within " +
                          std::to_string(timeout_s_) + " s");
    }
    char buf[512];
    const std::ptrdiff_t n = stream_.ReadSome(buf, sizeof(buf), left);
    if (n < 0) throw HardwareError(stream_.error());
    pending_.append(buf, static_cast<std::size_t>(n));
    if (pending_.size() > 65536) throw HardwareError(where() + ": reply line too long");
  }
}

void UrDashboardClient::Expect(const std::string& command, std::string_view reply) {
  const std::string got = Command(command);
  if (got != reply) throw HardwareError(where() + ": '" + command + "' answered '" + got + "'");
}

UrRobotMode UrDashboardClient::RobotMode() {
  const std::string reply = Command(std::string(dashboard::kRobotMode));
  const std::string_view prefix = dashboard::kRobotModeReplyPrefix;
  if (reply.rfind(prefix, 0) == 0) {
    if (auto mode = dashboard::ParseRobotModeName(std::string_view(reply).substr(prefix.size()))) return *mode;
  }
  throw HardwareError(where() + ": 'robotmode' answered '" + reply + "'");
}

UrSafetyMode UrDashboardClient::SafetyMode() {
  const std::string reply = Command(std::string(dashboard::kSafetyMode));
  const std::string_view prefix = dashboard::kSafetyModeReplyPrefix;
  if (reply.rfind(prefix, 0) == 0) {
    if (auto mode = dashboard::ParseSafetyModeName(std::string_view(reply).substr(prefix.size()))) return *mode;
  }
  throw HardwareError(where() + ": 'safetymode' answered '" + reply + "'");
}

void UrDashboardClient::PowerOn() { Expect(std::string(dashboard::kPowerOn), dashboard::kPowerOnReply); }
void UrDashboardClient::PowerOff() { Expect(std::string(dashboard::kPowerOff), dashboard::kPowerOffReply); }
void UrDashboardClient::BrakeRelease() { Expect(std::string(dashboard::kBrakeRelease), dashboard::kBrakeReleaseReply); }
void UrDashboardClient::Play() { Expect(std::string(dashboard::kPlay), dashboard::kPlayReply); }
void UrDashboardClient::Stop() { Expect(std::string(dashboard::kStop), dashboard::kStopReply); }
void UrDashboardClient::CloseSafetyPopup() {
  Expect(std::string(dashboard::kCloseSafetyPopup), dashboard::kCloseSafetyPopupReply);
}
void UrDashboardClient::UnlockProtectiveStop() {
  Expect(std::string(dashboard::kUnlockProtectiveStop), dashboard::kUnlockProtectiveStopReply);
}

bool UrDashboardClient::ProgramRunning() {
  const std::string reply = Command(std::string(dashboard::kRunning));
  const std::string prefix(dashboard::kRunningReplyPrefix);
  if (reply == prefix + "true" || reply == prefix + "True") return true;
  if (reply == prefix + "false" || reply == prefix + "False") return false;
  throw HardwareError(where() + ": 'running' answered '" + reply + "'");
}

}  // namespace slip::hw
