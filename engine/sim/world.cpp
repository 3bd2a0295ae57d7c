#include "engine/sim/world.h"

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/config_error.h"
#include "engine/sim/internal/bullet_bodies.h"
#include "engine/sim/internal/multibody_contact_solver.h"
#include "engine/sim/internal/separated_pair_algorithm.h"
#include "engine/sim/internal/sphere_polyhedron_contact.h"

namespace slip {

using internal::BulletBody;
using internal::FromBt;
using internal::ToBt;

void ValidateWorldConfig(const WorldConfig& c, const char* source) {
  auto bad = [&](const char* key, const std::string& why) {
    ThrowConfigError({source ? source : "", 0, "key", key}, "bad value", why);
  };
  if (!(c.dt > 0.0 && c.dt <= 0.01)) bad("dt", "the physics step must be in (0, 10] ms");
  if (c.solver_iterations < 1 || c.solver_iterations > 10000) bad("solver_iterations", "use 1..10000");
  if (!(c.residual_threshold >= 0.0 && c.residual_threshold <= 1e-4))
    bad("residual_threshold", "use 0..1e-4 N^2 s^2 (0: always run every iteration)");
  if (!(c.multibody_warm_start >= 0.0 && c.multibody_warm_start <= 1.0)) bad("multibody_warm_start", "use 0..1");
  if (!c.gravity.allFinite()) bad("gravity", "must be finite");
  if (!(c.collision_margin > 0.0 && c.collision_margin <= 0.01)) bad("collision_margin", "use (0, 10] mm");
  if (!(c.linear_slop >= 0.0)) bad("linear_slop", "must be >= 0");
  if (!(c.max_linear_speed > 0.0 && c.max_angular_speed > 0.0)) bad("max_speed", "must be > 0");
}

struct World::Impl {
  explicit Impl(const WorldConfig& c) : config(c), collision_config({c.skip_separated_pairs, c.exact_sphere_contacts}) {}
  WorldConfig config;
  internal::SlipCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  internal::MultiBodyContactSolver solver{config.multibody_warm_start};
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::vector<std::unique_ptr<BulletBody>> bodies;
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;
  int64_t steps = 0;
  std::string failure;
  // forward kinematics' work arrays, kept so that moving a base each step allocates nothing
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;

  const BulletBody& body(int id) const {
    if (id < 0 || id >= static_cast<int>(bodies.size())) throw std::out_of_range("World: no body " + std::to_string(id));
    return *bodies[id];
  }
  BulletBody& body(int id) { return const_cast<BulletBody&>(static_cast<const Impl*>(this)->body(id)); }

