#pragma once
// Internal to slip_sim: Bullet's convex-convex narrowphase that skips a pair while it provably stays
// too far apart to make a contact.
//
// The gripper's finger links and palm stay a few millimetres from the held object for whole episodes;
// their world AABBs overlap the object's, so Bullet runs GJK (or GJK plus face clipping) on each such
// pair every step and finds nothing. For a pair whose manifold is empty this algorithm keeps a lower
// bound on the distance D between the two margin-inflated shapes from its own GJK distance query, and
// lowers it each step by how far any point of either shape can have moved since then
// (|displacement of the origin| + 2 R sin(rotation angle / 2), R the shape's bounding radius about
// its origin). While the bound stays above the manifold's contact-breaking threshold no contact can
// be added (Bullet adds points only at D below that threshold), so the pair is skipped. Otherwise it
// queries D again and runs Bullet's own algorithm when the pair may be within reach, so contacts are
// Bullet's, unchanged: with or without the skipping a run is the same bit for bit
// (tests/sim/separated_pair_algorithm_test.cpp). The first call always runs Bullet's algorithm, which
// creates the pair's manifold when it would have.
//
// A sphere against a box or a hull (the pads' domes against the objects) is queried exactly instead of
// by Bullet's GJK (sphere_polyhedron_contact.h), into a manifold kept as Bullet keeps it. That pair's
// first call creates the manifold itself.

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>

namespace slip::internal {

/// What the algorithm does in place of Bullet's convex-convex narrowphase.
struct PairOptions {
  bool skip_separated = true;           ///< skip pairs a distance bound proves apart (bit for bit Bullet's)
  bool exact_sphere_polyhedron = true;  ///< a sphere against a polyhedral hull: the exact nearest point
};

class SeparatedPairAlgorithm final : public btCollisionAlgorithm {
 public:
  /// `skipped` counts the skipped calls of every pair of a configuration.
  SeparatedPairAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                         const btCollisionObjectWrapper* body1, btConvexPenetrationDepthSolver* pd_solver,
                         const PairOptions& options, long* skipped);
  ~SeparatedPairAlgorithm() override;

  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override;
  btScalar calculateTimeOfImpact(btCollisionObject* body0, btCollisionObject* body1, const btDispatcherInfo& info,
                                 btManifoldResult* result) override;
  void getAllContactManifolds(btManifoldArray& manifolds) override;

  struct CreateFunc : public btCollisionAlgorithmCreateFunc {
    CreateFunc(btConvexPenetrationDepthSolver* solver, const PairOptions& pair_options, long* skipped_calls)
        : pd_solver(solver), options(pair_options), skipped(skipped_calls) {}
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
    btConvexPenetrationDepthSolver* pd_solver;
    PairOptions options;
    long* skipped;
  };

 private:
  // the lower bound on D at the poses it was measured at, if the pair was found apart
  bool CanSkip(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1, double threshold) const;
  void MeasureSeparation(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1);
  // the contact query of a sphere-polyhedron pair (sphere_polyhedron_contact.h)
  void SphereContact(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                     const btDispatcherInfo& info, btManifoldResult* result);

  btConvexConvexAlgorithm bullet_;
  btPersistentManifold* manifold_ = nullptr;  // the pair's manifold, once created
  bool apart_ = false;                        // separation_ and the poses below are valid
  double separation_ = 0.0;                   // [m] lower bound on D at pose0_, pose1_
  btTransform pose0_, pose1_;                 // the shapes' world poses when it was measured
  double radius0_ = 0.0, radius1_ = 0.0;      // [m] bounding radii of the shapes about their origins
  bool skip_;
  bool exact_sphere_;                         // queried by SphereContact, never by Bullet's algorithm
  btPersistentManifold* shared_manifold_;     // a manifold the caller shares with the pair, or null
  bool own_manifold_ = false;                 // SphereContact created manifold_ (and releases it)
  btConvexPenetrationDepthSolver* pd_solver_;
  long* skipped_;
};

/// Bullet's default collision configuration with SeparatedPairAlgorithm for every convex-convex pair
/// (the special pairs, sphere-sphere, box-box, convex-plane, keep Bullet's algorithms).
class SlipCollisionConfiguration final : public btDefaultCollisionConfiguration {
 public:
  /// Both options off: Bullet's default algorithms for every pair (only the algorithm pool's elements are
  /// sized for SeparatedPairAlgorithm either way).
  explicit SlipCollisionConfiguration(const PairOptions& options);
  ~SlipCollisionConfiguration() override;
  btCollisionAlgorithmCreateFunc* getCollisionAlgorithmCreateFunc(int proxy_type0, int proxy_type1) override;
  /// Narrowphase calls skipped so far, all pairs together.
  long skipped_calls() const { return skipped_calls_; }

 private:
  bool ours_;
  long skipped_calls_ = 0;
  SeparatedPairAlgorithm::CreateFunc separated_;
};

}  // namespace slip::internal
