#include "engine/scale/block_directory.h"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "engine/core/config_error.h"

namespace slip::scale {
namespace {

namespace fs = std::filesystem;
constexpr const char* kManifestFormat = "slipsim-blocks";
constexpr int kManifestVersion = 1;

std::string Text(const nlohmann::json& j) { return j.is_null() ? std::string("(none)") : j.dump(); }

std::string Difference(const nlohmann::json& there, const nlohmann::json& here, const std::string& key) {
  if (there == here) return "";
  if (there.is_object() && here.is_object()) {
    for (const auto& [k, v] : here.items()) {
      const std::string sub = key.empty() ? k : key + "." + k;
      const std::string d = Difference(there.contains(k) ? there.at(k) : nlohmann::json(), v, sub);
      if (!d.empty()) return d;
    }
    for (const auto& [k, v] : there.items())
      if (!here.contains(k)) return fmt::format("{}: {} there, (none) here", key.empty() ? k : key + "." + k, Text(v));
  }
  return fmt::format("{}: {} there, {} here", key.empty() ? std::string("fingerprint") : key, Text(there), Text(here));
}

nlohmann::json ReadJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(path + ": not valid JSON (truncated?): " + e.what());
  }
}

bool IsTemporary(const fs::path& p) { return p.filename().string().find(".tmp.") != std::string::npos; }

// finished blocks: every file but the manifest and temporaries
bool HoldsBlocks(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != "manifest.json" && !IsTemporary(e.path())) return true;
  return false;
}

// what killed processes left half-written
void RemoveTemporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (IsTemporary(e.path())) fs::remove(e.path(), ec);
}

}  // namespace

std::string FingerprintDifference(const nlohmann::json& there, const nlohmann::json& here) {
  return Difference(there, here, "");
}

BlockDirectory::BlockDirectory(ProcessGroup& group, std::string dir, nlohmann::json fingerprint, BlockMode mode)
    : group_(group), dir_(std::move(dir)), fingerprint_(std::move(fingerprint)), mode_(mode) {
  std::string error;
  if (group_.rank() == 0) {
    try {
      const std::string manifest = dir_ + "/manifest.json";
      if (Exists(manifest)) {
        const nlohmann::json m = ReadJsonFile(manifest);
        if (m.value("format", "") != kManifestFormat || !m.contains("fingerprint"))
          throw ConfigError(manifest + ": not a slipsim block manifest");
        const std::string d = FingerprintDifference(m.at("fingerprint"), fingerprint_);
        if (!d.empty())
          throw ConfigError(manifest + ": blocks of another run: " + d +
                            " (remove the folder, or rerun with that run's settings)");
        if (mode_ == BlockMode::kFresh && HoldsBlocks(dir_))
          throw ConfigError(dir_ + ": holds the blocks of an earlier run of these settings: add --resume to reuse "
                                   "them, or remove the folder");
        if (m.contains("stages") && m.at("stages").is_object()) stages_ = m.at("stages");
      } else if (mode_ == BlockMode::kMergeOnly) {
        throw ConfigError(manifest + ": missing (nothing to merge: run the blocks first)");
      } else if (fs::exists(dir_) && HoldsBlocks(dir_)) {  // (a job-array task beside may be writing the manifest)
        throw ConfigError(dir_ + ": exists and holds no block manifest (remove it or choose --block-dir)");
      }
      if (mode_ == BlockMode::kFresh || mode_ == BlockMode::kResume) RemoveTemporaries(dir_);
      std::error_code ec;
      fs::create_directories(dir_, ec);
      if (ec) throw ConfigError(dir_ + ": cannot create the block folder: " + ec.message());
      WriteManifest();
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  error = group_.FirstError(error);
  if (!error.empty()) throw ConfigError(error);
}

void BlockDirectory::DescribeStage(const std::string& stage, const BlockPlan& plan, const std::string& extension) {
  nlohmann::json files = nlohmann::json::array();
  for (int k = 0; k < plan.blocks(); ++k) files.push_back(fs::path(BlockPath(stage, k, extension)).filename().string());
  stages_[stage] = {{"items", plan.items()}, {"block_size", plan.block_size()}, {"blocks", plan.blocks()},
                    {"files", files}};
  if (group_.rank() == 0) WriteManifest();
}

void BlockDirectory::WriteManifest() const {
  const std::string path = dir_ + "/manifest.json", temp = TempPath(path);
  {
    std::ofstream out(temp);
    out << nlohmann::json{{"format", kManifestFormat}, {"version", kManifestVersion}, {"fingerprint", fingerprint_},
                          {"stages", stages_}}
               .dump(1)
        << "\n";
    if (!out) throw ConfigError(temp + ": cannot write the block manifest");
  }
  Commit(temp, path);
}

std::string BlockDirectory::BlockPath(const std::string& stage, int block, const std::string& extension) const {
  return fmt::format("{}/{}_{:05d}.{}", dir_, stage, block, extension);
}

std::string BlockDirectory::TempPath(const std::string& final_path) const {
  return fmt::format("{}.tmp.{}.{}", final_path, ::getpid(), std::hash<std::thread::id>{}(std::this_thread::get_id()) % 100000);
}

void BlockDirectory::Commit(const std::string& temp_path, const std::string& final_path) const {
  std::error_code ec;
  fs::rename(temp_path, final_path, ec);
  if (ec) throw ConfigError(final_path + ": cannot put the finished block in place: " + ec.message());
}

bool BlockDirectory::Exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

void BlockDirectory::CheckFingerprint(const std::string& file, const nlohmann::json& found) const {
  const std::string d = FingerprintDifference(found, fingerprint_);
  if (!d.empty()) throw ConfigError(file + ": a block of another run: " + d);
}

void BlockDirectory::Remove() const {
  if (group_.rank() != 0) return;
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

}  // namespace slip::scale
