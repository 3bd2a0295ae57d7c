#include "engine/sim/internal/separated_pair_algorithm.h"
#include "engine/sim/internal/sphere_polyhedron_contact.h"

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <cmath>
#include <new>

namespace slip::internal {
namespace {

// GJK stops once |v|^2 - v.w <= 1e-6 |v|^2 (Bullet's REL_ERROR2), so the distance it reports can
// exceed the true one by about 1e-6 of the core distance; the bound keeps ten times that and 0.1 um
constexpr double kRelativeSafety = 1e-5;  // [-]
constexpr double kAbsoluteSafety = 1e-7;  // [m]

// [m] radius about the shape's origin of a sphere holding the shape, margin included
double BoundingRadius(const btCollisionShape& shape) {
  btVector3 center;
  btScalar radius;
  shape.getBoundingSphere(center, radius);
  return center.length() + radius;
}

// [m] the farthest any point within `radius` of the origin moved from pose `from` to pose `to`:
// the origin's displacement plus the chord 2 r sin(angle / 2) of the rotation between them
double FarthestMotion(const btTransform& from, const btTransform& to, double radius) {
  const btQuaternion q = to.getRotation() * from.getRotation().inverse();
  const double half_angle_sine = btVector3(q.x(), q.y(), q.z()).length();
  return (to.getOrigin() - from.getOrigin()).length() + 2.0 * radius * half_angle_sine;
}

// records the one distance GJK reports: between the margin-inflated shapes [m]
struct DistanceResult final : public btDiscreteCollisionDetectorInterface::Result {
  bool found = false;
  double distance = 0.0;
  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3&, const btVector3&, btScalar depth) override {
    found = true;
    distance = depth;
  }
};

}  // namespace

SeparatedPairAlgorithm::SeparatedPairAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                               const btCollisionObjectWrapper* body0,
                                               const btCollisionObjectWrapper* body1,
                                               btConvexPenetrationDepthSolver* pd_solver, const PairOptions& options,
                                               long* skipped)
    : btCollisionAlgorithm(ci),
      // Bullet's own convex-convex set-up: no perturbation iterations, threshold 3
      bullet_(ci.m_manifold, ci, body0, body1, pd_solver, 0, 3),
      radius0_(BoundingRadius(*body0->getCollisionShape())),
      radius1_(BoundingRadius(*body1->getCollisionShape())),
      skip_(options.skip_separated),
      exact_sphere_(options.exact_sphere_polyhedron &&
                    IsSpherePolyhedronPair(*body0->getCollisionShape(), *body1->getCollisionShape())),
      shared_manifold_(ci.m_manifold),
      pd_solver_(pd_solver),
      skipped_(skipped) {}

SeparatedPairAlgorithm::~SeparatedPairAlgorithm() {
  if (own_manifold_ && manifold_) m_dispatcher->releaseManifold(manifold_);
}

bool SeparatedPairAlgorithm::CanSkip(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                                     double threshold) const {
  const double moved = FarthestMotion(pose0_, body0->getWorldTransform(), radius0_) +
                       FarthestMotion(pose1_, body1->getWorldTransform(), radius1_);
  return separation_ - moved > threshold;
}

void SeparatedPairAlgorithm::MeasureSeparation(const btCollisionObjectWrapper* body0,
                                               const btCollisionObjectWrapper* body1) {
  apart_ = false;
  const auto* shape0 = static_cast<const btConvexShape*>(body0->getCollisionShape());
  const auto* shape1 = static_cast<const btConvexShape*>(body1->getCollisionShape());
  btVoronoiSimplexSolver simplex;
  btGjkPairDetector gjk(shape0, shape1, &simplex, nullptr);  // no penetration solver: overlaps report nothing
  btDiscreteCollisionDetectorInterface::ClosestPointInput input;
  input.m_transformA = body0->getWorldTransform();
  input.m_transformB = body1->getWorldTransform();
  input.m_maximumDistanceSquared = BT_LARGE_FLOAT;
  DistanceResult result;
  gjk.getClosestPoints(input, result, nullptr);
  if (!result.found || !std::isfinite(result.distance)) return;
  const double core = result.distance + shape0->getMargin() + shape1->getMargin();
  separation_ = result.distance - (kRelativeSafety * core + kAbsoluteSafety);
  pose0_ = input.m_transformA;
  pose1_ = input.m_transformB;
  apart_ = true;
}

