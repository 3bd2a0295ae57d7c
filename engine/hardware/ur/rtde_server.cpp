#include "engine/hardware/ur/rtde_server.h"

#include <poll.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/hardware/net/tcp_listener.h"
#include "engine/hardware/ur/rtde_field_table.h"

namespace slip::hw {
namespace {

// Where an output field's value comes from.
enum class Source : std::uint8_t {
  kZero, kTimestamp, kActualQ, kActualQd, kTargetQ, kActualTcpPose, kRobotMode, kSafetyMode, kRuntimeState,
  kSpeedScaling, kTargetSpeedFraction, kRobotStatusBits, kSafetyStatusBits, kOutputInt, kOutputDouble,
  kInputInt, kInputDouble, kInputBitsLow, kInputBitsHigh, kInputBit,
};

struct OutputField {
  Source source = Source::kZero;
  int index = 0;
  RtdeType type = RtdeType::kDouble;
};

// Where an input field's value goes.
enum class Sink : std::uint8_t { kIgnore, kInt, kDouble, kBitsLow, kBitsHigh, kBit };

struct InputField {
  Sink sink = Sink::kIgnore;
  int index = 0;
  RtdeType type = RtdeType::kDouble;
};

struct InputRecipe {
  std::vector<InputField> fields;
  std::size_t values_size = 0;
};

OutputField ResolveOutput(const std::string& name, RtdeType type) {
  static const std::map<std::string, Source> kNamed = {
      {"timestamp", Source::kTimestamp},       {"actual_q", Source::kActualQ},
      {"actual_qd", Source::kActualQd},        {"target_q", Source::kTargetQ},
      {"actual_TCP_pose", Source::kActualTcpPose}, {"target_TCP_pose", Source::kActualTcpPose},
      {"robot_mode", Source::kRobotMode},      {"safety_mode", Source::kSafetyMode},
      {"safety_status", Source::kSafetyMode},  {"runtime_state", Source::kRuntimeState},
      {"speed_scaling", Source::kSpeedScaling}, {"target_speed_fraction", Source::kTargetSpeedFraction},
      {"robot_status_bits", Source::kRobotStatusBits}, {"safety_status_bits", Source::kSafetyStatusBits},
      {"input_bit_registers0_to_31", Source::kInputBitsLow}, {"input_bit_registers32_to_63", Source::kInputBitsHigh},
  };
  OutputField f;
  f.type = type;
  if (auto it = kNamed.find(name); it != kNamed.end()) {
    f.source = it->second;
  } else if (auto reg = ParseRtdeRegister(name)) {
    f.index = reg->index;
    switch (reg->kind) {
      case RtdeRegisterKind::kOutputInt: f.source = Source::kOutputInt; break;
      case RtdeRegisterKind::kOutputDouble: f.source = Source::kOutputDouble; break;
      case RtdeRegisterKind::kInputInt: f.source = Source::kInputInt; break;
      case RtdeRegisterKind::kInputDouble: f.source = Source::kInputDouble; break;
      case RtdeRegisterKind::kInputBit: f.source = Source::kInputBit; break;
      case RtdeRegisterKind::kOutputBit: f.source = Source::kZero; break;
    }
  }
  return f;
}

InputField ResolveInput(const std::string& name, RtdeType type) {
  InputField f;
  f.type = type;
  if (name == "input_bit_registers0_to_31") {
    f.sink = Sink::kBitsLow;
  } else if (name == "input_bit_registers32_to_63") {
    f.sink = Sink::kBitsHigh;
  } else if (auto reg = ParseRtdeRegister(name)) {
    f.index = reg->index;
    if (reg->kind == RtdeRegisterKind::kInputInt) f.sink = Sink::kInt;
    if (reg->kind == RtdeRegisterKind::kInputDouble) f.sink = Sink::kDouble;
    if (reg->kind == RtdeRegisterKind::kInputBit) f.sink = Sink::kBit;
  }
  return f;
}

struct Inputs {
  UrInputRegisters registers;
  std::uint64_t bits_low_high = 0;  // input_bit_registers 0..63
  std::array<bool, 128> bits{};     // 64..127
};

}  // namespace

struct RtdeServer::Impl {
  struct Connection {
    int id = 0;
    TcpStream stream;
    RtdeReframer reframer;
    int protocol = 1;
    bool started = false;
    bool has_outputs = false;
    std::vector<OutputField> outputs;
    std::uint8_t output_id = 0;
    int divider = 1;
    std::uint64_t cycles = 0;
    std::vector<InputRecipe> input_recipes;  // id = index + 1
    bool streams_inputs = false;
    bool input_since_publish = false;
    bool bad_input_logged = false;
    bool closing = false;
    std::vector<std::uint8_t> out;
  };

