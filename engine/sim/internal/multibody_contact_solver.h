#pragma once
// Internal to slip_sim: Bullet's multibody constraint solver without the rolling-friction rows
// that only a placeholder coefficient asks for.
//
// Bullet's rigid-rigid contact solves spinning friction only when the pair's rolling friction is
// non-zero, so every collider carries kRollingFrictionPlaceholder where its material has none.
// Bullet's multibody contact (a multibody link against anything) solves spinning friction
// whatever the rolling friction is, and adds two rolling rows per contact point whenever the
// combined coefficient is positive. With the placeholder those rows have a limit of about 2e-9 m
// times the normal force: no torque a contact could carry, but two more rows in every PGS
// sweep. This solver recombines the rolling coefficient of multibody contacts from the
// colliders' real values (the placeholder counts as zero), as Bullet does
// (r0 mu1 + r1 mu0), before Bullet converts the contacts to rows. It also counts its PGS sweeps.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <cstdint>

namespace slip::internal {

/// The rolling friction a collider carries where its material has none [m].
constexpr double kRollingFrictionPlaceholder = 1e-9;

class MultiBodyContactSolver : public btMultiBodyConstraintSolver {
 public:
  /// PGS sweeps run so far, all calls together [-].
  int64_t sweeps() const { return sweeps_; }

 protected:
  void convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info, btIDebugDraw* debug_drawer) override;

 private:
  int64_t sweeps_ = 0;
};

}  // namespace slip::internal
