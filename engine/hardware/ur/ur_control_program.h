#pragma once
// The URScript control program the bridge uploads to the controller, and its register contract.
//
// Each control cycle the program reads its input registers: a command word, the bridge's cycle counter
// and six joint targets. Command servoj -> servoj(q, t, lookahead_time, gain); stop -> stopj(a) once, then
// stays still; hold -> keeps servoing to the last target (or stays still without one). Its own watchdog:
// when the counter has not changed for `watchdog_cycles` cycles it stops the arm and stays stopped until
// it is restarted. It reports UrProgramState in an output int register.
//
// The text carries a version header line and its parameters as assignments, so the simulator's server
// can recognise it and read them back (ParseUrControlProgram).

#include <cstdint>
#include <string>
#include <string_view>

namespace slip::hw {

struct UrControlProgramParams {
  double servoj_time_s = 0.008;      ///< [s] servoj t (blocks for t: one CB3 cycle)
  double lookahead_time_s = 0.1;     ///< [s] 0.03..0.2
  double gain = 300.0;               ///< [-] 100..2000
  double stop_deceleration = 4.0;    ///< [rad/s^2] stopj deceleration
  int watchdog_cycles = 5;           ///< [cycles] counter unchanged this long -> stop
  int register_base = 24;            ///< first RTDE register used (0..23 fieldbus range, 24..47 RTDE)
};

/// Register offsets from `register_base`.
inline constexpr int kUrCommandRegister = 0;  ///< input_int_register_{base+0}: UrCommandWord
inline constexpr int kUrCounterRegister = 1;  ///< input_int_register_{base+1}: changes every bridge cycle
inline constexpr int kUrTargetRegister = 0;   ///< input_double_register_{base+0..5}: q [rad]
inline constexpr int kUrStateRegister = 0;    ///< output_int_register_{base+0}: UrProgramState

/// The command word.
enum class UrCommandWord : std::int32_t { kHold = 0, kServoJ = 1, kStop = 2 };

/// The version header line the generator writes (recognised by the server).
inline constexpr std::string_view kUrControlProgramHeader = "# slipsim control program v1";

/// Throws ConfigError when a parameter is out of range (names the parameter and its range).
void ValidateUrControlProgramParams(const UrControlProgramParams& params);

/// The program text: `def slipsim_control():` ... `end`, '\n' line ends, ready to send.
std::string GenerateUrControlProgram(const UrControlProgramParams& params);

/// Reads the parameters back from a program text. False with `why` (one line) when the text is not
/// this program (no header, a missing or bad parameter, or any line differing from what the generator
/// writes for those parameters).
bool ParseUrControlProgram(std::string_view text, UrControlProgramParams& params, std::string& why);

}  // namespace slip::hw