  RtdeServerConfig config;
  TcpListener listener;
  std::thread thread;
  std::atomic<bool> stop{false};
  mutable std::mutex mutex;
  std::condition_variable inputs_changed;
  std::vector<std::unique_ptr<Connection>> connections;
  std::map<std::string, int> owners;  // input field -> connection id
  Inputs inputs;
  int next_id = 1;
  std::atomic<std::uint64_t> accepted{0};
  std::atomic<std::uint64_t> inputs_received{0};

  void Log(const std::string& line) {
    if (config.log) {
      config.log(line);
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
  }

  std::string Name(const Connection& c) const { return "rtde server: client " + std::string(c.stream.peer()); }

  void Send(Connection& c) {
    if (!c.stream.WriteAll(c.out.data(), c.out.size(), 1.0)) {
      Log(Name(c) + ": dropped: " + c.stream.error());
      c.closing = true;
    }
  }

  void Release(const Connection& c) {
    for (auto it = owners.begin(); it != owners.end();) {
      it = it->second == c.id ? owners.erase(it) : std::next(it);
    }
  }

  void Handle(Connection& c, const RtdePackage& p) {
    switch (p.type) {
      case RtdePackageType::kRequestProtocolVersion: {
        const std::uint16_t v = DecodeRequestProtocolVersion(p);
        const bool ok = v == 1 || v == 2;
        if (ok) c.protocol = v;
        EncodeAccepted(c.out, p.type, ok);
        Send(c);
        return;
      }
      case RtdePackageType::kGetUrControlVersion:
        EncodeControllerVersion(c.out, config.version);
        Send(c);
        return;
      case RtdePackageType::kSetupOutputs: {
        const RtdeSetupOutputs request = DecodeSetupOutputs(p, c.protocol);
        RtdeSetupReply reply;
        std::vector<OutputField> fields;
        bool valid = true;
        for (const std::string& name : request.names) {
          const auto info = LookupRtdeField(name);
          if (!info || !info->output) {
            reply.types.emplace_back(kRtdeNotFound);
            valid = false;
            continue;
          }
          reply.types.emplace_back(RtdeTypeName(info->type));
          fields.push_back(ResolveOutput(name, info->type));
        }
        if (valid) {
          c.outputs = std::move(fields);
          c.has_outputs = true;
          c.output_id = 1;
          const double f = c.protocol >= 2 ? request.frequency_hz : config.frequency_hz;
          c.divider = f > 0.0 && f < config.frequency_hz
                          ? static_cast<int>(std::floor(config.frequency_hz / f))
                          : 1;
          reply.recipe_id = c.output_id;
        } else {
          Log(Name(c) + ": output recipe refused: " + JoinRtdeNames(request.names) + " has NOT_FOUND fields");
        }
        EncodeSetupReply(c.out, p.type, c.protocol >= 2, reply);
        Send(c);
        return;
      }
      case RtdePackageType::kSetupInputs: {
        const std::vector<std::string> names = DecodeSetupInputs(p);
        RtdeSetupReply reply;
        InputRecipe recipe;
        bool valid = true;
        for (const std::string& name : names) {
          const auto info = LookupRtdeField(name);
          if (!info || !info->input) {
            reply.types.emplace_back(kRtdeNotFound);
            valid = false;
            continue;
          }
          if (auto it = owners.find(name); it != owners.end() && it->second != c.id) {
            reply.types.emplace_back(kRtdeInUse);
            valid = false;
            continue;
          }
          reply.types.emplace_back(RtdeTypeName(info->type));
          recipe.fields.push_back(ResolveInput(name, info->type));
          recipe.values_size += RtdeTypeSize(info->type);
        }
        if (valid && c.input_recipes.size() >= 255) valid = false;
        if (valid) {
          for (const std::string& name : names) owners[name] = c.id;
          c.input_recipes.push_back(std::move(recipe));
          reply.recipe_id = static_cast<std::uint8_t>(c.input_recipes.size());
        } else {
          Log(Name(c) + ": input recipe refused: " + JoinRtdeNames(names) + " -> " + JoinRtdeNames(reply.types));
        }
        EncodeSetupReply(c.out, p.type, true, reply);
        Send(c);
        return;
      }
      case RtdePackageType::kStart: {
        const bool ok = c.has_outputs || !c.input_recipes.empty();
        c.started = ok;
        EncodeAccepted(c.out, p.type, ok);
        Send(c);
        return;
      }
      case RtdePackageType::kPause:
        c.started = false;
        EncodeAccepted(c.out, p.type, true);
        Send(c);
        return;
      case RtdePackageType::kTextMessage: {
        const RtdeTextMessage m = DecodeTextMessage(p, false);
        Log(Name(c) + " says (" + m.source + ", level " + std::to_string(m.level) + "): " + m.message);
        return;
      }
      case RtdePackageType::kDataPackage:
        HandleInputs(c, p);
        return;
    }
  }

  void HandleInputs(Connection& c, const RtdePackage& p) {
    RtdeReader r(p.payload, p.payload_size);
    const std::uint8_t id = r.U8();
    const char* problem = nullptr;
    if (!r.ok()) {
      problem = "an empty input data package";
    } else if (id == 0 || id > c.input_recipes.size()) {
      problem = "an input data package for an unknown recipe id";
    } else if (r.left() != c.input_recipes[id - 1].values_size) {
      problem = "an input data package of the wrong size for its recipe";
    }
    if (problem) {
      if (!c.bad_input_logged) Log(Name(c) + ": ignored " + problem + " (logged once)");
      c.bad_input_logged = true;
      return;
    }
    for (const InputField& f : c.input_recipes[id - 1].fields) {
      double v[6] = {};
      r.Value(f.type, v);
      const auto i = static_cast<std::size_t>(f.index);
      switch (f.sink) {
        case Sink::kIgnore: break;
        case Sink::kInt: inputs.registers.ints[i] = static_cast<std::int32_t>(v[0]); break;
        case Sink::kDouble: inputs.registers.doubles[i] = v[0]; break;
        case Sink::kBitsLow:
          inputs.bits_low_high = (inputs.bits_low_high & ~0xFFFFFFFFull) | static_cast<std::uint32_t>(v[0]);
          break;
        case Sink::kBitsHigh:
          inputs.bits_low_high = (inputs.bits_low_high & 0xFFFFFFFFull) |
                                 (std::uint64_t{static_cast<std::uint32_t>(v[0])} << 32);
          break;
        case Sink::kBit: inputs.bits[i] = v[0] != 0.0; break;
      }
    }
    c.streams_inputs = true;
    c.input_since_publish = true;
    ++inputs_received;
    inputs_changed.notify_all();
  }

  void Serve(Connection& c) {
    while (!c.closing) {
      const std::size_t room = c.reframer.space_size();
      const std::ptrdiff_t n = c.stream.ReadSome(c.reframer.space(), c.reframer.space_size(), 0.0);
      if (n == 0) break;
      if (n < 0) {
        Log(Name(c) + ": disconnected (" + c.stream.error() + ")");
        c.closing = true;
        return;
      }
      c.reframer.Commit(static_cast<std::size_t>(n));
      RtdePackage p;
      RtdeReframer::Next next;
      while (!c.closing && (next = c.reframer.Pop(p)) == RtdeReframer::Next::kPackage) {
        try {
          Handle(c, p);
        } catch (const RtdeError& e) {
          Log(Name(c) + ": dropped: " + e.what());
          c.closing = true;
        }
      }
      if (!c.closing && c.reframer.failed()) {
        Log(Name(c) + ": dropped: " + c.reframer.error());
        c.closing = true;
      }
      if (static_cast<std::size_t>(n) < room) break;
    }
  }

  void Run() {
    std::vector<pollfd> fds;
    while (!stop.load()) {
      fds.clear();
      fds.push_back({listener.fd(), POLLIN, 0});
      {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& c : connections) fds.push_back({c->stream.fd(), POLLIN, 0});
      }
      ::poll(fds.data(), fds.size(), 50);
      std::lock_guard<std::mutex> lock(mutex);
      TcpStream stream;
      while (listener.Accept(stream, 0.0)) {
        auto c = std::make_unique<Connection>();
        c->id = next_id++;
        c->stream = std::move(stream);
        c->out.reserve(4096);
        ++accepted;
        Log("rtde server: client " + std::string(c->stream.peer()) + " connected");
        connections.push_back(std::move(c));
      }
      for (auto& c : connections) {
        for (const pollfd& p : fds) {
          if (p.fd == c->stream.fd() && (p.revents & (POLLIN | POLLHUP | POLLERR))) Serve(*c);
        }
      }
      bool removed = false;
      for (auto it = connections.begin(); it != connections.end();) {
        if ((*it)->closing) {
          Release(**it);
          it = connections.erase(it);
          removed = true;
        } else {
          ++it;
        }
      }
      if (removed) inputs_changed.notify_all();
    }
  }

