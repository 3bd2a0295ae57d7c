#include "engine/sim/package_path.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

namespace slip {
namespace fs = std::filesystem;

namespace {

std::optional<std::string> ExistingFile(const fs::path& p) {
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) return fs::absolute(p, ec).lexically_normal().string();
  return std::nullopt;
}

std::vector<fs::path> EnvPaths(const char* var) {
  std::vector<fs::path> out;
  const char* value = std::getenv(var);
  if (value == nullptr) return out;
  std::stringstream ss(value);
  std::string item;
  while (std::getline(ss, item, ':'))
    if (!item.empty()) out.emplace_back(item);
  return out;
}

}  // namespace

std::optional<std::string> ResolveResourcePath(const std::string& uri, const std::string& urdf_file) {
  std::error_code ec;
  const fs::path urdf_dir = fs::absolute(fs::path(urdf_file), ec).parent_path();
  const std::string kPackage = "package://";
  const std::string kFile = "file://";

  if (uri.rfind(kFile, 0) == 0) return ExistingFile(uri.substr(kFile.size()));
  if (uri.rfind(kPackage, 0) != 0) {
    const fs::path p(uri);
    return ExistingFile(p.is_absolute() ? p : urdf_dir / p);
  }

  // package://NAME/rest
  const std::string rest = uri.substr(kPackage.size());
  const size_t slash = rest.find('/');
  if (slash == std::string::npos || slash == 0) return std::nullopt;
  const std::string package = rest.substr(0, slash);
  const fs::path inside = rest.substr(slash + 1);

  // upward from the URDF's folder
  for (fs::path dir = urdf_dir; !dir.empty(); dir = dir.parent_path()) {
    if (dir.filename() == package)
      if (auto f = ExistingFile(dir / inside)) return f;
    if (auto f = ExistingFile(dir / package / inside)) return f;
    if (dir == dir.root_path()) break;
  }
  // search paths from the environment
  for (const char* var : {"SLIPSIM_PACKAGE_PATH", "ROS_PACKAGE_PATH"}) {
    for (const fs::path& entry : EnvPaths(var)) {
      if (entry.filename() == package)
        if (auto f = ExistingFile(entry / inside)) return f;
      if (auto f = ExistingFile(entry / package / inside)) return f;
    }
  }
  return std::nullopt;
}

}  // namespace slip
