// The slip rig against the analytic pivot model (engine/README.md "Physics notes"), and its sensors.

#include "engine/sim/slip_rig.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "engine/core/config_error.h"
#include "engine/core/pivot_model.h"
#include "engine/sim/tool_rotation_drive.h"
#include "tests/support/inline_urdf.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

SlipRigConfig RigFor(const std::string& object, double tilt) {
  SlipRigConfig c;
  c.object_urdf = ResolveObjectUrdf(object);
  c.object_tilt = tilt;
  return c;
}

// holds the object, squeezes with `force` per pad, lets go: the free pivot from rest at the tilt
struct FreePivot {
  double time_to_90 = -1.0;   // [s] after release
  double time_to_150 = -1.0;  // [s] after release
  double max_slip = 0.0;      // linear slip of the grasp point [m]
  double worst_shear_error = 0.0;  // largest |sum of pad shear - m |a_com - g|| / (m g) while turning [-]
  PivotQuantities pivot;
  double force = 0.0;         // measured per pad at release [N]
};

FreePivot RunFreePivot(SlipRigConfig config, double force, double seconds) {
  SlipRig rig(config);
  rig.HoldObject(true);
  rig.CommandGripperForce(force);
  for (int i = 0; i < 400; ++i) rig.Step();
  FreePivot out;
  out.pivot = rig.pivot();
  out.force = 0.5 * (rig.truth().normal_force[0] + rig.truth().normal_force[1]);
  rig.HoldObject(false);
  const double t0 = rig.time();
  const double slip0 = rig.truth().slip_distance;
  const double dt = config.world.dt;
  const int body = rig.object_body(), root = rig.object_model().root;
  Eigen::Vector3d v_prev = rig.world().LinkComLinearVelocity(body, root);
  const Eigen::Vector3d g = config.world.gravity;
  for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
    EXPECT_EQ(rig.Step(), StepStatus::kOk);
    const SlipRigTruth& t = rig.truth();
    out.max_slip = std::max(out.max_slip, std::abs(t.slip_distance - slip0));
    // the pads hold the COM on its path: their shear sums to m (a_com - g) in the pad plane
    const Eigen::Vector3d v = rig.world().LinkComLinearVelocity(body, root);
    const double carried = out.pivot.mass * ((v - v_prev) / dt - g).norm();
    v_prev = v;
    if (i > 20 && t.angle > 20.0 * kDeg && t.angle < 150.0 * kDeg)
      out.worst_shear_error = std::max(out.worst_shear_error, std::abs(t.tangential_force[0] + t.tangential_force[1] - carried) /
                                                                  (out.pivot.mass * g.norm()));
    if (out.time_to_90 < 0.0 && t.angle >= M_PI / 2) out.time_to_90 = rig.time() - t0;
    if (out.time_to_150 < 0.0 && t.angle >= 150.0 * kDeg) out.time_to_150 = rig.time() - t0;
  }
  return out;
}

// the pivot ODE with the rig's own pad law at the measured normal force
PivotTrajectory OdeOf(const FreePivot& sim, double tilt, double seconds) {
  PivotParameters p;
  p.mass = sim.pivot.mass;
  p.com_distance = sim.pivot.com_distance;
  p.inertia_about_axis = sim.pivot.inertia_about_axis;
  PivotPadContact pad;
  pad.rubber = sim.pivot.rubber;
  pad.static_friction = sim.pivot.friction;
  pad.normal_force = sim.force;
  pad.patch_mean_radius = sim.pivot.patch_mean_radius;
  pad.limit_surface = sim.pivot.limit_surface;
  p.pad = pad;
  return SimulatePivot(p, tilt, 0.0, seconds, 1e-4);
}

TEST(SlipRigTest, CoulombPivotFollowsTheOdeAtThreeGripForces) {
  // rigid Training B, Coulomb torsion only (no breakaway, no rate part, no limit-surface coupling)
  const double tilt = 30.0 * kDeg;
  SlipRigConfig config = RigFor("train_b", tilt);
  config.rubber = RubberPadFriction{1.0, 0.0, 0.03};
  config.limit_surface = false;
  // critical force at 30 deg: m g d sin(30 deg) / (2 mu r_mean) = 3.7 N
  for (double force : {2.0, 2.7, 3.3}) {
    const FreePivot sim = RunFreePivot(config, force, 3.0);
    EXPECT_NEAR(sim.force, force, 0.02 * force);
    const double ode = OdeOf(sim, tilt, 3.0).TimeToReach(M_PI / 2);
    ASSERT_GT(sim.time_to_90, 0.0) << "force " << force;
    EXPECT_NEAR(sim.time_to_90 / ode, 1.0, 0.05) << "force " << force << " N: sim " << sim.time_to_90
                                                 << " s, ODE " << ode << " s";
    EXPECT_LT(sim.max_slip, 5e-3);  // the grasp holds linearly (within 5 mm) while it turns
  }
}

