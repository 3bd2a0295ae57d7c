#include "engine/hardware/robotiq/robotiq_urcap_protocol.h"

#include <cstdio>
#include <cstring>

#include "engine/hardware/robotiq/robotiq_register_codec.h"

namespace slip::hw {
namespace {

bool IsUpper(char c) noexcept { return c >= 'A' && c <= 'Z'; }
bool IsDigit(char c) noexcept { return c >= '0' && c <= '9'; }

std::string_view TrimCr(std::string_view s) noexcept {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.remove_suffix(1);
  return s;
}

// Splits off the next space-separated word.
std::string_view NextWord(std::string_view& s) noexcept {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  std::size_t n = 0;
  while (n < s.size() && s[n] != ' ') ++n;
  const std::string_view word = s.substr(0, n);
  s.remove_prefix(n);
  return word;
}

bool IsName(std::string_view w) noexcept { return w.size() == 3 && IsUpper(w[0]) && IsUpper(w[1]) && IsUpper(w[2]); }

UrcapLineError ParseValue(std::string_view w, int& value) noexcept {
  if (w.empty()) return UrcapLineError::kMalformed;
  if (w.front() == '?') return UrcapLineError::kUnreadable;
  if (w.size() > 5) return UrcapLineError::kOutOfRange;
  int v = 0;
  for (char c : w) {
    if (!IsDigit(c)) return UrcapLineError::kMalformed;
    v = v * 10 + (c - '0');
  }
  if (v > 255) return UrcapLineError::kOutOfRange;
  value = v;
  return UrcapLineError::kNone;
}

enum class Field : std::uint8_t { kNone, kAct, kGto, kAtr, kArd, kPos, kSpe, kFor, kSta, kObj, kFlt, kPre, kCou, kSid };

Field FieldOf(std::string_view n) noexcept {
  static constexpr struct {
    const char* name;
    Field field;
  } kNames[] = {{"ACT", Field::kAct}, {"GTO", Field::kGto}, {"ATR", Field::kAtr}, {"ARD", Field::kArd},
                {"POS", Field::kPos}, {"SPE", Field::kSpe}, {"FOR", Field::kFor}, {"STA", Field::kSta},
                {"OBJ", Field::kObj}, {"FLT", Field::kFlt}, {"PRE", Field::kPre}, {"COU", Field::kCou},
                {"SID", Field::kSid}};
  for (const auto& e : kNames) {
    if (n == e.name) return e.field;
  }
  return Field::kNone;
}

bool Writable(Field f) noexcept {
  return f == Field::kAct || f == Field::kGto || f == Field::kAtr || f == Field::kArd || f == Field::kPos ||
         f == Field::kSpe || f == Field::kFor || f == Field::kSid;
}

// Sets one writable field in the request bytes (SID is accepted and changes nothing).
void Write(Field f, int v, GripperBlock& b) noexcept {
  const auto u = static_cast<std::uint8_t>(v);
  auto bit = [&](std::uint8_t mask) {
    b[0] = static_cast<std::uint8_t>(v != 0 ? (b[0] | mask) : (b[0] & ~mask));
  };
  switch (f) {
    case Field::kAct: bit(kRobotiqActBit); break;
    case Field::kGto: bit(kRobotiqGtoBit); break;
    case Field::kAtr: bit(kRobotiqAtrBit); break;
    case Field::kArd: bit(kRobotiqArdBit); break;
    case Field::kPos: b[3] = u; break;
    case Field::kSpe: b[4] = u; break;
    case Field::kFor: b[5] = u; break;
    default: break;
  }
}

int Read(Field f, const GripperBlock& request, const GripperBlock& status) noexcept {
  switch (f) {
    case Field::kAct: return status[0] & kRobotiqActBit ? 1 : 0;
    case Field::kGto: return status[0] & kRobotiqGtoBit ? 1 : 0;
    case Field::kSta: return status[0] >> 4 & 0x03;
    case Field::kObj: return status[0] >> 6 & 0x03;
    case Field::kFlt: return status[2];
    case Field::kPre: return status[3];
    case Field::kPos: return status[4];
    case Field::kCou: return status[5];
    case Field::kAtr: return request[0] & kRobotiqAtrBit ? 1 : 0;
    case Field::kArd: return request[0] & kRobotiqArdBit ? 1 : 0;
    case Field::kSpe: return request[4];
    case Field::kFor: return request[5];
    case Field::kSid: return 9;
    case Field::kNone: break;
  }
  return 0;
}

}  // namespace

const char* UrcapLineErrorName(UrcapLineError error) noexcept {
  switch (error) {
    case UrcapLineError::kNone: return "none";
    case UrcapLineError::kMalformed: return "malformed line";
    case UrcapLineError::kUnreadable: return "value unreadable (?)";
    case UrcapLineError::kUnknownVariable: return "unknown variable";
    case UrcapLineError::kOutOfRange: return "value outside 0..255";
    case UrcapLineError::kTooLong: return "line too long";
  }
  return "?";
}

std::size_t FormatUrcapSet(const RobotiqGripperRequest& request, char* out, std::size_t capacity) noexcept {
  const int n = request.r_act == 0
                    ? std::snprintf(out, capacity, "SET ACT 0\n")
                    : std::snprintf(out, capacity, "SET POS %u SPE %u FOR %u GTO %u\n", unsigned{request.r_pr},
                                    unsigned{request.r_sp}, unsigned{request.r_fr}, request.r_gto != 0 ? 1u : 0u);
  if (n < 0 || static_cast<std::size_t>(n) >= capacity) return 0;
  return static_cast<std::size_t>(n);
}

UrcapLineError ParseUrcapVarLine(std::string_view line, UrcapVarValue& out) noexcept {
  line = TrimCr(line);
  const std::string_view name = NextWord(line);
  const std::string_view value = NextWord(line);
  if (!IsName(name) || !NextWord(line).empty()) return UrcapLineError::kMalformed;
  int v = 0;
  const UrcapLineError e = ParseValue(value, v);
  if (e != UrcapLineError::kNone) return e;
  std::memcpy(out.name, name.data(), 3);
  out.name[3] = '\0';
  out.value = v;
  return UrcapLineError::kNone;
}

UrcapLineError ApplyUrcapStatusVar(const UrcapVarValue& var, RobotiqGripperStatus& status) noexcept {
  const auto v = static_cast<std::uint8_t>(var.value);
  switch (FieldOf(var.name)) {
    case Field::kSta: status.g_sta = v; break;
    case Field::kObj: status.g_obj = v; break;
    case Field::kFlt: status.g_flt = v; break;
    case Field::kPre: status.g_pr = v; break;
    case Field::kPos: status.g_po = v; break;
    case Field::kGto: status.g_gto = v; break;
    case Field::kAct: status.g_act = v; break;
    default: return UrcapLineError::kUnknownVariable;
  }
  return UrcapLineError::kNone;
}

UrcapLineError AnswerUrcapLine(std::string_view line, GripperRegisterBank& bank, char* out, std::size_t capacity,
                               std::size_t& out_size) noexcept {
  out_size = 0;
  line = TrimCr(line);
  const std::string_view verb = NextWord(line);
  if (verb == "GET") {
    const std::string_view name = NextWord(line);
    if (!IsName(name) || !NextWord(line).empty()) return UrcapLineError::kMalformed;
    const Field f = FieldOf(name);
    if (f == Field::kNone) return UrcapLineError::kUnknownVariable;
    const GripperBlock status = bank.ReadStatusBytes();
    const int n = std::snprintf(out, capacity, "%.3s %d\n", name.data(), Read(f, bank.RequestBytes(), status));
    if (n < 0 || static_cast<std::size_t>(n) >= capacity) return UrcapLineError::kTooLong;
    out_size = static_cast<std::size_t>(n);
    return UrcapLineError::kNone;
  }
  if (verb != "SET") return UrcapLineError::kMalformed;
  if (capacity < 3) return UrcapLineError::kTooLong;
  UrcapLineError error = UrcapLineError::kNone;
  const bool applied = bank.EditRequestBytes([&](GripperBlock& request) {
    int pairs = 0;
    for (std::string_view name = NextWord(line); !name.empty(); name = NextWord(line)) {
      if (!IsName(name)) {
        error = UrcapLineError::kMalformed;
        return false;
      }
      const Field f = FieldOf(name);
      if (f == Field::kNone || !Writable(f)) {
        error = UrcapLineError::kUnknownVariable;
        return false;
      }
      int v = 0;
      const UrcapLineError e = ParseValue(NextWord(line), v);
      if (e != UrcapLineError::kNone) {
        error = e == UrcapLineError::kUnreadable ? UrcapLineError::kMalformed : e;
        return false;
      }
      Write(f, v, request);
      ++pairs;
    }
    if (pairs == 0) error = UrcapLineError::kMalformed;
    return pairs > 0;
  });
  if (!applied) return error;
  std::memcpy(out, "ack", 3);
  out_size = 3;
  return UrcapLineError::kNone;
}

}  // namespace slip::hw
