#pragma once
// Errors in user input (URDF, mesh, scene, dataset, model files).
// The CLI turns a ConfigError into one line on stderr and exit code 2.

#include <stdexcept>
#include <string>

namespace slip {

/// A problem in a file the user gave us. what() is the full one-line message in the form
/// `file[:line]: element 'name': problem: hint`.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where in a file a problem sits. line 0 = unknown; element empty = the file as a whole.
struct ErrorSite {
  std::string file;
  int line = 0;
  std::string element;  // e.g. "joint", "link", "mesh", "key"
  std::string name;     // e.g. the joint's name
};

/// Formats `file:line: element 'name': problem: hint` (parts that are empty are left out).
std::string FormatConfigError(const ErrorSite& site, const std::string& problem,
                              const std::string& hint);

/// Throws ConfigError with FormatConfigError(site, problem, hint).
[[noreturn]] void ThrowConfigError(const ErrorSite& site, const std::string& problem,
                                   const std::string& hint);

}  // namespace slip
