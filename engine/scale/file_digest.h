#pragma once
// A file's contents as a short digest for a run's fingerprint (a model or a spec file whose bytes
// decide the output): 64-bit FNV-1a in hex. Not cryptographic: it tells runs apart, it does not
// guard against tampering.

#include <string>
#include <vector>

namespace slip::scale {

/// ConfigError naming the file when it cannot be read.
std::string FileDigest(const std::string& path);

/// One digest of several files' contents, in the order given (their paths do not enter it, so a
/// copy of the same files elsewhere has the same digest). ConfigError naming a file that cannot be read.
std::string FilesDigest(const std::vector<std::string>& paths);

}  // namespace slip::scale
