#pragma once
// `slipsim train` runs in a second program, slipsim_train, next to slipsim: the only one that links
// LibTorch, so that every other command starts without loading it.

namespace slip::cli {

/// Replaces this process with slipsim_train (found next to this executable) on the same command line
/// (`argv` as main received it). Throws ConfigError when the program is missing or cannot start.
[[noreturn]] void ExecTrainingProgram(char** argv);

}  // namespace slip::cli
