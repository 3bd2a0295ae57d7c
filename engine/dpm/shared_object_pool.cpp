#include "engine/dpm/shared_object_pool.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "engine/core/config_error.h"

namespace slip {
namespace {

namespace fs = std::filesystem;

std::string Bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// every file of a folder (relative name -> bytes equal?)
bool SameFolder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(a, ec)) {
    if (!e.is_regular_file()) continue;
    const fs::path other = b / fs::relative(e.path(), a);
    if (!fs::is_regular_file(other) || Bytes(e.path()) != Bytes(other)) return false;
  }
  return !ec;
}

}  // namespace

std::vector<GeneratedObject> PublishObjectPool(const DomainRandomization& spec, uint64_t seed, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError(dir + ": cannot create the object pool folder: " + ec.message());
  const fs::path staging = fs::path(dir) / (".staging." + std::to_string(::getpid()) + "." +
                                            std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()) % 100000));
  fs::remove_all(staging, ec);
  std::vector<GeneratedObject> pool = GenerateObjectPool(spec, seed, staging.string());
  for (GeneratedObject& g : pool) {
    const fs::path mine = staging / g.name, shared = fs::path(dir) / g.name;
    if (!fs::exists(shared)) fs::rename(mine, shared, ec);  // another process may win: then compare
    if (fs::exists(mine) && !SameFolder(mine, shared)) {
      fs::remove_all(staging, ec);
      throw ConfigError(shared.string() + ": holds another generated object (of another spec or seed): remove the "
                                          "pool folder or choose another");
    }
    g.urdf = (shared / fs::path(g.urdf).filename()).string();
  }
  fs::remove_all(staging, ec);
  return pool;
}

}  // namespace slip
