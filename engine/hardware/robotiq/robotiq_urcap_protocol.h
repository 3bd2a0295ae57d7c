#pragma once
// The Robotiq URCap's gripper socket protocol (TCP 63352 on the UR controller), pure text:
//   client: `SET VAR n [VAR n ...]\n` -> `ack` (3 bytes, no newline); `GET VAR\n` -> `VAR n\n`
//   (several GETs may go in one write; the answers come in order). A value starting with `?` is
//   unreadable (the gripper is not reachable, e.g. during an emergency stop).
//   variables: ACT GTO ATR ARD (request bits), POS (write: rPR, read: gPO), SPE FOR (rSP, rFR),
//   STA OBJ FLT PRE COU (status: gSTA gOBJ gFLT gPR gCU), SID (slave id, 9).
// Both sides: the client's request line and reply parsing, the server's answer over the bank.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/core/robotiq_registers.h"
#include "engine/hardware/hardware_links.h"
#include "engine/hardware/robotiq/gripper_register_bank.h"

namespace slip::hw {

constexpr std::size_t kUrcapMaxLine = 256;  ///< longest line either side accepts [bytes]

enum class UrcapLineError : std::uint8_t {
  kNone,
  kMalformed,        ///< not `VAR n` / `SET VAR n ...` / `GET VAR`
  kUnreadable,       ///< a value starting with `?`
  kUnknownVariable,  ///< a name outside the URCap's variables (or not writable / readable)
  kOutOfRange,       ///< a value outside 0..255
  kTooLong,          ///< a line longer than kUrcapMaxLine
};

/// "none", "malformed line", "value unreadable (?)", "unknown variable", "value outside 0..255",
/// "line too long".
const char* UrcapLineErrorName(UrcapLineError error) noexcept;

// --- client side ---

/// The SET line for `request` (`SET POS p SPE s FOR f GTO g\n`, or `SET ACT 0\n` when rACT is 0)
/// into `out`; returns its length (0 when `capacity` is too small).
std::size_t FormatUrcapSet(const RobotiqGripperRequest& request, char* out, std::size_t capacity) noexcept;

/// The GET batch of a status read, and how many answer lines it asks for.
constexpr std::string_view kUrcapStatusQuery = "GET STA\nGET OBJ\nGET FLT\nGET PRE\nGET POS\nGET GTO\nGET ACT\n";
constexpr std::size_t kUrcapStatusLines = 7;

struct UrcapVarValue {
  char name[4] = {};  ///< three letters and a terminating 0
  int value = 0;
};

/// Parses one answer line `VAR n` (without the newline; a trailing '\r' is ignored).
UrcapLineError ParseUrcapVarLine(std::string_view line, UrcapVarValue& out) noexcept;
/// Sets the status field `var` names (STA OBJ FLT PRE POS GTO ACT); kUnknownVariable otherwise.
UrcapLineError ApplyUrcapStatusVar(const UrcapVarValue& var, RobotiqGripperStatus& status) noexcept;

// --- server side ---

/// Answers one client line (without its newline) over `bank`: a SET applies every pair or none
/// and answers `ack`, a GET answers `VAR n\n`. Writes the answer into `out` and its length into
/// `out_size` (0 on an error: the URCap does not answer a line it cannot read).
UrcapLineError AnswerUrcapLine(std::string_view line, GripperRegisterBank& bank, char* out, std::size_t capacity,
                               std::size_t& out_size) noexcept;

/// Cuts a byte stream into lines ('\n'; empty lines skipped); a line longer than kUrcapMaxLine is
/// reported once as kTooLong and dropped up to its newline.
class UrcapLineSplitter {
 public:
  /// Calls on_line(std::string_view) per complete line and on_error(UrcapLineError) per dropped one.
  template <class OnLine, class OnError>
  void Feed(const char* data, std::size_t size, OnLine&& on_line, OnError&& on_error) {
    for (std::size_t i = 0; i < size; ++i) {
      const char c = data[i];
      if (c == '\n') {
        if (!overflow_ && size_ > 0) on_line(std::string_view(buffer_, size_));
        overflow_ = false;
        size_ = 0;
      } else if (overflow_) {
        continue;
      } else if (size_ == kUrcapMaxLine) {
        overflow_ = true;
        size_ = 0;
        on_error(UrcapLineError::kTooLong);
      } else {
        buffer_[size_++] = c;
      }
    }
  }
  /// Bytes of an unfinished line.
  std::string_view pending() const noexcept { return {buffer_, size_}; }
  void Clear() noexcept {
    size_ = 0;
    overflow_ = false;
  }

 private:
  char buffer_[kUrcapMaxLine] = {};
  std::size_t size_ = 0;
  bool overflow_ = false;
};

}  // namespace slip::hw
