#pragma once
// A file's contents as a short digest for a run's fingerprint (a model or a spec file whose bytes
// decide the output): 64-bit FNV-1a in hex. Not cryptographic: it tells runs apart, it does not
// guard against tampering.

#include <string>

namespace slip::scale {

/// ConfigError naming the file when it cannot be read.
std::string FileDigest(const std::string& path);

}  // namespace slip::scale
