#include "engine/scale/file_digest.h"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>

#include "engine/core/config_error.h"

namespace slip::scale {

namespace {

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;

void Mix(std::uint64_t& h, const char* bytes, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(bytes[i]);
    h *= kFnvPrime;
  }
}

}  // namespace

std::string FileDigest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot read the file");
  std::uint64_t h = kFnvOffset;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    Mix(h, buffer, static_cast<std::size_t>(in.gcount()));
  }
  return fmt::format("{:016x}", h);
}

std::string FilesDigest(const std::vector<std::string>& paths) {
  // each file's digest in turn, so that moving bytes from one file to the next changes the result
  std::uint64_t h = kFnvOffset;
  for (const std::string& p : paths) {
    const std::string one = FileDigest(p);
    Mix(h, one.data(), one.size());
  }
  return fmt::format("{:016x}", h);
}

}  // namespace slip::scale