TEST(SlipRigTest, DefaultModelFollowsItsOdeAtThreeGripForces) {
  // the model every experiment runs: breakaway, rate-strengthening rubber, limit-surface coupling
  const double tilt = 30.0 * kDeg;
  const SlipRigConfig config = RigFor("train_b", tilt);
  // the static hold at 30 deg under the weight needs about 2.3 N per pad: all three break away
  for (double force : {1.8, 2.0, 2.2}) {
    const FreePivot sim = RunFreePivot(config, force, 8.0);
    EXPECT_NEAR(sim.force, force, 0.02 * force);
    const PivotTrajectory ode = OdeOf(sim, tilt, 8.0);
    ASSERT_GT(sim.time_to_150, 0.0) << "force " << force;
    EXPECT_NEAR(sim.time_to_90 / ode.TimeToReach(M_PI / 2), 1.0, 0.05)
        << "force " << force << " N: sim " << sim.time_to_90 << " s, ODE " << ode.TimeToReach(M_PI / 2) << " s";
    EXPECT_NEAR(sim.time_to_150 / ode.TimeToReach(150.0 * kDeg), 1.0, 0.05)
        << "force " << force << " N: sim " << sim.time_to_150 << " s, ODE " << ode.TimeToReach(150.0 * kDeg) << " s";
    EXPECT_LT(sim.max_slip, 5e-3);
    EXPECT_LT(sim.worst_shear_error, 0.05) << "force " << force;  // the pads carry weight and inertia
    RecordProperty(fmt::format("at_{:.1f}_N", force),
                   fmt::format("t90 sim {:.3f} ODE {:.3f} s; t150 sim {:.3f} ODE {:.3f} s; shear error {:.3f} m g",
                               sim.time_to_90, ode.TimeToReach(M_PI / 2), sim.time_to_150,
                               ode.TimeToReach(150.0 * kDeg), sim.worst_shear_error));
  }
}

TEST(SlipRigTest, FullGraspHoldsTheObjectWithinHalfADegreeForFiveSeconds) {
  SlipRig rig(RigFor("train_a", 0.0));
  rig.HoldObject(true);
  rig.CommandGripper(255, 255, 255);
  for (int i = 0; i < 300; ++i) rig.Step();
  rig.HoldObject(false);
  ToolRotationDrive drive(rig);
  drive.Command(10.0 * kDeg);
  for (int i = 0; i < 500; ++i) drive.Step();
  const double start = rig.truth().angle;
  for (int i = 0; i < 5000; ++i) ASSERT_EQ(drive.Step(), StepStatus::kOk);
  EXPECT_LT(std::abs(rig.truth().angle - start), 0.5 * kDeg);
  EXPECT_GT(rig.truth().normal_force[0], 200.0);
  EXPECT_EQ(rig.gripper_status().g_obj, 2);  // stopped on the object while closing
}

TEST(SlipRigTest, TactileFramesComeAt100HzAndFeelTheGrip) {
  SlipRig rig(RigFor("train_b", 0.0));
  rig.HoldObject(true);
  rig.CommandGripperForce(20.0);
  int frames = 0;
  for (int i = 0; i < 500; ++i) {
    rig.Step();
    frames += rig.tactile().FrameReady() ? 1 : 0;
  }
  EXPECT_EQ(frames, 50);
  // both pads: the static counts above baseline sum to gain x normal force (5 %)
  const TactileSensor& t = rig.tactile();
  for (int p = 0; p < 2; ++p) {
    double sum = 0.0;
    for (int i = 0; i < kTaxelsPerPad; ++i) sum += t.frame().s[p * 28 + i] - t.baselines()[p * 28 + i];
    EXPECT_NEAR(sum / t.settings().counts.gain, rig.truth().normal_force[p], 0.05 * rig.truth().normal_force[p]);
  }
}

