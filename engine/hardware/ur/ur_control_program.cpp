#include "engine/hardware/ur/ur_control_program.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "engine/core/config_error.h"

namespace slip::hw {
namespace {

std::string Number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

void Check(bool ok, const std::string& name, double value, const std::string& range) {
  if (!ok) {
    ThrowConfigError({"ur control program", 0, "parameter", name},
                     "value " + Number(value) + " outside " + range, "set it within the range");
  }
}

std::vector<std::string_view> Lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

bool ParseNumber(std::string_view text, double& out) {
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(out);
}

}  // namespace

void ValidateUrControlProgramParams(const UrControlProgramParams& p) {
  Check(p.servoj_time_s >= 0.002 && p.servoj_time_s <= 0.1, "servoj_time_s", p.servoj_time_s, "0.002..0.1 s");
  Check(p.lookahead_time_s >= 0.03 && p.lookahead_time_s <= 0.2, "lookahead_time_s", p.lookahead_time_s,
        "0.03..0.2 s");
  Check(p.gain >= 100.0 && p.gain <= 2000.0, "gain", p.gain, "100..2000");
  Check(p.stop_deceleration > 0.0 && p.stop_deceleration <= 40.0, "stop_deceleration", p.stop_deceleration,
        "(0, 40] rad/s^2");
  Check(p.watchdog_cycles >= 1 && p.watchdog_cycles <= 1000, "watchdog_cycles", p.watchdog_cycles, "1..1000");
  Check(p.register_base >= 0 && p.register_base <= 42, "register_base", p.register_base,
        "0..42 (six double registers from it)");
}

std::string GenerateUrControlProgram(const UrControlProgramParams& p) {
  ValidateUrControlProgramParams(p);
  const int b = p.register_base;
  const std::string cmd = std::to_string(b + kUrCommandRegister);
  const std::string counter = std::to_string(b + kUrCounterRegister);
  const std::string state = std::to_string(b + kUrStateRegister);
  std::string target = "[";
  for (int i = 0; i < 6; ++i) {
    if (i > 0) target += ", ";
    target += "read_input_float_register(" + std::to_string(b + kUrTargetRegister + i) + ")";
  }
  target += "]";
  std::ostringstream s;
  s << "def slipsim_control():\n"
    << "  " << kUrControlProgramHeader << "\n"
    << "  # The bridge writes input_int_register_" << cmd << " (0 hold, 1 servoj, 2 stop), increments\n"
    << "  # input_int_register_" << counter << " every cycle and writes q to input_double_register_" << b << ".."
    << b + 5 << ".\n"
    << "  # output_int_register_" << state << ": 1 running, 2 stopped by the watchdog.\n"
    << "  slip_servoj_time = " << Number(p.servoj_time_s) << "\n"
    << "  slip_lookahead_time = " << Number(p.lookahead_time_s) << "\n"
    << "  slip_gain = " << Number(p.gain) << "\n"
    << "  slip_stop_deceleration = " << Number(p.stop_deceleration) << "\n"
    << "  slip_watchdog_cycles = " << p.watchdog_cycles << "\n"
    << "  slip_register_base = " << b << "\n"
    << "  slip_last_counter = read_input_integer_register(" << counter << ")\n"
    << "  slip_stale = 0\n"
    << "  slip_tripped = False\n"
    << "  slip_stopped = False\n"
    << "  slip_has_target = False\n"
    << "  slip_target = get_actual_joint_positions()\n"
    << "  write_output_integer_register(" << state << ", 1)\n"
    << "  textmsg(\"slipsim control program running\")\n"
    << "  while True:\n"
    << "    slip_counter = read_input_integer_register(" << counter << ")\n"
    << "    if slip_counter == slip_last_counter:\n"
    << "      slip_stale = slip_stale + 1\n"
    << "    else:\n"
    << "      slip_stale = 0\n"
    << "      slip_last_counter = slip_counter\n"
    << "    end\n"
    << "    if slip_tripped:\n"
    << "      sync()\n"
    << "    elif slip_stale >= slip_watchdog_cycles:\n"
    << "      slip_tripped = True\n"
    << "      write_output_integer_register(" << state << ", 2)\n"
    << "      textmsg(\"slipsim control program: watchdog stop, the bridge stopped counting\")\n"
    << "      stopj(slip_stop_deceleration)\n"
    << "    else:\n"
    << "      slip_command = read_input_integer_register(" << cmd << ")\n"
    << "      if slip_command == 1:\n"
    << "        slip_target = " << target << "\n"
    << "        slip_has_target = True\n"
    << "        slip_stopped = False\n"
    << "        servoj(slip_target, t=slip_servoj_time, lookahead_time=slip_lookahead_time, gain=slip_gain)\n"
    << "      elif slip_command == 2:\n"
    << "        slip_has_target = False\n"
    << "        if not slip_stopped:\n"
    << "          slip_stopped = True\n"
    << "          stopj(slip_stop_deceleration)\n"
    << "        else:\n"
    << "          sync()\n"
    << "        end\n"
    << "      elif slip_has_target:\n"
    << "        servoj(slip_target, t=slip_servoj_time, lookahead_time=slip_lookahead_time, gain=slip_gain)\n"
    << "      else:\n"
    << "        sync()\n"
    << "      end\n"
    << "    end\n"
    << "  end\n"
    << "end\n";
  return s.str();
}

bool ParseUrControlProgram(std::string_view text, UrControlProgramParams& params, std::string& why) {
  const std::vector<std::string_view> lines = Lines(text);
  bool has_header = false;
  for (std::string_view line : lines) {
    if (line == std::string("  ") + std::string(kUrControlProgramHeader)) has_header = true;
  }
  if (!has_header) {
    why = "no '" + std::string(kUrControlProgramHeader) + "' line: not the bridge's control program";
    return false;
  }
  UrControlProgramParams p;
  int found = 0;
  for (std::string_view line : lines) {
    const std::size_t eq = line.find(" = ");
    if (line.substr(0, 7) != "  slip_" || eq == std::string_view::npos) continue;
    const std::string_view name = line.substr(7, eq - 7);
    double v = 0.0;
    double* target = nullptr;
    int* int_target = nullptr;
    if (name == "servoj_time") target = &p.servoj_time_s;
    else if (name == "lookahead_time") target = &p.lookahead_time_s;
    else if (name == "gain") target = &p.gain;
    else if (name == "stop_deceleration") target = &p.stop_deceleration;
    else if (name == "watchdog_cycles") int_target = &p.watchdog_cycles;
    else if (name == "register_base") int_target = &p.register_base;
    else continue;
    if (!ParseNumber(line.substr(eq + 3), v)) {
      why = "parameter slip_" + std::string(name) + ": '" + std::string(line.substr(eq + 3)) + "' is not a number";
      return false;
    }
    if (target) *target = v;
    if (int_target) {
      if (v != std::floor(v) || std::fabs(v) > 1e6) {
        why = "parameter slip_" + std::string(name) + " is not an integer";
        return false;
      }
      *int_target = static_cast<int>(v);
    }
    ++found;
  }
  if (found != 6) {
    why = "the control program lacks some of its six parameters";
    return false;
  }
  std::string expected;
  try {
    expected = GenerateUrControlProgram(p);
  } catch (const ConfigError& e) {
    why = e.what();
    return false;
  }
  const std::vector<std::string_view> want = Lines(expected);
  for (std::size_t i = 0; i < want.size() || i < lines.size(); ++i) {
    if (i >= lines.size() || i >= want.size() || lines[i] != want[i]) {
      why = "line " + std::to_string(i + 1) + " differs from the generated control program v1";
      return false;
    }
  }
  params = p;
  return true;
}

}  // namespace slip::hw