  void PublishTo(Connection& c, const RtdeOutputSnapshot& s) {
    RtdeWriter w(c.out, RtdePackageType::kDataPackage);
    if (c.protocol >= 2) w.U8(c.output_id);
    for (const OutputField& f : c.outputs) {
      double v[6] = {};
      const auto i = static_cast<std::size_t>(f.index);
      switch (f.source) {
        case Source::kZero: break;
        case Source::kTimestamp: v[0] = s.arm.timestamp; break;
        case Source::kActualQ: std::copy(s.arm.actual_q.begin(), s.arm.actual_q.end(), v); break;
        case Source::kActualQd: std::copy(s.arm.actual_qd.begin(), s.arm.actual_qd.end(), v); break;
        case Source::kTargetQ: std::copy(s.arm.target_q.begin(), s.arm.target_q.end(), v); break;
        case Source::kActualTcpPose: std::copy(s.arm.actual_tcp_pose.begin(), s.arm.actual_tcp_pose.end(), v); break;
        case Source::kRobotMode: v[0] = s.arm.robot_mode; break;
        case Source::kSafetyMode: v[0] = s.arm.safety_mode; break;
        case Source::kRuntimeState: v[0] = s.arm.runtime_state; break;
        case Source::kSpeedScaling: v[0] = s.arm.speed_scaling; break;
        case Source::kTargetSpeedFraction: v[0] = 1.0; break;
        case Source::kRobotStatusBits: v[0] = s.robot_status_bits; break;
        case Source::kSafetyStatusBits: v[0] = s.safety_status_bits; break;
        case Source::kOutputInt: v[0] = s.output_ints[i]; break;
        case Source::kOutputDouble: v[0] = s.output_doubles[i]; break;
        case Source::kInputInt: v[0] = inputs.registers.ints[i]; break;
        case Source::kInputDouble: v[0] = inputs.registers.doubles[i]; break;
        case Source::kInputBitsLow: v[0] = static_cast<double>(inputs.bits_low_high & 0xFFFFFFFFull); break;
        case Source::kInputBitsHigh: v[0] = static_cast<double>(inputs.bits_low_high >> 32); break;
        case Source::kInputBit: v[0] = inputs.bits[i] ? 1.0 : 0.0; break;
      }
      w.Value(f.type, v);
    }
    if (w.Finish() == 0) {
      Log(Name(c) + ": dropped: its output recipe does not fit one package");
      c.closing = true;
      return;
    }
    // a client whose socket buffer is full does not read: drop it rather than stall the control cycle
    if (!c.stream.WriteAll(c.out.data(), c.out.size(), 0.02)) {
      Log(Name(c) + ": dropped: it does not read its data (" + c.stream.error() + ")");
      c.closing = true;
      c.stream.Close();
    }
  }
};

RtdeServer::RtdeServer(RtdeServerConfig config) : impl_(std::make_unique<Impl>()) { impl_->config = std::move(config); }

RtdeServer::~RtdeServer() { Stop(); }

void RtdeServer::Start() {
  impl_->listener = TcpListener::Bind(impl_->config.bind_address, impl_->config.port);
  impl_->stop = false;
  impl_->thread = std::thread([this] { impl_->Run(); });
}

void RtdeServer::Stop() noexcept {
  impl_->stop = true;
  if (impl_->thread.joinable()) impl_->thread.join();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->connections.clear();
  impl_->owners.clear();
  impl_->listener.Close();
  impl_->inputs_changed.notify_all();
}

std::uint16_t RtdeServer::port() const noexcept { return impl_->listener.port(); }

void RtdeServer::Publish(const RtdeOutputSnapshot& snapshot) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (auto& c : impl_->connections) {
    c->input_since_publish = false;
    if (c->closing || !c->started || !c->has_outputs) continue;
    if (c->cycles++ % static_cast<std::uint64_t>(c->divider) == 0) impl_->PublishTo(*c, snapshot);
  }
}

