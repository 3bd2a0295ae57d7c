#include "controllers/dpm_stopper/dpm_model_cache.h"

#include <filesystem>
#include <map>
#include <mutex>

#include "engine/dpm/dpm_model.h"
#include "engine/dpm/dpm_weight_file.h"

namespace slip {
namespace {

struct Entry {
  std::shared_ptr<const DpmModel> model;
  std::uintmax_t size = 0;
  std::filesystem::file_time_type mtime{};
  bool in_memory = false;
};

std::mutex& CacheMutex() {
  static std::mutex m;
  return m;
}

std::map<std::string, Entry>& Cache() {
  static std::map<std::string, Entry> cache;
  return cache;
}

}  // namespace

std::shared_ptr<const DpmModel> SharedDpmModel(const std::string& path) {
  const std::lock_guard<std::mutex> lock(CacheMutex());
  // the file inference reads: the plain weight file (next to an archive's name)
  const std::string file = DpmWeightFilePath(path);
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  const auto mtime = ec ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(file, ec);
  auto it = Cache().find(path);
  if (it != Cache().end() && (it->second.in_memory || (!ec && it->second.size == size && it->second.mtime == mtime)))
    return it->second.model;
  Entry e;
  e.model = LoadDpmModel(path);
  e.size = ec ? 0 : size;
  e.mtime = mtime;
  Cache()[path] = e;
  return e.model;
}

void RegisterDpmModel(const std::string& name, std::shared_ptr<const DpmModel> model) {
  const std::lock_guard<std::mutex> lock(CacheMutex());
  Entry e;
  e.model = std::move(model);
  e.in_memory = true;
  Cache()[name] = e;
}

}  // namespace slip
