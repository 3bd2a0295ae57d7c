#pragma once
// A generated object pool that many processes (MPI ranks, job-array tasks, a resumed run) share in one
// folder: each process generates the pool into a private staging folder, then moves every object's
// folder into place unless it is already there (a rename: atomic), and checks that what is there has
// the same bytes as what it generated. So no process ever reads a half-written object, and a folder of
// another spec or seed is an error, never a silent mix.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/dpm/domain_randomization.h"
#include "engine/dpm/randomized_objects.h"

namespace slip {

/// The pool (spec, seed) in `dir` (dir/<name>/<name>.urdf ...). Throws ConfigError naming the object's
/// folder when it holds another object, or when the folder cannot be written.
std::vector<GeneratedObject> PublishObjectPool(const DomainRandomization& spec, uint64_t seed, const std::string& dir);

}  // namespace slip
