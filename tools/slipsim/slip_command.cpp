#include "tools/slipsim/slip_command.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/core/config_error.h"
#include "engine/scenario/slip_procedure.h"
#include "engine/scenario/slip_trajectory_hash.h"
#include "engine/sim/world_config.h"
#include "tools/slipsim/object_options.h"
#include "tools/slipsim/progress_line.h"
#include "tools/slipsim/gridsearch_many.h"
#include "tools/slipsim/sharded_options.h"

namespace slip::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

nlohmann::json PivotJson(const PivotQuantities& p, double normal_force) {
  return {{"mass_kg", p.mass},
          {"com_distance_m", p.com_distance},
          {"inertia_about_grasp_axis_kg_m2", p.inertia_about_axis},
          {"friction_combined", p.friction},
          {"patch_mean_radius_m", p.patch_mean_radius},
          {"kinetic_ratio", p.rubber.kinetic_ratio},
          {"rate_strengthening", p.rubber.rate_strengthening},
          {"reference_slip_speed_m_s", p.rubber.reference_speed},
          {"limit_surface", p.limit_surface},
          {"torsional_limit_per_pad_n_m", p.TorsionalLimit(normal_force)},
          {"gravity_torque_max_n_m", p.mass * 9.81 * p.com_distance}};
}

void WriteCsv(const std::string& file, const SlipResult& r) {
  std::ofstream out(file);
  if (!out) ThrowConfigError({file, 0, "", ""}, "cannot write the CSV file", "check the folder exists");
  out << "t_s,angle_deg,label_deg,normal_force_0_n,normal_force_1_n";
  for (int i = 0; i < kFrameTaxels; ++i) out << ",s" << i;
  out << ",d0,d1\n";
  for (const SlipSample& s : r.samples) {
    out << fmt::format("{:.3f},{:.4f},{:.4f},{:.4f},{:.4f}", s.time, s.angle * kRadToDeg, s.label_angle * kRadToDeg,
                       s.normal_force[0], s.normal_force[1]);
    for (uint16_t v : s.frame.s) out << ',' << v;
    out << ',' << s.frame.d[0] << ',' << s.frame.d[1] << '\n';
  }
}

std::string Seconds(double t) { return t < 0.0 ? std::string("never") : fmt::format("{:.2f} s", t); }

}  // namespace

void PrintSlipResult(const SlipResult& r, const SlipRigConfig& rig, const SlipProcedureConfig& p, bool json) {
  const double n_mean = 0.5 * (r.force_at_slope[0] + r.force_at_slope[1]);
  const bool held = p.grip_force.has_value();
  if (json) {
    nlohmann::json traj = nlohmann::json::array();
    for (const SlipSample& s : r.samples) traj.push_back({s.time, s.angle * kRadToDeg});
    nlohmann::json j{{"object", rig.object_urdf},
                     {"opening_units", held ? nlohmann::json(nullptr) : nlohmann::json(p.opening_units)},
                     {"grip_force_n", held ? nlohmann::json(*p.grip_force) : nlohmann::json(nullptr)},
                     {"seed", rig.seed},
                     {"grasp_position", r.grasp_position},
                     {"commanded_position", r.commanded_position},
                     {"validated", r.validated},
                     {"failed", r.failed},
                     {"failure", r.failure},
                     {"time_to_90_s", r.time_to_90 < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.time_to_90)},
                     {"time_to_180_s", r.time_to_180 < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.time_to_180)},
                     {"max_angle_deg", r.max_angle * kRadToDeg},
                     {"pad_normal_force_n", {r.force_at_slope[0], r.force_at_slope[1]}},
                     {"model", PivotJson(r.pivot, n_mean)},
                     {"trajectory_hash", fmt::format("{:016x}", SlipTrajectoryHash(r))},
                     {"trajectory_t_s_angle_deg", traj}};
    std::cout << j.dump(1) << "\n";
    return;
  }
  fmt::print("object {}: {} -> time to 90 deg {}, to 180 deg {}, max {:.1f} deg{}\n", rig.object_urdf,
             held ? fmt::format("hold {:.2f} N", *p.grip_force)
                  : fmt::format("grasp at {} then open {} (-> {})", r.grasp_position, p.opening_units,
                                r.commanded_position),
             Seconds(r.time_to_90), Seconds(r.time_to_180), r.max_angle * kRadToDeg,
             r.failed ? " FAILED: " + r.failure : "");
  fmt::print("pad normal force at the slope {:.2f} / {:.2f} N; validated by touch: {}\n", r.force_at_slope[0],
             r.force_at_slope[1], r.validated ? "yes" : "no");
  const PivotQuantities& q = r.pivot;
  fmt::print("model: m {:.4f} kg, d {:.4f} m, I_axis {:.3e} kg m^2, mu {:.3f}, r_mean {:.2f} mm, "
             "static tau_max/pad {:.4f} N m at {:.2f} N, m g d {:.4f} N m; rubber: kappa {:.2f}, c {:.2f}, v0 {:.1f} mm/s\n",
             q.mass, q.com_distance, q.inertia_about_axis, q.friction, q.patch_mean_radius * 1e3,
             q.TorsionalLimit(n_mean), n_mean, q.mass * 9.81 * q.com_distance, q.rubber.kinetic_ratio,
             q.rubber.rate_strengthening, q.rubber.reference_speed * 1e3);
  for (size_t i = 0; i < r.samples.size(); i += 50)
    fmt::print("  t {:6.2f} s  angle {:8.2f} deg\n", r.samples[i].time, r.samples[i].angle * kRadToDeg);
  fmt::print("trajectory hash {:016x}\n", SlipTrajectoryHash(r));
}

void AddSlipCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("slip", "Run one free slip: full grasp, open, initial slope, nothing stops it");
  struct Options {
    std::string object;
    int open = -1;
    double force = -1.0;
    double seconds = 7.0;
    uint64_t seed = 1;
    bool json = false;
    std::string csv;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--object", o->object, "Object id (see `slipsim objects`) or an object URDF")->required();
  auto* open = cmd->add_option("--open", o->open, "Units to open after the full grasp (0..255)")->check(CLI::Range(0, 255));
  auto* force = cmd->add_option("--grip-force-n", o->force, "Hold this normal force per finger instead [N]")
                    ->check(CLI::Range(0.0, 235.0));
  open->excludes(force);
  cmd->add_option("--seconds", o->seconds, "Free slip duration after the slope starts [s]")->check(CLI::Range(0.1, 60.0));
  cmd->add_option("--seed", o->seed, "Random seed (sensor noise, label model)");
  cmd->add_flag("--json", o->json, "Print JSON");
  cmd->add_option("--csv", o->csv, "Write the 100 Hz trajectory and all 58 tactile values to this CSV");
  AddObjectDefaultsOptions(cmd);
  cmd->callback([o] {
    if (o->open < 0 && o->force < 0.0) throw CLI::ValidationError("--open or --grip-force-n", "give one of them");
    SlipRigConfig rig;
    rig.object_urdf = ResolveObjectUrdf(o->object);
    NoteInferredObject(rig.object_urdf);
    rig.seed = o->seed;
    SlipProcedureConfig p;
    p.opening_units = std::max(0, o->open);
    if (o->force >= 0.0) p.grip_force = o->force;
    p.seconds = o->seconds;
    const SlipResult r = RunSlip(rig, p);
    if (!o->csv.empty()) WriteCsv(o->csv, r);
    PrintSlipResult(r, rig, p, o->json);
    if (r.failed) throw CLI::RuntimeError(1);
  });
}

void AddGridSearchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("gridsearch", "Find the opening (0..15 units) at which an object slips past 90 deg within 7 s");
  struct Options {
    std::string object, objects, out;
    bool json = false;
    uint64_t seed = 1;
    double dt_ms = WorldConfig{}.dt * 1e3;
    int jobs = 0;
    scale::ShardedRunOptions run;
  };
  auto o = std::make_shared<Options>();
  auto* one = cmd->add_option("--object", o->object, "Object id or URDF");
  auto* many = cmd->add_option("--objects", o->objects,
                               "Many objects (comma-separated ids or URDFs, or @FILE with one per line): one an item, "
                               "spread over threads and MPI processes");
  one->excludes(many);
  cmd->add_option("--seed", o->seed, "Random seed");
  cmd->add_option("--dt-ms", o->dt_ms,
                  "Physics step [ms] (the openings hold for the step they were searched at; a calibration file records it)")
      ->check(CLI::Range(0.01, 10.0));
  cmd->add_option("--jobs", o->jobs, "Worker threads per process (0 = the cores, shared among the processes here)");
  cmd->add_option("--out", o->out, "With --objects: write the results (a JSON array in the order given); runs in blocks");
  cmd->add_flag("--json", o->json, "Print JSON");
  AddShardedRunOptions(cmd, o->run, 1);
  AddObjectDefaultsOptions(cmd);
  cmd->callback([o] {
    if (o->object.empty() && o->objects.empty()) throw CLI::ValidationError("--object or --objects", "give one of them");
    if (!o->object.empty()) {
      SlipRigConfig rig;
      rig.object_urdf = ResolveObjectUrdf(o->object);
      NoteInferredObject(rig.object_urdf);
      rig.seed = o->seed;
      rig.world.dt = o->dt_ms * 1e-3;
      ProgressLine progress(!o->json);
      const GridSearchResult g = GridSearchOpening(rig, 15, 7.0, [&](int n) {
        progress.Update("gridsearch", n, 16, fmt::format("trying opening {}", n));
      });
      progress.Finish();
      if (o->json) {
        std::cout << GridSearchJson(rig.object_urdf, g, rig.world.dt).dump(1) << "\n";
      } else {
        PrintGridSearch(GridSearchJson(rig.object_urdf, g, rig.world.dt));
      }
      return;
    }
    RunManyGridSearches(ReadObjectList(o->objects), o->seed, o->dt_ms * 1e-3, o->jobs, o->out, o->run, o->json);
  });
}

}  // namespace slip::cli
