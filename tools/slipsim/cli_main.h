#pragma once
// How slipsim's programs end: --help and --version exit 0, a usage error or bad input (ConfigError)
// prints one clear line and exits 2; a command that ran and failed throws CLI::RuntimeError(code)
// after printing its own line, and the program exits with that code.

#include <CLI/CLI.hpp>

#include <iostream>

#include "engine/core/config_error.h"

namespace slip::cli {

/// Parses the command line, which runs the chosen subcommand's callback; returns the exit code.
inline int ParseAndRun(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const slip::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace slip::cli
