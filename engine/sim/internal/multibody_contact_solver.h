#pragma once
// Internal to slip_sim: Bullet's multibody constraint solver, warm-started, and without the
// rolling-friction rows that only a placeholder coefficient asks for.
//
// Warm start. Bullet's multibody solver starts every row of every step from zero (its optional
// articulated warm start covers joint rows and normal impulses only, and only while the row's
// right-hand side stays within a factor 2, which a resting pinch's near-zero one never does). A
// pinch converges slowly from zero: the two pad normals push against each other through the light
// object, the mimic gear and the finger servo close the loop, and the shear and torsion rows build
// up behind them: about 60 sweeps a step to the default residual. Here each multibody row starts
// from `warm_start` times its impulse at the end of the last step, applied to the bodies'
// velocities as Bullet applies its own warm start, so a steady pinch converges in one or two sweeps.
// The exit test (no row's impulse changes by more than the residual's square root in a sweep) is
// unchanged, so the answer meets the same tolerance (the slip tests compare both starts). Per contact point, kept from the last solve:
// the normal impulse, the friction impulse as a world vector (Bullet picks new friction directions
// each step, so it is projected onto them) and the torsion impulse; a point counts as the same
// point if its manifold slot persisted (its lifetime grew by at most a few collision refreshes).
// Joint rows (servos, gears, limits) start from their constraint's last applied impulse.
//
// Rolling rows. Bullet's rigid-rigid contact solves spinning friction only when the pair's rolling
// friction is non-zero, so every collider carries kRollingFrictionPlaceholder where its material has
// none. Bullet's multibody contact (a multibody link against anything) solves spinning friction
// whatever the rolling friction is, and adds two rolling rows per contact point whenever the
// combined coefficient is positive. With the placeholder those rows have a limit of about 2e-9 m
// times the normal force: no torque a contact could carry, but two more rows in every PGS
// sweep. This solver recombines the rolling coefficient of multibody contacts from the
// colliders' real values (the placeholder counts as zero), as Bullet does
// (r0 mu1 + r1 mu0), before Bullet converts the contacts to rows. It also counts its PGS sweeps.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace slip::internal {

/// The rolling friction a collider carries where its material has none [m].
constexpr double kRollingFrictionPlaceholder = 1e-9;

class MultiBodyContactSolver : public btMultiBodyConstraintSolver {
 public:
  /// `warm_start` in [0, 1]: each multibody row starts from this share of its impulse at the end of the
  /// last step (0: from zero).
  explicit MultiBodyContactSolver(double warm_start = 0.0) : warm_start_(warm_start) {}
  /// PGS sweeps run so far, all calls together [-].
  int64_t sweeps() const { return sweeps_; }
  /// Call once before each step: what this step's solves record is what the next step starts from.
  void BeginStep() {
    last_.swap(recorded_);
    recorded_.clear();
  }

 protected:
  void convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) override;
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                        int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debug_drawer) override;
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int num_bodies, const btContactSolverInfo& info) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info, btIDebugDraw* debug_drawer) override;

 private:
  // one body of a row: a multibody's degrees of freedom, or a rigid body through its solver body
  struct RowSide {
    btMultiBody* multibody;
    int jacobian_index, velocity_index, solver_body;
    const btVector3& linear;   // the rigid body's direction of the row
    const btVector3& angular;  // its inverse inertia times the row's moment arm
    btScalar sign;             // +1 for A, -1 for B (a rigid B takes the impulse against the row)
  };
  void ApplyToSide(const RowSide& side, btScalar impulse);
  void StartFrom(btMultiBodySolverConstraint& row, btScalar impulse);

  int64_t sweeps_ = 0;
  double warm_start_ = 0.0;
  // per contact point, from the last solve: its normal and friction impulses [N s] (friction as a world
  // vector) and its torsion impulse [N m s]
  struct PointImpulses {
    btScalar normal = 0;
    btVector3 friction{0, 0, 0};
    btScalar spin = 0;
    int life_time = 0;  // the point's lifetime when recorded [collision refreshes]
  };
  struct Recorded {
    const btManifoldPoint* point;
    PointImpulses impulses;
  };
  static constexpr int kMaxRefreshesPerStep = 16;
  // the last step's points, this step's (vectors that keep their capacity: a step allocates nothing once
  // they have grown), and this solve's matches among the last step's, by index into last_
  std::vector<Recorded> last_, recorded_;
  std::vector<std::pair<const btManifoldPoint*, int>> matched_;
  const PointImpulses* Matched(const btManifoldPoint* point) const;
};

}  // namespace slip::internal