  // returns an empty string when every state is finite and within the speed limits
  std::string CheckState() const {
    for (size_t id = 0; id < bodies.size(); ++id) {
      const BulletBody& b = *bodies[id];
      // the body's name only for a failure (a step that passes allocates nothing here)
      auto who = [&] { return "body " + std::to_string(id) + " ('" + b.model->name + "')"; };
      if (b.rigid) {
        const btTransform& X = b.rigid->getWorldTransform();
        const Eigen::Vector3d v = FromBt(b.rigid->getLinearVelocity());
        const Eigen::Vector3d w = FromBt(b.rigid->getAngularVelocity());
        if (!FromBt(X.getOrigin()).allFinite() || !v.allFinite() || !w.allFinite()) return who() + ": NaN state";
        if (v.norm() > config.max_linear_speed) return who() + ": runaway linear speed " + std::to_string(v.norm()) + " m/s";
        if (w.norm() > config.max_angular_speed) return who() + ": runaway angular speed " + std::to_string(w.norm()) + " rad/s";
        continue;
      }
      const btMultiBody& mb = *b.multibody;
      for (int l = 0; l < mb.getNumLinks(); ++l) {
        const double q = mb.getJointPos(l), qd = mb.getJointVel(l);
        if (!std::isfinite(q) || !std::isfinite(qd)) return who() + ": NaN joint state";
        const bool prismatic = mb.getLink(l).m_jointType == btMultibodyLink::ePrismatic;
        const double limit = prismatic ? config.max_linear_speed : config.max_angular_speed;
        if (std::abs(qd) > limit) return who() + ": runaway joint speed " + std::to_string(qd);
      }
    }
    return {};
  }
};

World::World(const WorldConfig& config) {
  ValidateWorldConfig(config, "WorldConfig");
  impl_ = std::make_unique<Impl>(config);
  btMultiBodyDynamicsWorld& w = impl_->world;
  w.setGravity(ToBt(config.gravity));
  btContactSolverInfo& info = w.getSolverInfo();
  info.m_timeStep = config.dt;
  info.m_numIterations = config.solver_iterations;
  info.m_erp2 = config.contact_erp;
  info.m_frictionERP = config.friction_erp;
  info.m_linearSlop = config.linear_slop;
  info.m_leastSquaresResidualThreshold = config.residual_threshold;
  info.m_warmstartingFactor = config.warmstarting_factor;
  info.m_minimumSolverBatchSize = 0;
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  info.m_solverMode &= ~SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;
}

World::~World() {
  Impl& m = *impl_;
  // remove in reverse order of creation, then let the owners free
  for (auto& b : m.bodies) {
    for (auto& c : b->constraints) m.world.removeMultiBodyConstraint(c.get());
    for (auto& c : b->colliders)
      if (c) m.world.removeCollisionObject(c.get());
    if (b->multibody) m.world.removeMultiBody(b->multibody.get());
    if (b->rigid) m.world.removeRigidBody(b->rigid.get());
  }
  for (auto& s : m.static_bodies) m.world.removeRigidBody(s.get());
}

const WorldConfig& World::config() const { return impl_->config; }

int World::AddModel(std::shared_ptr<const RobotModel> model, const Eigen::Isometry3d& X_WR, bool fixed) {
  const int id = static_cast<int>(impl_->bodies.size());
  impl_->bodies.push_back(internal::BuildBulletBody(std::move(model), X_WR, fixed, impl_->config, impl_->world, id));
  return id;
}

void World::AddGroundPlane(double height, double friction) {
  auto shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), height);
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  auto plane = std::make_unique<btRigidBody>(info);
  plane->setFriction(friction);
  plane->setUserIndex(internal::kUserIndexNone);
  impl_->world.addRigidBody(plane.get());
  impl_->static_shapes.push_back(std::move(shape));
  impl_->static_bodies.push_back(std::move(plane));
}

StepStatus World::Step() {
  Impl& m = *impl_;
  if (!m.failure.empty()) return StepStatus::kFailed;
  m.solver.BeginStep();
  m.world.stepSimulation(m.config.dt, 0, m.config.dt);
  ++m.steps;
  std::string problem = m.CheckState();
  if (!problem.empty()) {
    m.failure = "t = " + std::to_string(time()) + " s: " + problem;
    spdlog::warn("physics failed, episode marked failed: {}", m.failure);
    return StepStatus::kFailed;
  }
  return StepStatus::kOk;
}

double World::time() const { return static_cast<double>(impl_->steps) * impl_->config.dt; }
int64_t World::step_count() const { return impl_->steps; }
int64_t World::skipped_pair_checks() const { return impl_->collision_config.skipped_calls(); }
int64_t World::solver_sweeps() const { return impl_->solver.sweeps(); }
bool World::failed() const { return !impl_->failure.empty(); }
const std::string& World::failure() const { return impl_->failure; }
int World::num_bodies() const { return static_cast<int>(impl_->bodies.size()); }
const RobotModel& World::model(int body) const { return *impl_->body(body).model; }
bool World::is_multibody(int body) const { return impl_->body(body).multibody != nullptr; }

Eigen::Isometry3d World::LinkPose(int body, int link) const {
  const BulletBody& b = impl_->body(body);
  const int g = b.link_group.at(link);
  const Eigen::Isometry3d X_WC = FromBt(b.GroupComTransform(g));
  return X_WC * b.groups[g].X_RC.inverse() * b.X_RL[link];
}

Eigen::Vector3d World::LinkGroupCom(int body, int link) const {
  const BulletBody& b = impl_->body(body);
  return FromBt(b.GroupComTransform(b.link_group.at(link)).getOrigin());
}

namespace {

// angular and COM velocity of a multibody link (group g > 0), world frame
std::pair<Eigen::Vector3d, Eigen::Vector3d> LinkTwist(const BulletBody& b, int g) {
  // Featherstone's own propagation, in each link's frame (index 0 = the base)
  const btMultiBody& mb = *b.multibody;
  btAlignedObjectArray<btVector3> omega, vel;
  omega.resize(mb.getNumLinks() + 1);
  vel.resize(mb.getNumLinks() + 1);
  mb.compTreeLinkVelocities(&omega[0], &vel[0]);
  const btMatrix3x3 R = b.GroupComTransform(g).getBasis();
  return {FromBt(R * omega[g]), FromBt(R * vel[g])};
}

}  // namespace

