// The pads' exact sphere-hull contact against Bullet's GJK: a 20 mm sphere (the pad's dome) at rest
// against the Training B tube's hull (56 sides) and against a box, just apart and pressed in, over a
// face and over the edge between two faces, and with its centre inside the core. Both report the same one
// point, the exact one at the depth the geometry gives (the exact query itself:
// tests/core/convex_polyhedron_test.cpp). On the mesh hull
// they differ by 0.24 um: GJK reads the hull's points, the exact query its polyhedral features (the faces
// the taxel rays see too), which Bullet computes from those points once more (a second hull, planes through
// its faces' vertices).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "engine/sim/slip_rig.h"
#include "engine/sim/urdf_loader.h"
#include "engine/sim/world.h"
#include "tests/support/inline_urdf.h"

namespace slip {
namespace {

constexpr double kPad = 0.02;  // [m] the pad dome's radius

// the one contact point of the sphere at `centre` with the fixed object, after one step without gravity
// (the collision pass runs before the solver moves anything)
ContactPoint ContactAt(const std::string& object_urdf, bool box, const Eigen::Vector3d& centre, bool exact) {
  WorldConfig config;
  config.gravity.setZero();
  config.exact_sphere_contacts = exact;
  World world(config);
  const auto model = box ? LoadUrdfString("<robot name=\"box\"><link name=\"box\">" +
                                              testing::Inertial(1.0, "0 0 0", 1e-3, 1e-3, 1e-3) +
                                              "<collision><geometry><box size=\"0.04 0.03 0.11\"/></geometry>"
                                              "</collision></link></robot>",
                                          "box.urdf")
                         : LoadUrdf(object_urdf);
  const int object = world.AddModel(model, Eigen::Isometry3d::Identity(), true);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = centre;
  const int ball = world.AddModel(LoadUrdfString(testing::SphereUrdf(0.05, kPad), "ball.urdf"), X);
  EXPECT_EQ(world.Step(), StepStatus::kOk);
  const std::vector<ContactPoint> contacts = world.Contacts(ball, object);
  EXPECT_EQ(contacts.size(), 1u) << centre.transpose();
  return contacts.empty() ? ContactPoint{} : contacts[0];
}

// depth_expected NaN: not checked
void ExpectSameContact(const std::string& urdf, bool box, const Eigen::Vector3d& centre, double depth_expected) {
  const ContactPoint exact = ContactAt(urdf, box, centre, true);
  const ContactPoint gjk = ContactAt(urdf, box, centre, false);
  if (!std::isnan(depth_expected)) {
    EXPECT_NEAR(exact.distance, -depth_expected, 1e-8) << centre.transpose();
  }
  const double rebuild = box ? 1e-8 : 5e-7;  // [m] the hull's second computation (above)
  EXPECT_NEAR(exact.distance, gjk.distance, rebuild) << centre.transpose();
  EXPECT_LT((exact.normal_W - gjk.normal_W).norm(), 1e-5) << centre.transpose();
  EXPECT_LT((exact.p_W_on_a - gjk.p_W_on_a).norm(), rebuild) << centre.transpose();
  EXPECT_LT((exact.p_W_on_b - gjk.p_W_on_b).norm(), rebuild) << centre.transpose();
}

// [m] the tube's surface (margin included) from its axis along the horizontal direction at `angle`
double SurfaceRadius(const World& world, int tube, double angle) {
  const Eigen::Vector3d u(std::cos(angle), std::sin(angle), 0.0);
  const Eigen::Vector3d from = 0.1 * u;
  double hit = 0.0;
  world.RayDistances(tube, &from, 1, -u, 0.2, &hit);
  return 0.1 - hit;
}

TEST(SpherePolyhedronContactTest, TheTubeHullGivesGjksPointOverAFaceAndAnEdge) {
  const std::string urdf = ResolveObjectUrdf("train_b");
  World world;
  const int tube = world.AddModel(LoadUrdf(urdf), Eigen::Isometry3d::Identity(), true);
  // its 56 side faces' normals: find the one nearest +x, and the edge beside it, from the hull's own radii
  double face = 0.0, best = 1.0;
  for (int k = 0; k < 112; ++k) {
    const double a = k * M_PI / 56.0, rho = SurfaceRadius(world, tube, a);
    if (rho < best) best = rho, face = a;
  }
  const double edge = face + M_PI / 56.0;
  const double rho_face = SurfaceRadius(world, tube, face), rho_edge = SurfaceRadius(world, tube, edge);
  ASSERT_GT(rho_edge - rho_face, 1e-5);  // the edge stands out of the faces' tangent circle
  for (double depth : {-0.0001, 0.0002, 0.001}) {
    ExpectSameContact(urdf, false, (rho_face + kPad - depth) * Eigen::Vector3d(std::cos(face), std::sin(face), 0.0),
                      depth);
    // over the edge the margin rounds what the ray sees sharp (by margin (1 / cos(pi / 56) - 1), 1.6 um)
    ExpectSameContact(urdf, false, (rho_edge + kPad - depth) * Eigen::Vector3d(std::cos(edge), std::sin(edge), 0.01),
                      std::numeric_limits<double>::quiet_NaN());
  }
}

TEST(SpherePolyhedronContactTest, ABoxGivesGjksPointOverAFaceAndAnEdge) {
  // half extents 20 x 15 x 55 mm, its edges rounded by the 1 mm margin: an edge stands (sqrt 2 - 1) margin
  // back from where the faces meet
  const double margin = WorldConfig{}.collision_margin;
  for (double depth : {0.00005, 0.0002, 0.001}) {
    ExpectSameContact("", true, Eigen::Vector3d(0.02 + kPad - depth, 0.003, 0.01), depth);
    const double diagonal = (kPad - depth) / std::sqrt(2.0);
    ExpectSameContact("", true, Eigen::Vector3d(0.02 + diagonal, 0.015 + diagonal, 0.0),
                      depth - (std::sqrt(2.0) - 1.0) * margin);
  }
}

TEST(SpherePolyhedronContactTest, ACentreInsideTheCoreFallsBackOnGjkAndItsPenetrationSolver) {
  // the centre 2 mm inside the box's +x face, 1 mm inside its core: both runs take GJK and EPA
  const Eigen::Vector3d centre(0.018, 0.003, 0.01);
  const ContactPoint exact = ContactAt("", true, centre, true);
  const ContactPoint gjk = ContactAt("", true, centre, false);
  EXPECT_NEAR(exact.distance, -(kPad + 0.002), 1e-6);
  EXPECT_EQ(exact.distance, gjk.distance);
  EXPECT_EQ(exact.normal_W, gjk.normal_W);
}

}  // namespace
}  // namespace slip
