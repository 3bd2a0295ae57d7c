#pragma once
// A domain-randomization spec (YAML, format slipsim-randomization-1, README "Domain randomization"):
// what generated objects to draw (shapes with weights, ranges of size, mass, centre of mass, friction
// and contact patch, material presets) and the ranges of the per-demonstration settings (grasp
// position, tilt, friction, opening around the grid-searched one, sensor baseline spread and noise).
// Every range is [min, max] with min <= max; each draw is uniform in its range.

#include <map>
#include <string>

namespace slip {

/// A closed interval of one drawn quantity (unit: that of its key).
struct DrawRange {
  double min = 0.0;
  double max = 0.0;
  double Width() const { return max - min; }
};

/// An integer interval (both ends included).
struct DrawIntRange {
  int min = 0;
  int max = 0;
};

struct DomainRandomization {
  std::string source;                    // the file read (for messages)
  int pool_size = 16;                    // distinct objects to generate [-]
  // cylinder, prism, bottle, tube -> weight (>= 0, one > 0) [-]
  std::map<std::string, double> shapes{{"cylinder", 1.0}, {"prism", 1.0}, {"bottle", 1.0}, {"tube", 1.0}};
  // material preset (plastic, metal, cardboard, foam) -> weight (>= 0, one > 0) [-]
  std::map<std::string, double> materials{{"plastic", 1.0}, {"metal", 1.0}};

  // objects (per object, from the object's own seed)
  DrawRange radius{0.016, 0.032};        // half the width across the grasp axis [m]
  DrawRange length{0.10, 0.20};          // along the long axis [m]
  DrawRange mass{0.06, 0.25};            // [kg]
  DrawRange com_offset{-0.01, 0.01};     // COM from the uniform solid's centroid along the long axis,
                                         // + toward the far end (contents) [m]
  DrawRange friction_scale{0.95, 1.05};  // x the preset's Coulomb coefficient [-]
  DrawRange patch_scale{0.9, 1.1};       // x the preset's contact patch length and width [-]
  DrawIntRange prism_sides{4, 8};        // n of a prism's regular n-gon section (even n only) [-]
  DrawRange neck_radius_ratio{0.35, 0.6};  // bottle neck radius / body radius [-]
  DrawRange neck_length_ratio{0.15, 0.3};  // bottle neck (with shoulder) / total length [-]
  DrawRange wall_thickness{0.001, 0.003};  // tube wall [m]

  // demonstrations (per demo, from DpmDemoSeed(collect seed, index))
  DrawRange grasp_offset{-0.002, 0.002};  // grasp position along the object [m]
  DrawRange tilt{-0.0087, 0.0087};        // initial in-hand angle [rad]
  DrawRange demo_friction_scale{0.99, 1.01};  // friction of this demo relative to the object's [-]
  DrawIntRange opening_offset{-1, 1};     // added to the object's grid-searched opening [units]
  DrawRange baseline_spread{10.0, 20.0};  // per-taxel baseline sigma [counts]
  DrawRange noise_sigma{4.0, 6.0};        // static taxel noise sigma [counts]
};

/// The shapes a spec may name: cylinder, prism, bottle, tube.
const char* DomainShapeNames();

/// Reads a spec; every key optional except `format` (absent keys keep the defaults above). Throws
/// ConfigError naming the file, line and key for unknown keys, wrong types, a range with min > max or
/// a value of the wrong sign, unknown shapes or materials, all weights zero, an object wider than the
/// gripper's stroke allows or a tube wall as thick as its radius.
DomainRandomization ReadDomainRandomization(const std::string& path);

}  // namespace slip
