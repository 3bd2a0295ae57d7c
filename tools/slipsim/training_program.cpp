#include "tools/slipsim/training_program.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "engine/core/config_error.h"

namespace slip::cli {

void ExecTrainingProgram(char** argv) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw ConfigError("slipsim train: cannot locate this executable (/proc/self/exe): " + ec.message());
  std::string program = (self.parent_path() / "slipsim_train").string();
  if (::access(program.c_str(), X_OK) != 0)
    throw ConfigError(program + ": the training program is missing (build the slipsim_train target)");
  std::vector<char*> args{program.data()};
  for (char** a = argv + 1; *a != nullptr; ++a) args.push_back(*a);
  args.push_back(nullptr);
  std::cout.flush();
  ::execv(program.c_str(), args.data());
  throw ConfigError(program + ": cannot start the training program: " + std::strerror(errno));
}

}  // namespace slip::cli
