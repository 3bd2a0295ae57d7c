#include "engine/sim/internal/multibody_contact_solver.h"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>

namespace slip::internal {
namespace {

double RealRollingFriction(const btCollisionObject& object) {
  const double r = object.getRollingFriction();
  return r == kRollingFrictionPlaceholder ? 0.0 : r;
}

}  // namespace

void MultiBodyContactSolver::convertContacts(btPersistentManifold** manifolds, int count,
                                             const btContactSolverInfo& info) {
  for (int i = 0; i < count; ++i) {
    btPersistentManifold& m = *manifolds[i];
    const btCollisionObject& o0 = *m.getBody0();
    const btCollisionObject& o1 = *m.getBody1();
    // rigid-rigid pairs keep the placeholder: their spinning friction needs it
    if (!btMultiBodyLinkCollider::upcast(&o0) && !btMultiBodyLinkCollider::upcast(&o1)) continue;
    const double combined =
        std::clamp(RealRollingFriction(o0) * o1.getFriction() + RealRollingFriction(o1) * o0.getFriction(), -10.0, 10.0);
    for (int p = 0; p < m.getNumContacts(); ++p) m.getContactPoint(p).m_combinedRollingFriction = combined;
  }
  btMultiBodyConstraintSolver::convertContacts(manifolds, count, info);
}

btScalar MultiBodyContactSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                                      btPersistentManifold** manifolds, int num_manifolds,
                                                      btTypedConstraint** constraints, int num_constraints,
                                                      const btContactSolverInfo& info, btIDebugDraw* debug_drawer) {
  ++sweeps_;
  return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, num_bodies, manifolds, num_manifolds,
                                                           constraints, num_constraints, info, debug_drawer);
}

}  // namespace slip::internal
