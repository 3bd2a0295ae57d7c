// The MuJoCo peer's physics as a reviewer would check it: Training B from the paper's start slope,
// one simulated second at a grip just below its breakaway on the elliptic limit surface.

#include "tests/benchmarks/mujoco_pinch_pivot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/config_error.h"
#include "tests/benchmarks/peer_pivot_runs.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kTilt = 10.0 * kDeg;

PinchPeerSpec TrainB() {
  PeerTask task;
  task.tilt = kTilt;
  return PeerSpec(task);
}

// holds, squeezes, releases; returns the angle after `seconds` free [rad]
double AngleAfter(const PinchPeerSpec& spec, double force, double seconds) {
  MujocoPinchPivot peer(spec);
  peer.HoldObject(true);
  peer.CommandForce(force);
  for (int i = 0; i < 400; ++i) peer.Step();
  peer.HoldObject(false);
  for (int i = 0; i < static_cast<int>(seconds / spec.dt); ++i) peer.Step();
  return peer.angle();
}

TEST(MujocoPinchPivotTest, SpecComesFromTheAssets) {
  const PinchPeerSpec s = TrainB();
  EXPECT_DOUBLE_EQ(s.object_mass, 0.099);               // train_b.urdf
  EXPECT_NEAR(s.X_BG.translation().z(), -0.055, 1e-12);  // its grasp joint
  ASSERT_EQ(s.object_shapes.size(), 1u);
  EXPECT_EQ(s.object_shapes[0].type, PeerShape::Type::kHull);
  EXPECT_GT(s.object_shapes[0].vertices.size(), 8u);
  EXPECT_DOUBLE_EQ(s.pad_sphere_radius, 0.02);          // robotiq_2f85_tactile.urdf
  EXPECT_NEAR(s.pad_sphere_centre_P.z(), -0.02, 1e-9);  // the sphere's apex on the pad surface
  EXPECT_DOUBLE_EQ(s.friction, 0.7);                    // 1.0 (pads) x 0.7 (PVC), the sidecars
  EXPECT_NEAR(s.patch_mean_radius, RectangleMeanRadius(0.0039, 0.020), 1e-12);
  EXPECT_NEAR(PeerBreakawayForce(s), 1.45, 0.01);      // above the uncoupled Coulomb 1.27 N
}

TEST(MujocoPinchPivotTest, PadsCarryTheGripAndTheWeightThenTheObjectTurnsMonotonically) {
  const PinchPeerSpec spec = TrainB();
  const double force = 0.97 * PeerBreakawayForce(spec);
  const double weight = spec.object_mass * spec.gravity.norm();
  MujocoPinchPivot peer(spec);
  peer.HoldObject(true);
  peer.CommandForce(force);
  for (int i = 0; i < 400; ++i) peer.Step();
  for (int p = 0; p < 2; ++p) {
    EXPECT_NEAR(peer.PadForce(p).normal, force, 0.02 * force) << "pad " << p << " after 0.4 s held";
    EXPECT_EQ(peer.PadForce(p).contacts, 1);
  }
  EXPECT_NEAR(peer.angle(), kTilt, 0.1 * kDeg);  // no gravity yet: the grip alone does not turn it

  peer.HoldObject(false);
  const double release = peer.time();
  double previous = peer.angle(), max_weight_error = 0.0, max_normal_error = 0.0, t120 = -1.0;
  bool slipping = false;
  int weight_samples = 0;
  for (int i = 0; i < 1000; ++i) {
    peer.Step();
    const double t = peer.time() - release;
    const PeerPadForce f0 = peer.PadForce(0), f1 = peer.PadForce(1);
    if (peer.angle() >= 120.0 * kDeg && t120 < 0.0) t120 = t;
    if (t120 < 0.0) {
      // held up to 120 deg; past it the centripetal load outgrows the pads' Coulomb grip, as it would
      ASSERT_TRUE(f0.contacts == 1 && f1.contacts == 1) << "the object left the pads at " << t << " s";
    }
    if (t > 0.05 && t120 < 0.0) {  // settled: the soft contacts have taken up the weight
      for (const PeerPadForce& f : {f0, f1}) max_normal_error = std::max(max_normal_error, std::abs(f.normal - force));
      // sticking (the COM barely accelerates): the pads' friction carries m g
      if (std::abs(peer.angular_velocity()) < 0.1) {
        const double lift = (f0.tangential + f1.tangential).dot(-spec.gravity.normalized());
        max_weight_error = std::max(max_weight_error, std::abs(lift - weight));
        ++weight_samples;
      }
    }
    if (peer.angle() > kTilt + 1.0 * kDeg) slipping = true;
    if (slipping) {
      ASSERT_GE(peer.angle(), previous - 1e-9) << "at " << t << " s";
    }
    previous = peer.angle();
  }
  EXPECT_LT(max_normal_error, 0.03 * force);
  EXPECT_GT(weight_samples, 20);
  EXPECT_LT(max_weight_error, 0.05 * weight);
  EXPECT_TRUE(slipping);
  EXPECT_GT(t120, 0.0) << "3 % under breakaway it turns past 120 deg within 1 s";
}

TEST(MujocoPinchPivotTest, BreaksAwayWhereTheEllipticLimitSurfaceSays) {
  const PinchPeerSpec spec = TrainB();
  const double breakaway = PeerBreakawayForce(spec);
  EXPECT_NEAR(AngleAfter(spec, 1.03 * breakaway, 1.0), kTilt, 0.05 * kDeg);  // holds
  EXPECT_GT(AngleAfter(spec, 0.97 * breakaway, 0.5), kTilt + 5.0 * kDeg);    // turns
}

TEST(MujocoPinchPivotTest, AnUnknownObjectIsAConfigError) {
  PeerTask task;
  task.object = "no_such_object";
  EXPECT_THROW(PeerSpec(task), ConfigError);
}

}  // namespace
}  // namespace slip
