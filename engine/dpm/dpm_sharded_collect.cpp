#include "engine/dpm/dpm_sharded_collect.h"

#include <fmt/format.h>

#include <cstdio>
#include <optional>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_dataset_file.h"
#include "engine/scale/block_stage.h"
#include "engine/scale/file_digest.h"
#include "engine/scenario/slip_procedure.h"
#include "engine/sim/model_source_files.h"
#include "engine/sim/slip_rig.h"
#include "slip_build_info.h"

namespace slip {
namespace {

constexpr const char* kDemoStage = "demos";

nlohmann::json CollectFingerprint(const DpmCollectConfig& c, const nlohmann::json& extra, int block_size) {
  nlohmann::json openings = nlohmann::json::object();
  for (const auto& [o, n] : c.openings) openings[o] = n;
  std::vector<std::string> urdfs;
  for (const std::string& o : c.objects) urdfs.push_back(ResolveObjectUrdf(o));  // unknown ids throw here
  return {{"command", "collect"},
          {"version", SLIP_VERSION},
          {"seed", c.seed},
          {"demos", c.demos},
          {"objects", c.objects},
          {"model_files_digest", scale::FilesDigest(SlipRigSourceFiles(SlipRigConfig{}, urdfs))},
          {"object_defaults", ProcessObjectDefaultsText()},
          {"openings_given", openings},
          {"grasp_offset_range_m", c.grasp_offset_range},
          {"tilt_range_rad", c.tilt_range},
          {"friction_range", c.friction_range},
          {"baseline_spread_counts", c.baseline_spread},
          {"max_seconds", c.max_seconds},
          {"stall_seconds", c.stall_seconds},
          {"rest_seconds", c.rest_seconds},
          {"baseline_frames", c.baseline_frames},
          {"slope_rad", c.slope},
          {"block_size", block_size},
          {"drop_objects_that_never_slip", c.drop_objects_that_never_slip},
          {"extra", extra}};
}

// one demonstration, or nothing when it failed physically
std::optional<DpmDemonstration> RecordOne(const DpmCollectConfig& c, const DpmDemoFactory& factory, int i) {
  const DpmRecordConfig record = RecordConfigOf(c);
  DpmDemoSetup setup = factory(i);
  DpmRecording r = RecordDemonstration(*setup.robot, *setup.controller, *setup.labels, record, std::move(setup.info));
  setup.robot->Disconnect();
  if (r.failed) return std::nullopt;
  return std::move(r.demo);
}

}  // namespace

void MergeDemoBlocks(const scale::BlockDirectory& dir, const scale::BlockPlan& plan, const std::string& out,
                     uint64_t collect_seed, DpmShardedCollectResult& result) {
  // check every block before writing anything
  std::vector<std::string> paths;
  std::vector<int> skipped;  // per block
  int left_out = 0;
  for (int k = 0; k < plan.blocks(); ++k) {
    const scale::BlockRange r = plan.Block(k);
    const std::string path = dir.BlockPath(kDemoStage, k, "h5");
    if (!scale::BlockDirectory::Exists(path))
      throw ConfigError(path + ": missing block (compute it: rerun with --resume, or --blocks " + std::to_string(k) + ")");
    nlohmann::json block;
    try {
      block = nlohmann::json::parse(ReadDpmDatasetAttribute(path, "block"));
    } catch (const nlohmann::json::exception&) {
      throw ConfigError(path + ": not a block of a sharded collect (no block attribute)");
    }
    dir.CheckFingerprint(path, block.value("fingerprint", nlohmann::json()));
    if (block.value("stage", "") != kDemoStage || block.value("block", -1) != k || block.value("first", -1) != r.first ||
        block.value("count", -1) != r.count)
      throw ConfigError(fmt::format("{}: not block {} (demos {}..{})", path, k, r.first, r.first + r.count - 1));
    skipped.push_back(block.value("skipped", 0));
    left_out += skipped.back();
    paths.push_back(path);
  }
  const std::string temp = dir.TempPath(out);
  int demos = 0;
  try {
    DpmDatasetWriter writer(temp, {100.0, collect_seed});
    for (int k = 0; k < plan.blocks(); ++k) {
      const DpmDataset block = ReadDpmDataset(paths[static_cast<size_t>(k)]);
      const int skipped_here = skipped[static_cast<size_t>(k)];
      if (static_cast<int>(block.demos.size()) + skipped_here != plan.Block(k).count)
        throw ConfigError(fmt::format("{}: holds {} demos and {} skipped, the block has {}", paths[static_cast<size_t>(k)],
                                      block.demos.size(), skipped_here, plan.Block(k).count));
      for (const DpmDemonstration& d : block.demos) {
        writer.Append(d);
        result.frames += d.frames();
        result.reached_180 += d.time_to_180 >= 0.0 ? 1 : 0;
      }
      demos += static_cast<int>(block.demos.size());
    }
    writer.Finish();
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
  dir.Commit(temp, out);
  result.skipped = left_out;
  result.demos = demos;
}

DpmShardedCollectResult CollectDemonstrationsToFile(const DpmCollectConfig& c, const std::string& out,
                                                    const scale::ShardedRunOptions& run,
                                                    const nlohmann::json& fingerprint,
                                                    const DpmFactoryMaker& make_factory,
                                                    const DpmCollectProgress& progress) {
  if (c.objects.empty()) throw ConfigError("collect: no objects given");
  if (c.demos < 1) throw ConfigError("collect: --demos must be at least 1");
  scale::ProcessGroup& group = scale::ProcessGroup::World();
  const scale::BlockMode mode = scale::ModeOf(run);
  const int block_size = run.block_size > 0 ? run.block_size : kDpmDemosPerBlock;
  const scale::BlockPlan demo_plan(c.demos, block_size);
  std::optional<std::vector<int>> selected;
  if (mode == scale::BlockMode::kSelected) selected = scale::ParseBlockSelection(run.blocks, demo_plan.blocks(), "--blocks");
  scale::BlockDirectory dir(group, scale::BlockDirFor(run, out), CollectFingerprint(c, fingerprint, block_size), mode);
  const int threads = scale::ThreadsPerProcess(run.threads > 0 ? run.threads : c.jobs);

  // 1. openings: given, or grid-searched (one object an item)
  DpmShardedCollectResult result;
  std::vector<std::string> to_search;
  for (const std::string& o : c.objects) {
    if (auto it = c.openings.find(o); it != c.openings.end()) {
      result.openings[o] = it->second;
    } else if (std::find(to_search.begin(), to_search.end(), o) == to_search.end()) {
      to_search.push_back(o);
    }
  }
  if (!to_search.empty()) {
    scale::StageOptions search;
    search.threads = threads;
    if (progress && group.rank() == 0) search.progress = [&](int d, int t) { progress("gridsearch", d, t); };
    const std::vector<nlohmann::json> found = scale::RunJsonStage(
        group, &dir, "openings", scale::BlockPlan(static_cast<int>(to_search.size()), 1), search, [&](int k) {
          SlipRigConfig rig;
          rig.object_urdf = ResolveObjectUrdf(to_search[static_cast<size_t>(k)]);
          return nlohmann::json{{"object", to_search[static_cast<size_t>(k)]},
                                {"opening_units", GridSearchOpening(rig).opening_units}};
        });
    for (const nlohmann::json& f : found) {
      const std::string object = f.at("object").get<std::string>();
      const int units = f.at("opening_units").get<int>();
      if (units < 0 && c.drop_objects_that_never_slip) continue;
      if (units < 0)
        throw ConfigError(object + ": object: does not slip past 90 deg within 7 s at any opening 0..15");
      result.openings[object] = units;
    }
  }

  // 2. the demos, block by block
  const DpmDemoFactory factory = make_factory ? make_factory(result.openings) : SimDemoFactory(c, result.openings);
  scale::StageOptions demos;
  demos.threads = threads;
  demos.selected = selected;
  if (progress && group.rank() == 0) demos.progress = [&](int d, int t) { progress("demos", d, t); };
  const nlohmann::json fp = dir.fingerprint();
  scale::ComputeBlocks<std::optional<DpmDemonstration>>(
      group, dir, kDemoStage, "h5", demo_plan, demos, [&](int i) { return RecordOne(c, factory, i); },
      [&](const std::string& temp, const scale::BlockRange& r, std::vector<std::optional<DpmDemonstration>>& items) {
        DpmDatasetWriter writer(temp, {100.0, c.seed});
        int skipped = 0;
        for (const auto& d : items) {
          if (d) {
            writer.Append(*d);
          } else {
            ++skipped;
          }
        }
        writer.SetAttribute("block", nlohmann::json{{"stage", kDemoStage}, {"block", r.index}, {"first", r.first},
                                                    {"count", r.count}, {"skipped", skipped}, {"fingerprint", fp}}
                                         .dump());
        writer.Finish();
        ++result.computed_blocks;
      });
  if (mode == scale::BlockMode::kSelected) return result;

  // 3. the merge, in index order, on rank 0
  scale::AgreeOnErrors(group, [&] {
    if (group.rank() != 0) return;
    MergeDemoBlocks(dir, demo_plan, out, c.seed, result);
    result.merged = true;
    if (!run.keep_blocks) dir.Remove();
  });
  return result;
}

}  // namespace slip