bool RtdeServer::WaitForInputs(double timeout_s) {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  const auto ready = [this] {
    for (const auto& c : impl_->connections) {
      if (!c->closing && c->started && c->streams_inputs && !c->input_since_publish) return false;
    }
    return true;
  };
  return impl_->inputs_changed.wait_for(lock, std::chrono::duration<double>(timeout_s), ready);
}

UrInputRegisters RtdeServer::inputs() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->inputs.registers;
}

std::uint64_t RtdeServer::connections_accepted() const noexcept { return impl_->accepted.load(); }
std::uint64_t RtdeServer::inputs_received() const noexcept { return impl_->inputs_received.load(); }

void RtdeServer::DropClients() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (auto& c : impl_->connections) {
    if (!c->closing) impl_->Log(impl_->Name(*c) + ": dropped on purpose (fault injection)");
    c->closing = true;
    c->stream.Close();
  }
}

void RtdeServer::SendRaw(const std::vector<std::uint8_t>& bytes) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (auto& c : impl_->connections) {
    if (c->closing || !c->started) continue;
    if (!c->stream.WriteAll(bytes.data(), bytes.size(), 0.1)) c->closing = true;
  }
}

int RtdeServer::connections() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return static_cast<int>(impl_->connections.size());
}

}  // namespace slip::hw