Eigen::Vector3d World::LinkComLinearVelocity(int body, int link) const {
  const BulletBody& b = impl_->body(body);
  if (b.rigid) return FromBt(b.rigid->getLinearVelocity());
  const int g = b.link_group.at(link);
  if (g == 0) return FromBt(b.multibody->getBaseVel());
  return LinkTwist(b, g).second;
}

Eigen::Vector3d World::LinkAngularVelocity(int body, int link) const {
  const BulletBody& b = impl_->body(body);
  if (b.rigid) return FromBt(b.rigid->getAngularVelocity());
  const int g = b.link_group.at(link);
  if (g == 0) return FromBt(b.multibody->getBaseOmega());
  return LinkTwist(b, g).first;
}

int World::LinkGroupRoot(int body, int link) const {
  const BulletBody& b = impl_->body(body);
  return b.groups[b.link_group.at(link)].root_link;
}

std::vector<double> World::JointPositions(int body) const {
  const BulletBody& b = impl_->body(body);
  std::vector<double> q;
  for (int link : b.joint_mb_link) q.push_back(b.multibody->getJointPos(link));
  return q;
}

std::vector<double> World::JointVelocities(int body) const {
  const BulletBody& b = impl_->body(body);
  std::vector<double> qd;
  for (int link : b.joint_mb_link) qd.push_back(b.multibody->getJointVel(link));
  return qd;
}

double World::JointPosition(int body, int k) const {
  const BulletBody& b = impl_->body(body);
  return b.multibody->getJointPos(b.joint_mb_link.at(k));
}

double World::JointVelocity(int body, int k) const {
  const BulletBody& b = impl_->body(body);
  return b.multibody->getJointVel(b.joint_mb_link.at(k));
}

void World::ResetJointState(int body, const std::vector<double>& q, const std::vector<double>& qd) {
  BulletBody& b = impl_->body(body);
  if (q.size() != b.joint_mb_link.size() || (!qd.empty() && qd.size() != q.size()))
    throw std::invalid_argument("World::ResetJointState: expected " + std::to_string(b.joint_mb_link.size()) +
                                " joint values for '" + b.model->name + "'");
  for (size_t k = 0; k < q.size(); ++k) {
    b.multibody->setJointPos(b.joint_mb_link[k], q[k]);
    b.multibody->setJointVel(b.joint_mb_link[k], qd.empty() ? 0.0 : qd[k]);
  }
  b.multibody->forwardKinematics(impl_->scratch_q, impl_->scratch_m);
  b.multibody->updateCollisionObjectWorldTransforms(impl_->scratch_q, impl_->scratch_m);
}

void World::ResetBodyPose(int body, const Eigen::Isometry3d& X_WR) {
  BulletBody& b = impl_->body(body);
  if (!b.rigid) throw std::invalid_argument("World::ResetBodyPose: '" + b.model->name + "' is articulated");
  b.rigid->setWorldTransform(ToBt(X_WR * b.groups[0].X_RC));
  b.rigid->setLinearVelocity(btVector3(0, 0, 0));
  b.rigid->setAngularVelocity(btVector3(0, 0, 0));
  b.rigid->clearForces();
}

void World::SetBaseMotion(int body, const Eigen::Isometry3d& X_WR, const Eigen::Vector3d& v_W,
                          const Eigen::Vector3d& w_W) {
  BulletBody& b = impl_->body(body);
  if (!b.multibody) throw std::invalid_argument("World::SetBaseMotion: '" + b.model->name + "' is not articulated");
  const Eigen::Isometry3d X_WC = X_WR * b.groups[0].X_RC;
  btMultiBody& mb = *b.multibody;
  mb.setBaseWorldTransform(ToBt(X_WC));
  // velocity of the COM point; Featherstone keeps base velocities in the base frame
  const Eigen::Vector3d v_com = v_W + w_W.cross(X_WC.translation() - X_WR.translation());
  mb.setBaseVel(ToBt(v_com));
  mb.setBaseOmega(ToBt(w_W));
  mb.forwardKinematics(impl_->scratch_q, impl_->scratch_m);
  mb.updateCollisionObjectWorldTransforms(impl_->scratch_q, impl_->scratch_m);
}

