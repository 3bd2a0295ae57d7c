#include "engine/dpm/domain_randomization.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "engine/core/config_error.h"
#include "engine/dpm/randomized_objects.h"
#include "engine/sim/object_defaults.h"
#include "engine/sim/robot_model.h"
#include "slip_build_info.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

using ::testing::HasSubstr;

const char* kSpec = R"(format: slipsim-randomization-1
pool_size: 40
shapes: {cylinder: 1, prism: 1, bottle: 1, tube: 1}
materials: {plastic: 1, metal: 1, foam: 1}
object:
  radius_m: [0.015, 0.035]
  length_m: [0.10, 0.22]
  mass_kg: [0.05, 0.30]
  com_offset_m: [-0.01, 0.02]
  friction_scale: [0.9, 1.1]
  patch_scale: [0.8, 1.2]
  prism_sides: [4, 8]
  tube_wall_m: [0.001, 0.004]
demo:
  grasp_offset_m: [-0.002, 0.002]
  opening_offset_units: [-2, 1]
  noise_sigma_counts: [3, 7]
)";

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// relative path -> bytes of every file under dir
std::map<std::string, std::string> Tree(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[std::filesystem::relative(e.path(), dir).string()] = Bytes(e.path().string());
  return out;
}

TEST(DomainRandomization, ReadsTheSpec) {
  testing::TempDir dir;
  const DomainRandomization d = ReadDomainRandomization(dir.Write("spec.yaml", kSpec));
  EXPECT_EQ(d.pool_size, 40);
  EXPECT_EQ(d.shapes.size(), 4u);
  EXPECT_EQ(d.materials.count("foam"), 1u);
  EXPECT_DOUBLE_EQ(d.radius.min, 0.015);
  EXPECT_DOUBLE_EQ(d.radius.max, 0.035);
  EXPECT_DOUBLE_EQ(d.mass.max, 0.30);
  EXPECT_EQ(d.prism_sides.max, 8);
  EXPECT_EQ(d.opening_offset.min, -2);
  EXPECT_DOUBLE_EQ(d.noise_sigma.max, 7.0);
  EXPECT_DOUBLE_EQ(d.tilt.max, DomainRandomization{}.tilt.max);  // absent: the default
}

TEST(DomainRandomization, TheShippedSpecReads) {
  const DomainRandomization d = ReadDomainRandomization(SLIP_SOURCE_DIR "/assets/randomization/default.yaml");
  EXPECT_GE(d.pool_size, 1);
  EXPECT_LE(2.0 * d.radius.max, kGripperStroke);
}

