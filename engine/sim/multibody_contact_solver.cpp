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
  // the points that persisted since the last solve (the collision pass refreshes a point a few times a
  // step; a new point starts at lifetime 0)
  matched_.clear();
  if (warm_start_ > 0.0)
    for (int i = 0; i < count; ++i)
      for (int p = 0; p < manifolds[i]->getNumContacts(); ++p) {
        const btManifoldPoint& cp = manifolds[i]->getContactPoint(p);
        for (size_t k = 0; k < last_.size(); ++k) {
          const int recorded_life = last_[k].impulses.life_time;
          if (last_[k].point != &cp || cp.getLifeTime() <= recorded_life ||
              cp.getLifeTime() > recorded_life + kMaxRefreshesPerStep)
            continue;
          matched_.emplace_back(&cp, static_cast<int>(k));
          break;
        }
      }
  btMultiBodyConstraintSolver::convertContacts(manifolds, count, info);
}

const MultiBodyContactSolver::PointImpulses* MultiBodyContactSolver::Matched(const btManifoldPoint* point) const {
  for (const auto& [p, k] : matched_)
    if (p == point) return &last_[static_cast<size_t>(k)].impulses;
  return nullptr;
}

void MultiBodyContactSolver::ApplyToSide(const RowSide& side, btScalar impulse) {
  if (side.multibody != nullptr) {
    // the row's Jacobian carries the side's sign
    btScalar* dv = &m_data.m_deltaVelocitiesUnitImpulse[side.jacobian_index];
    side.multibody->applyDeltaVeeMultiDof2(dv, impulse);
    applyDeltaVee(dv, impulse, side.velocity_index, side.multibody->getNumDofs() + 6);
  } else if (side.solver_body >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[side.solver_body];
    if (const btRigidBody* rb = body.m_originalBody)
      body.internalApplyImpulse(side.sign * side.linear * body.internalGetInvMass() * rb->getLinearFactor(),
                                side.sign * side.angular, side.sign * impulse);
  }
}

void MultiBodyContactSolver::StartFrom(btMultiBodySolverConstraint& row, btScalar impulse) {
  row.m_appliedImpulse = impulse;
  if (impulse == 0) return;
  // as Bullet applies its own warm start: A along the row, B against it
  ApplyToSide({row.m_multiBodyA, row.m_jacAindex, row.m_deltaVelAindex, row.m_solverBodyIdA, row.m_contactNormal1,
               row.m_angularComponentA, 1},
              impulse);
  ApplyToSide({row.m_multiBodyB, row.m_jacBindex, row.m_deltaVelBindex, row.m_solverBodyIdB, row.m_contactNormal2,
               row.m_angularComponentB, -1},
              impulse);
}

btScalar MultiBodyContactSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                                              btPersistentManifold** manifolds, int num_manifolds,
                                                              btTypedConstraint** constraints, int num_constraints,
                                                              const btContactSolverInfo& info, btIDebugDraw* debug_drawer) {
  const btScalar r = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_drawer);
  if (warm_start_ <= 0.0) return r;
  const btScalar share = static_cast<btScalar>(warm_start_);
  for (int i = 0; i < m_multiBodyNormalContactConstraints.size(); ++i) {
    btMultiBodySolverConstraint& normal = m_multiBodyNormalContactConstraints[i];
    const auto* cp = static_cast<const btManifoldPoint*>(normal.m_originalContactPoint);
    const PointImpulses* last = Matched(cp);
    if (last == nullptr) continue;
    StartFrom(normal, share * last->normal);
    btMultiBodySolverConstraint& f1 = m_multiBodyFrictionContactConstraints[normal.m_frictionIndex];
    StartFrom(f1, share * last->friction.dot(cp->m_lateralFrictionDir1));
    if (normal.m_frictionIndex + 1 < m_multiBodyFrictionContactConstraints.size()) {
      btMultiBodySolverConstraint& f2 = m_multiBodyFrictionContactConstraints[normal.m_frictionIndex + 1];
      StartFrom(f2, share * last->friction.dot(cp->m_lateralFrictionDir2));
    }
  }
  for (int i = 0; i < m_multiBodySpinningFrictionContactConstraints.size(); ++i) {
    btMultiBodySolverConstraint& spin = m_multiBodySpinningFrictionContactConstraints[i];
    const auto* cp = static_cast<const btManifoldPoint*>(
        m_multiBodyNormalContactConstraints[spin.m_frictionIndex].m_originalContactPoint);
    if (const PointImpulses* last = Matched(cp)) StartFrom(spin, share * last->spin);
  }
  for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i) {
    btMultiBodySolverConstraint& row = m_multiBodyNonContactConstraints[i];
    if (row.m_orgConstraint) StartFrom(row, share * row.m_orgConstraint->getAppliedImpulse(row.m_orgDofIndex));
  }
  return r;
}

btScalar MultiBodyContactSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int num_bodies,
                                                               const btContactSolverInfo& info) {
  if (warm_start_ > 0.0) {
    const size_t first = recorded_.size();  // this solve's points start here
    for (int i = 0; i < m_multiBodyNormalContactConstraints.size(); ++i) {
      const btMultiBodySolverConstraint& normal = m_multiBodyNormalContactConstraints[i];
      const auto* cp = static_cast<const btManifoldPoint*>(normal.m_originalContactPoint);
      recorded_.push_back({cp, {}});
      PointImpulses& rec = recorded_.back().impulses;
      rec.normal = normal.m_appliedImpulse;
      rec.life_time = cp->getLifeTime();
      // friction along this solve's directions, kept in the world: the next solve picks its own
      rec.friction = m_multiBodyFrictionContactConstraints[normal.m_frictionIndex].m_appliedImpulse * cp->m_lateralFrictionDir1;
      if (normal.m_frictionIndex + 1 < m_multiBodyFrictionContactConstraints.size())
        rec.friction += m_multiBodyFrictionContactConstraints[normal.m_frictionIndex + 1].m_appliedImpulse *
                        cp->m_lateralFrictionDir2;
    }
    for (int i = 0; i < m_multiBodySpinningFrictionContactConstraints.size(); ++i) {
      const btMultiBodySolverConstraint& spin = m_multiBodySpinningFrictionContactConstraints[i];
      recorded_[first + static_cast<size_t>(spin.m_frictionIndex)].impulses.spin = spin.m_appliedImpulse;
    }
  }
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, num_bodies, info);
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
