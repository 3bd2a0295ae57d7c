#include "engine/dpm/randomized_demo_factory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_dataset_file.h"
#include "engine/sim/slip_rig.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

const char* kSpec = R"(format: slipsim-randomization-1
pool_size: 3
shapes: {cylinder: 1, bottle: 1, tube: 1}
materials: {plastic: 1}
object:
  radius_m: [0.018, 0.024]
  length_m: [0.12, 0.16]
  mass_kg: [0.12, 0.16]
demo:
  grasp_offset_m: [-0.002, 0.001]
  tilt_rad: [0.0, 0.005]
  friction_scale: [0.98, 1.0]
  opening_offset_units: [-1, 2]
  baseline_spread_counts: [8, 12]
  noise_sigma_counts: [2, 3]
)";

struct Fixture {
  testing::TempDir dir;
  DomainRandomization spec;
  std::vector<GeneratedObject> pool;
  std::map<std::string, int> openings;
  DpmCollectConfig config;
  Fixture() {
    spec = ReadDomainRandomization(dir.Write("spec.yaml", kSpec));
    pool = GenerateObjectPool(spec, 2, dir.Path("pool"));
    // objects 0 and 1 with openings (one at the top of the range: offsets clamp), object 2 none
    openings = {{pool[0].urdf, 6}, {pool[1].urdf, 15}};
    config.seed = 21;
    config.demos = 3;
    config.jobs = 2;
    config.max_seconds = 0.6;
    config.stall_seconds = 0.0;
  }
};

TEST(RandomizedDemoFactory, AGeneratedObjectStepsInTheRig) {
  Fixture f;
  SlipRigConfig rig;
  rig.object_urdf = f.pool[0].urdf;
  SlipRig r(rig);
  for (int i = 0; i < 200; ++i) r.Step();
  EXPECT_NEAR(r.pivot().mass, f.pool[0].mass, 1e-9);
  EXPECT_NEAR(r.pivot().com_distance, f.pool[0].com_distance, 1e-6);
  EXPECT_TRUE(std::isfinite(r.truth().angle));
}

TEST(RandomizedDemoFactory, DrawsComeFromTheDemoSeedAloneAndHonourTheRanges) {
  Fixture f;
  const DpmDemoFactory factory = RandomizedDemoFactory(f.config, f.spec, f.pool, f.openings);
  std::set<std::string> objects;
  for (int i = 0; i < 40; ++i) {
    const DpmDemonstration a = factory(i).info;
    const DpmDemonstration b = factory(i).info;  // again, and out of order
    EXPECT_EQ(a.randomization, b.randomization);
    EXPECT_EQ(a.object, b.object);
    EXPECT_EQ(a.seed, DpmDemoSeed(21, i));
    objects.insert(a.object);
    EXPECT_NE(a.object, f.pool[2].urdf) << "an object without an opening is never drawn";
    EXPECT_GE(a.grasp_offset, -0.002);
    EXPECT_LE(a.grasp_offset, 0.001);
    EXPECT_GE(a.object_tilt, 0.0);
    EXPECT_LE(a.object_tilt, 0.005);
    EXPECT_GE(a.friction_scale, 0.98);
    EXPECT_LE(a.friction_scale, 1.0);
    EXPECT_GE(a.baseline_spread, 8.0);
    EXPECT_LE(a.baseline_spread, 12.0);
    const double noise = a.randomization.at("noise_sigma_counts");
    EXPECT_GE(noise, 2.0);
    EXPECT_LE(noise, 3.0);
    const int grid = static_cast<int>(a.randomization.at("grid_opening_units"));
    const int offset = static_cast<int>(a.randomization.at("opening_offset_units"));
    EXPECT_GE(offset, -1);
    EXPECT_LE(offset, 2);
    EXPECT_EQ(a.opening_units, std::clamp(grid + offset, 0, 15));
    EXPECT_LE(a.opening_units, 15);
    EXPECT_EQ(a.randomization.count("object_mass_kg"), 1u);
  }
  EXPECT_EQ(objects.size(), 2u);
}

TEST(RandomizedDemoFactory, NoObjectWithAnOpeningIsAnError) {
  Fixture f;
  EXPECT_THROW(RandomizedDemoFactory(f.config, f.spec, f.pool, {}), ConfigError);
}

TEST(RandomizedDemoFactory, CollectRecordsFramesAndTheFileKeepsTheDraws) {
  Fixture f;
  f.openings = {{f.pool[0].urdf, 6}};
  const DpmCollectResult r = CollectDemonstrations(f.config, RandomizedDemoFactory(f.config, f.spec, f.pool, f.openings));
  ASSERT_EQ(r.demos.size(), 3u);
  for (const DpmDemonstration& d : r.demos) {
    EXPECT_GT(d.frames(), 30);
    EXPECT_EQ(d.object, f.pool[0].urdf);
    EXPECT_FALSE(d.randomization.empty());
  }
  DpmDataset ds;
  ds.collect_seed = 21;
  ds.demos = r.demos;
  const std::string file = f.dir.Path("randomized.h5");
  WriteDpmDataset(file, ds);
  const DpmDataset back = ReadDpmDataset(file);
  ASSERT_EQ(back.demos.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.demos[i].randomization, r.demos[i].randomization);
    EXPECT_EQ(back.demos[i].static_frames, r.demos[i].static_frames);
  }
  // a plain demo stores no draws and reads back none
  DpmDataset plain;
  plain.demos = {r.demos[0]};
  plain.demos[0].randomization.clear();
  WriteDpmDataset(f.dir.Path("plain.h5"), plain);
  EXPECT_TRUE(ReadDpmDataset(f.dir.Path("plain.h5")).demos[0].randomization.empty());
}

}  // namespace
}  // namespace slip