// a bad spec: one line naming the file (and line) and the key
void ExpectBad(const std::string& text, const std::string& key, const std::string& problem) {
  testing::TempDir dir;
  const std::string path = dir.Write("bad.yaml", text);
  try {
    ReadDomainRandomization(path);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr(path));
    EXPECT_THAT(what, HasSubstr(key));
    EXPECT_THAT(what, HasSubstr(problem));
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(DomainRandomization, BadSpecsNameTheFileKeyAndProblem) {
  const std::string f = "format: slipsim-randomization-1\n";
  ExpectBad("pool_size: 3\n", "format", "missing");
  ExpectBad("format: slipsim-scene-1\n", "format", "not a randomization spec");
  ExpectBad(f + "object:\n  radius_m: [0.03, 0.02]\n", "radius_m", "min 0.03 is above max 0.02");
  ExpectBad(f + "object:\n  mass_kg: [-0.1, 0.2]\n", "mass_kg", "out of range");
  ExpectBad(f + "object:\n  radius_m: [0.02, 0.05]\n", "radius_m", "out of range");  // 100 mm > the stroke
  ExpectBad(f + "object:\n  radius_m: 0.02\n", "radius_m", "expected a list of 2 numbers");
  ExpectBad(f + "object:\n  radius_mm: [20, 30]\n", "radius_mm", "unknown key");
  ExpectBad(f + "object:\n  prism_sides: [5, 5]\n", "prism_sides", "no even n");
  ExpectBad(f + "object:\n  radius_m: [0.01, 0.02]\n  tube_wall_m: [0.002, 0.01]\n", "tube_wall_m", "as thick");
  ExpectBad(f + "shapes: {sphere: 1}\n", "shapes", "unknown name 'sphere'");
  ExpectBad(f + "shapes: {cylinder: 0, tube: 0}\n", "shapes", "every weight is zero");
  ExpectBad(f + "materials: {wood: 1}\n", "materials", "unknown name 'wood'");
  ExpectBad(f + "demo:\n  opening_offset_units: [1.5, 2]\n", "opening_offset_units", "not an integer");
  ExpectBad(f + "demo:\n  noise_sigma_counts: [-1, 2]\n", "noise_sigma_counts", "out of range");
  ExpectBad(f + "demo: [1, 2\n", "bad.yaml", "");  // malformed YAML
}

TEST(RandomizedObjects, APoolIsTheSameBytesTwiceAndDoesNotDependOnOrder) {
  testing::TempDir dir;
  DomainRandomization spec = ReadDomainRandomization(dir.Write("spec.yaml", kSpec));
  spec.pool_size = 6;
  const auto a = GenerateObjectPool(spec, 5, dir.Path("a"));
  const auto b = GenerateObjectPool(spec, 5, dir.Path("b"));
  ASSERT_EQ(a.size(), 6u);
  const auto tree_a = Tree(dir.Path("a"));
  EXPECT_EQ(tree_a.size(), 6u * 4u);  // URDF, sidecar, visual OBJ, collision STL each
  EXPECT_EQ(tree_a, Tree(dir.Path("b")));
  // object 4 alone, and a larger pool's first six: the same files
  const GeneratedObject alone = GenerateObject(spec, 5, 4, dir.Path("c"));
  EXPECT_EQ(alone.name, a[4].name);
  EXPECT_EQ(Bytes(alone.urdf), Bytes(a[4].urdf));
  EXPECT_EQ(Bytes(ContactSidecarPath(alone.urdf)), Bytes(ContactSidecarPath(a[4].urdf)));
  spec.pool_size = 8;
  GenerateObjectPool(spec, 5, dir.Path("d"));
  const auto tree_d = Tree(dir.Path("d"));
  for (const auto& [file, bytes] : tree_a) EXPECT_EQ(tree_d.at(file), bytes) << file;
  // another seed, other objects
  spec.pool_size = 6;
  const auto other = GenerateObjectPool(spec, 6, dir.Path("e"));
  EXPECT_NE(other[0].radius, a[0].radius);
}

TEST(RandomizedObjects, DrawsHonourTheRanges) {
  testing::TempDir dir;
  DomainRandomization spec = ReadDomainRandomization(dir.Write("spec.yaml", kSpec));
  spec.pool_size = 200;
  const auto pool = GenerateObjectPool(spec, 9, dir.Path("pool"));
  std::map<std::string, int> shapes, materials;
  double r_lo = 1, r_hi = 0, m_lo = 1, m_hi = 0;
  for (const GeneratedObject& o : pool) {
    ++shapes[o.shape];
    ++materials[o.material];
    r_lo = std::min(r_lo, o.radius);
    r_hi = std::max(r_hi, o.radius);
    m_lo = std::min(m_lo, o.mass);
    m_hi = std::max(m_hi, o.mass);
    EXPECT_GE(o.radius, spec.radius.min - 5e-5);
    EXPECT_LE(o.radius, spec.radius.max + 5e-5);
    EXPECT_LE(2.0 * o.radius, kGripperStroke);
    EXPECT_GE(o.length, spec.length.min - 5e-5);
    EXPECT_LE(o.length, spec.length.max + 5e-5);
    EXPECT_GE(o.mass, spec.mass.min - 5e-4);
    EXPECT_LE(o.mass, spec.mass.max + 5e-4);
    EXPECT_GE(o.com_offset, spec.com_offset.min);
    EXPECT_LE(o.com_offset, spec.com_offset.max);
    EXPECT_GE(o.com_distance, 0.02);
    EXPECT_GE(o.patch_scale, spec.patch_scale.min);
    EXPECT_LE(o.patch_scale, spec.patch_scale.max);
    const MaterialPreset& p = *FindMaterialPreset(o.material);
    EXPECT_GE(o.lateral_friction, p.lateral_friction * spec.friction_scale.min - 0.005);
    EXPECT_LE(o.lateral_friction, p.lateral_friction * spec.friction_scale.max + 0.005);
    EXPECT_EQ(o.deformable, p.deformable);
    if (o.shape == "prism") {
      EXPECT_EQ(o.sides % 2, 0);
      EXPECT_GE(o.sides, 4);
      EXPECT_LE(o.sides, 8);
    }
    if (o.shape == "tube") {
      EXPECT_GE(o.wall, spec.wall_thickness.min - 5e-5);
      EXPECT_LE(o.wall, spec.wall_thickness.max + 5e-5);
    }
    if (o.shape == "bottle") {
      EXPECT_LT(o.neck_radius, o.radius);
    }
  }
  // every shape and material drawn, and the draws spread over the ranges
  EXPECT_EQ(shapes.size(), 4u);
  EXPECT_EQ(materials.size(), 3u);
  EXPECT_LT(r_lo, spec.radius.min + 0.1 * spec.radius.Width());
  EXPECT_GT(r_hi, spec.radius.max - 0.1 * spec.radius.Width());
  EXPECT_LT(m_lo, spec.mass.min + 0.1 * spec.mass.Width());
  EXPECT_GT(m_hi, spec.mass.max - 0.1 * spec.mass.Width());
}

TEST(RandomizedObjects, GeneratedObjectsLoadWithTheirDrawnValues) {
  testing::TempDir dir;
  DomainRandomization spec = ReadDomainRandomization(dir.Write("spec.yaml", kSpec));
  spec.pool_size = 12;
  for (const GeneratedObject& o : GenerateObjectPool(spec, 3, dir.Path("pool"))) {
    const auto model = LoadObjectUrdf(o.urdf);
    ASSERT_TRUE(model->object) << o.name;
    const ObjectInfo& info = *model->object;
    EXPECT_TRUE(info.inferred.empty()) << o.name << ": the sidecar is complete";
    EXPECT_TRUE(info.material_inferred.empty()) << o.name;
    EXPECT_NEAR(model->TotalMass(), o.mass, 1e-9) << o.name;
    EXPECT_NEAR(info.surface_radius, o.radius, 1e-9) << o.name;
    EXPECT_EQ(info.deformable, o.deformable);
    const ContactMaterial& m = model->links[model->root].material;
    EXPECT_NEAR(m.lateral_friction, o.lateral_friction, 1e-12);
    EXPECT_NEAR(m.patch_length, o.patch_length, 1e-9);
    EXPECT_NEAR(m.patch_width, o.patch_width, 1e-9);
  }
}

TEST(RandomizedObjects, ASpecWithNoValidObjectSaysSo) {
  testing::TempDir dir;
  // the COM 50 mm below the centroid of a 60 mm cylinder: below the grasp every time
  const std::string path = dir.Write("spec.yaml",
                                     "format: slipsim-randomization-1\nshapes: {cylinder: 1}\nobject:\n"
                                     "  length_m: [0.06, 0.06]\n  com_offset_m: [-0.05, -0.05]\n");
  const DomainRandomization spec = ReadDomainRandomization(path);
  try {
    GenerateObject(spec, 1, 0, dir.Path("pool"));
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr("no valid object"));
  }
}

TEST(RandomizedObjects, ASpecBuiltInCodeNeedsKnownNames) {
  testing::TempDir dir;
  DomainRandomization spec;  // the defaults generate
  EXPECT_NO_THROW(GenerateObject(spec, 1, 0, dir.Path("pool")));
  spec.materials = {{"wood", 1.0}};
  EXPECT_THROW(GenerateObject(spec, 1, 0, dir.Path("pool")), ConfigError);
}

}  // namespace
}  // namespace slip