void World::SetBodyGravity(int body, const Eigen::Vector3d& gravity) {
  BulletBody& b = impl_->body(body);
  if (!b.rigid) throw std::invalid_argument("World::SetBodyGravity: '" + b.model->name + "' is articulated");
  b.rigid->setGravity(ToBt(gravity));
}

void World::SetSpinningFriction(int body, int link, double spinning) {
  BulletBody& b = impl_->body(body);
  btCollisionObject* object = b.rigid ? static_cast<btCollisionObject*>(b.rigid.get())
                                      : b.colliders.at(b.link_group.at(link)).get();
  if (object == nullptr) return;
  object->setSpinningFriction(spinning);
  // persistent contact points keep the combined value from when they were made (and friction
  // anchors keep old points): refresh it, combined as Bullet does (s0 mu1 + s1 mu0)
  btDispatcher* dispatcher = impl_->world.getDispatcher();
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    const btCollisionObject* o0 = manifold->getBody0();
    const btCollisionObject* o1 = manifold->getBody1();
    if (o0 != object && o1 != object) continue;
    const double combined = o0->getSpinningFriction() * o1->getFriction() + o1->getSpinningFriction() * o0->getFriction();
    for (int p = 0; p < manifold->getNumContacts(); ++p)
      manifold->getContactPoint(p).m_combinedSpinningFriction = std::clamp(combined, -10.0, 10.0);
  }
}

namespace {

// distance along a ray to a convex polyhedron grown by `margin` (slab clipping over its face
// planes); +inf on a miss. The ray is in the polyhedron's frame; `along[f]` is face f's normal dotted
// with the ray's direction (shared by parallel rays). Products summed in btVector3::dot's order.
double RayConvexPolyhedron(const ConvexPolyhedron& poly, double margin, const btVector3& origin,
                           const double* along_of_face, double length) {
  double t_enter = 0.0, t_exit = length;
  for (int f = 0; f < poly.face_count(); ++f) {
    const Eigen::Vector4d& plane = poly.planes[static_cast<size_t>(f)];
    const double dist = plane[0] * origin.x() + plane[1] * origin.y() + plane[2] * origin.z() + plane[3] -
                        margin;  // > 0: outside this face
    const double along = along_of_face[f];
    if (std::abs(along) < 1e-15) {
      if (dist > 0.0) return std::numeric_limits<double>::infinity();
      continue;
    }
    const double t = -dist / along;
    if (along < 0.0) t_enter = std::max(t_enter, t);
    else t_exit = std::min(t_exit, t);
    if (t_enter > t_exit) return std::numeric_limits<double>::infinity();
  }
  return t_enter;
}

}  // namespace

void World::RayDistances(int body, const Eigen::Vector3d* from, int count, const Eigen::Vector3d& direction,
                         double length, double* distances) const {
  const BulletBody& b = impl_->body(body);
  const btCollisionObject* object = b.rigid ? static_cast<const btCollisionObject*>(b.rigid.get())
                                            : static_cast<const btCollisionObject*>(b.colliders[0].get());
  const btVector3 dir = ToBt(Eigen::Vector3d(direction.normalized()));
  for (int i = 0; i < count; ++i) distances[i] = std::numeric_limits<double>::infinity();
  // compounds of boxes and hulls (their core polyhedra, which the margin grows to the surface): exact slab
  // clipping per child
  const auto* compound = dynamic_cast<const btCompoundShape*>(object->getCollisionShape());
  bool analytic = compound != nullptr;
  if (analytic)
    for (int c = 0; c < compound->getNumChildShapes(); ++c)
      analytic = analytic && internal::PolyhedronOf(*compound->getChildShape(c)) != nullptr;
  if (analytic) {
    for (int c = 0; c < compound->getNumChildShapes(); ++c) {
      const btCollisionShape& child = *compound->getChildShape(c);
      const ConvexPolyhedron& polyhedron = *internal::PolyhedronOf(child);
      const btTransform X_child_W = (object->getWorldTransform() * compound->getChildTransform(c)).inverse();
      const btVector3 d_local = X_child_W.getBasis() * dir;
      thread_local std::vector<double> along;  // keeps its capacity: no allocation once grown
      along.resize(static_cast<size_t>(polyhedron.face_count()));
      for (int f = 0; f < polyhedron.face_count(); ++f) {
        const Eigen::Vector4d& plane = polyhedron.planes[static_cast<size_t>(f)];
        along[static_cast<size_t>(f)] = plane[0] * d_local.x() + plane[1] * d_local.y() + plane[2] * d_local.z();
      }
      for (int i = 0; i < count; ++i) {
        const double t =
            RayConvexPolyhedron(polyhedron, child.getMargin(), X_child_W * ToBt(from[i]), along.data(), length);
        distances[i] = std::min(distances[i], t);
      }
    }
    return;
  }
  // anything else: Bullet's ray test against this one object
  const btVector3 d = dir * length;
  for (int i = 0; i < count; ++i) {
    const btVector3 a = ToBt(from[i]);
    btTransform X_from = btTransform::getIdentity(), X_to = btTransform::getIdentity();
    X_from.setOrigin(a);
    X_to.setOrigin(a + d);
    btCollisionWorld::ClosestRayResultCallback hit(a, a + d);
    btCollisionWorld::rayTestSingle(X_from, X_to, const_cast<btCollisionObject*>(object), object->getCollisionShape(),
                                    object->getWorldTransform(), hit);
    if (hit.hasHit()) distances[i] = hit.m_closestHitFraction * length;
  }
}