void SeparatedPairAlgorithm::processCollision(const btCollisionObjectWrapper* body0,
                                              const btCollisionObjectWrapper* body1, const btDispatcherInfo& info,
                                              btManifoldResult* result) {
  // only a pair whose manifold exists and is empty may be skipped: Bullet's own call on it would add
  // points only at a distance below the threshold, and refreshing an empty manifold does nothing
  if (skip_ && manifold_ && manifold_->getNumContacts() == 0) {
    const double threshold = manifold_->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold;
    bool skip = apart_ && CanSkip(body0, body1, threshold);
    if (!skip) {
      MeasureSeparation(body0, body1);
      skip = apart_ && separation_ > threshold;
    }
    if (skip) {
      result->setPersistentManifold(manifold_);
      ++*skipped_;
      return;
    }
  }
  if (exact_sphere_) SphereContact(body0, body1, info, result);
  else bullet_.processCollision(body0, body1, info, result);
  manifold_ = result->getPersistentManifold();
  apart_ = false;
}

void SeparatedPairAlgorithm::SphereContact(const btCollisionObjectWrapper* body0,
                                           const btCollisionObjectWrapper* body1, const btDispatcherInfo& info,
                                           btManifoldResult* result) {
  // the pair's manifold as Bullet's convex-convex algorithm keeps it: the one given, else its own
  if (!manifold_) {
    own_manifold_ = shared_manifold_ == nullptr;
    manifold_ = own_manifold_ ? m_dispatcher->getNewManifold(body0->getCollisionObject(), body1->getCollisionObject())
                              : shared_manifold_;
  }
  result->setPersistentManifold(manifold_);
  const double threshold = manifold_->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold;
  if (!SpherePolyhedronContact(body0, body1, threshold, *result)) {
    // the sphere's centre inside the hull's core: GJK and its penetration solver, as Bullet runs them
    const auto* shape0 = static_cast<const btConvexShape*>(body0->getCollisionShape());
    const auto* shape1 = static_cast<const btConvexShape*>(body1->getCollisionShape());
    btVoronoiSimplexSolver simplex;
    btGjkPairDetector gjk(shape0, shape1, &simplex, pd_solver_);
    btDiscreteCollisionDetectorInterface::ClosestPointInput input;
    input.m_transformA = body0->getWorldTransform();
    input.m_transformB = body1->getWorldTransform();
    const double reach = shape0->getMargin() + shape1->getMargin() + threshold;
    input.m_maximumDistanceSquared = reach * reach;
    gjk.getClosestPoints(input, *result, info.m_debugDraw);
  }
  if (own_manifold_) result->refreshContactPoints();
}

btScalar SeparatedPairAlgorithm::calculateTimeOfImpact(btCollisionObject* body0, btCollisionObject* body1,
                                                       const btDispatcherInfo& info, btManifoldResult* result) {
  return bullet_.calculateTimeOfImpact(body0, body1, info, result);
}

void SeparatedPairAlgorithm::getAllContactManifolds(btManifoldArray& manifolds) {
  if (!exact_sphere_) bullet_.getAllContactManifolds(manifolds);
  else if (own_manifold_ && manifold_) manifolds.push_back(manifold_);
}

btCollisionAlgorithm* SeparatedPairAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(SeparatedPairAlgorithm));
  return new (memory) SeparatedPairAlgorithm(ci, body0, body1, pd_solver, options, skipped);
}

namespace {

// the pool's elements must hold the larger algorithm
btDefaultCollisionConstructionInfo SlipConstructionInfo() {
  btDefaultCollisionConstructionInfo info;
  info.m_customCollisionAlgorithmMaxElementSize = static_cast<int>(sizeof(SeparatedPairAlgorithm));
  return info;
}

}  // namespace

SlipCollisionConfiguration::SlipCollisionConfiguration(const PairOptions& options)
    : btDefaultCollisionConfiguration(SlipConstructionInfo()),
      ours_(options.skip_separated || options.exact_sphere_polyhedron),
      separated_(m_pdSolver, options, &skipped_calls_) {}

SlipCollisionConfiguration::~SlipCollisionConfiguration() = default;

btCollisionAlgorithmCreateFunc* SlipCollisionConfiguration::getCollisionAlgorithmCreateFunc(int proxy_type0,
                                                                                          int proxy_type1) {
  btCollisionAlgorithmCreateFunc* bullet =
      btDefaultCollisionConfiguration::getCollisionAlgorithmCreateFunc(proxy_type0, proxy_type1);
  return ours_ && bullet == m_convexConvexCreateFunc ? &separated_ : bullet;
}

}  // namespace slip::internal
