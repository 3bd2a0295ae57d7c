#include "tools/asset_gen/asset_files.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

namespace slip::asset_gen {
namespace fs = std::filesystem;

void AddFile(AssetFiles& files, const std::string& path, std::string bytes) {
  if (!files.emplace(path, std::move(bytes)).second) {
    throw std::logic_error("asset generated twice: " + path);
  }
}

void WriteAssetFiles(const AssetFiles& files, const std::string& dir) {
  for (const auto& [path, bytes] : files) {
    const fs::path target = fs::path(dir) / path;
    fs::create_directories(target.parent_path());
    std::ofstream f(target, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f) throw std::runtime_error("cannot write " + target.string());
  }
}

std::vector<std::string> CompareAssetFiles(const AssetFiles& files, const std::string& dir) {
  std::vector<std::string> problems;
  for (const auto& [path, bytes] : files) {
    std::ifstream f(fs::path(dir) / path, std::ios::binary);
    if (!f) {
      problems.push_back("missing: " + path);
      continue;
    }
    const std::string on_disk((std::istreambuf_iterator<char>(f)),
                              std::istreambuf_iterator<char>());
    if (on_disk == bytes) continue;
    size_t at = 0;
    while (at < on_disk.size() && at < bytes.size() && on_disk[at] == bytes[at]) ++at;
    problems.push_back("differs: " + path + " (first difference at byte " + std::to_string(at) +
                       ", " + std::to_string(on_disk.size()) + " bytes on disk, " +
                       std::to_string(bytes.size()) + " generated)");
  }
  return problems;
}

std::vector<std::string> UnexpectedFiles(const AssetFiles& files, const std::string& dir) {
  std::set<std::string> folders;
  for (const auto& entry : files) folders.insert(fs::path(entry.first).parent_path().string());
  std::vector<std::string> extra;
  for (const std::string& folder : folders) {
    const fs::path abs = fs::path(dir) / folder;
    if (!fs::is_directory(abs)) continue;
    std::set<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(abs)) {
      if (e.is_regular_file()) names.insert(e.path().filename().string());
    }
    for (const std::string& name : names) {
      const std::string rel = (fs::path(folder) / name).generic_string();
      if (files.count(rel) == 0) extra.push_back(rel);
    }
  }
  return extra;
}

}  // namespace slip::asset_gen