void World::SetJointServo(int body, int k, const JointServoCommand& c) {
  BulletBody& b = impl_->body(body);
  btMultiBodyJointMotor* motor = b.motors.at(k);
  if (motor == nullptr) return;
  // Bullet adds the two terms; aim the position term one step back so they do not double count
  const double velocity_share = c.velocity_gain > 0.0 ? c.velocity * impl_->config.dt : 0.0;
  motor->setPositionTarget(c.position - velocity_share, c.position_gain);
  motor->setVelocityTarget(c.velocity, c.velocity_gain);
  motor->setMaxAppliedImpulse(c.max_effort * impl_->config.dt);
}

std::vector<ContactPoint> World::Contacts(int body_a, int body_b) const {
  std::vector<ContactPoint> out;
  ForEachContact(body_a, body_b, [&out](const ContactPoint& c) { out.push_back(c); });
  return out;
}

void World::VisitContacts(int body_a, int body_b, void (*visit)(const ContactPoint&, void*), void* context) const {
  const Impl& m = *impl_;
  const double dt = m.config.dt;
  btDispatcher* dispatcher = const_cast<btMultiBodyDynamicsWorld&>(m.world).getDispatcher();
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    const btCollisionObject* o0 = manifold->getBody0();
    const btCollisionObject* o1 = manifold->getBody1();
    bool swap = false;
    if (o0->getUserIndex() == body_a && o1->getUserIndex() == body_b) swap = false;
    else if (o0->getUserIndex() == body_b && o1->getUserIndex() == body_a) swap = true;
    else continue;
    // body -1 is the static world (ground plane)
    auto link_of = [&](int body, int group) {
      return body < 0 ? -1 : m.body(body).groups.at(group).root_link;
    };
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& pt = manifold->getContactPoint(p);
      ContactPoint c;
      c.body_a = body_a;
      c.body_b = body_b;
      const int group_a = swap ? o1->getUserIndex2() : o0->getUserIndex2();
      const int group_b = swap ? o0->getUserIndex2() : o1->getUserIndex2();
      c.link_a = link_of(body_a, group_a);
      c.link_b = link_of(body_b, group_b);
      // Bullet's normal points from body1 toward body0
      const Eigen::Vector3d n = FromBt(pt.m_normalWorldOnB);
      const Eigen::Vector3d lateral = (FromBt(pt.m_lateralFrictionDir1) * pt.m_appliedImpulseLateral1 +
                                       FromBt(pt.m_lateralFrictionDir2) * pt.m_appliedImpulseLateral2) / dt;
      c.p_W_on_a = FromBt(swap ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
      c.p_W_on_b = FromBt(swap ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      c.normal_W = swap ? Eigen::Vector3d(-n) : n;
      c.distance = pt.getDistance();
      c.normal_force = pt.m_appliedImpulse / dt;
      c.friction_force_W = swap ? Eigen::Vector3d(-lateral) : lateral;
      visit(c, context);
    }
  }
}

}  // namespace slip