TEST(SlipRigTest, SameSeedSameRunAndTheLabelModelMatchesThePaper) {
  auto run = [](uint64_t seed) {
    SlipRigConfig config = RigFor("train_b", 0.0);
    config.seed = seed;
    SlipRig rig(config);
    rig.CommandGripperForce(1.0);
    ToolRotationDrive drive(rig);
    drive.Command(10.0 * kDeg);
    std::vector<double> out;
    for (int i = 0; i < 1500; ++i) {
      drive.Step();
      out.push_back(rig.truth().angle);
      if (rig.tactile().FrameReady())
        for (uint16_t v : rig.tactile().frame().s) out.push_back(v);
    }
    return out;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));

  AccelerometerLabelModel label;
  label.Reset(11);
  double sum = 0.0, worst = 0.0;
  int n = 0;
  for (double a = -20.0; a <= 220.0; a += 0.25, ++n) {
    const double e = std::abs(label.Label(a * kDeg) - a * kDeg) / kDeg;
    sum += e;
    worst = std::max(worst, e);
  }
  EXPECT_NEAR(sum / n, 0.4, 0.15);  // paper: mean 0.4 deg
  EXPECT_NEAR(worst, 2.1, 0.5);     // paper: max 2.1 deg
}

TEST(SlipRigTest, RejectsUnknownObjectsAndObjectsWiderThanTheStroke) {
  EXPECT_THROW(ResolveObjectUrdf("no_such_object"), ConfigError);
  testing::TempDir dir;
  const std::string urdf = dir.Write(
      "box.urdf",
      "<robot name=\"box\"><link name=\"b\">" + testing::Inertial(1.0, "0 0 0", 0.01, 0.01, 0.01) +
          "<collision><geometry><box size=\"0.095 0.04 0.2\"/></geometry></collision></link>"
          "<link name=\"grasp\"/><joint name=\"g\" type=\"fixed\"><parent link=\"b\"/><child link=\"grasp\"/>"
          "</joint></robot>");
  dir.Write("box.contact.yaml",
            "format: slipsim-contact-1\nlinks:\n  b:\n    patch_length_mm: 20\n    patch_width_mm: 10\n"
            "object:\n  grasp_frame: grasp\n");
  SlipRigConfig config;
  config.object_urdf = urdf;
  try {
    SlipRig rig(config);
    FAIL() << "a 95 mm wide object fit an 85 mm stroke";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("mm wide across the grasp axis at the grasp frame, more than the gripper's 85.0 mm stroke"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace slip

namespace slip {
namespace {

// principal-axis angle of a pad's taxel forces in the pad plane, modulo 180 deg [rad]
double ImageAxis(const TactileSensor& t, int pad) {
  const TaxelLayout& layout = t.settings().layout;
  double sum = 0.0, mx = 0.0, my = 0.0;
  for (int i = 0; i < kTaxelsPerPad; ++i) {
    const double f = t.taxel_forces()[pad * kTaxelsPerPad + i];
    sum += f;
    mx += f * layout.centre[i].x();
    my += f * layout.centre[i].y();
  }
  mx /= sum;
  my /= sum;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int i = 0; i < kTaxelsPerPad; ++i) {
    const double f = t.taxel_forces()[pad * kTaxelsPerPad + i];
    const double dx = layout.centre[i].x() - mx, dy = layout.centre[i].y() - my;
    sxx += f * dx * dx;
    syy += f * dy * dy;
    sxy += f * dx * dy;
  }
  return 0.5 * std::atan2(2.0 * sxy, sxx - syy);
}

double AngleMod180(double a) {
  a = std::fmod(a, M_PI);
  if (a < 0.0) a += M_PI;
  return a;
}

TEST(SlipRigTest, TheTactileImageOfTheLineContactTurnsWithTheObject) {
  // Training B lies on the pads as a line along its long axis: rotate it in the grasp and the
  // image's principal axis (from contact geometry only) must follow, modulo 180 deg
  double reference[2] = {0.0, 0.0};
  for (double tilt_deg : {0.0, 45.0, 90.0, 135.0}) {
    SlipRig rig(RigFor("train_b", tilt_deg * kDeg));
    rig.HoldObject(true);
    rig.CommandGripperForce(40.0);
    for (int i = 0; i < 300; ++i) rig.Step();
    for (int pad = 0; pad < 2; ++pad) {
      const double axis = ImageAxis(rig.tactile(), pad);
      if (tilt_deg == 0.0) reference[pad] = axis;
      // pad 1 is mounted turned by pi about the approach axis: its image turns the other way
      const double expected = reference[pad] + (pad == 0 ? -1.0 : 1.0) * tilt_deg * kDeg;
      double error = std::abs(AngleMod180(axis) - AngleMod180(expected));
      error = std::min(error, M_PI - error);
      EXPECT_LT(error, 10.0 * kDeg) << "tilt " << tilt_deg << " deg, pad " << pad << ": image axis "
                                    << axis / kDeg << " deg, expected " << expected / kDeg;
    }
  }
}

}  // namespace
}  // namespace slip
