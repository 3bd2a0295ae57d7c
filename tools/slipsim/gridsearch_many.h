#pragma once
// `slipsim gridsearch`: one object's result as JSON and as a line, and the grid search of many objects
// (--objects) as a sharded run: one object an item, spread over threads and MPI processes, in blocks.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "engine/scale/sharded_run.h"
#include "engine/scenario/slip_procedure.h"

namespace slip::cli {

/// One grid search as JSON; `dt` [s] the physics step it ran at (recorded as dt_ms).
nlohmann::json GridSearchJson(const std::string& urdf, const GridSearchResult& g, double dt);
void PrintGridSearch(const nlohmann::json& result);

/// "a,b,c" or "@FILE" (one id or URDF a line; blank lines and # comments skipped).
std::vector<std::string> ReadObjectList(const std::string& spec);

/// The grid search of every object; results in the order given, to `out` (JSON array) when set, and
/// printed (lines or, with `json`, the array) by rank 0.
void RunManyGridSearches(const std::vector<std::string>& objects, uint64_t seed, double dt, int jobs,
                         const std::string& out, const scale::ShardedRunOptions& run, bool json);

}  // namespace slip::cli
