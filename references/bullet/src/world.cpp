// A Case as a btDiscreteDynamicsWorld, and its read-back into Frames.
#include "demcheck/bullet/world.h"

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>

#include <cmath>

namespace demcheck::bullet {

namespace {

// docs/references/bullet.md, measured: Bullet's defaults must be changed for impacts to honour e.
// - Split impulse: below this penetration the positional correction is solved apart from the
//   velocities. The default -0.04 m mixes the Baumgarte correction into every contact shallower
//   than 4 cm (all of ours), which swallows the rebound against planes (e' = 0).
constexpr double kSplitImpulsePenetrationThreshold = 0.0;  // [m]
// - Restitution is zeroed below this approach speed (default 0.2 m/s): 0 keeps e at every speed.
constexpr double kRestitutionVelocityThreshold = 0.0;  // [m/s]
// - Contact points closer than this are solved; the default (BT_LARGE_FLOAT) solves speculative
//   points before they touch, which adds ~0.2 to e' of sphere pairs. 0: only touching points.
constexpr double kContactProcessingThreshold = 0.0;  // [m]
// physics.md sec. 7 (sliding flag): the Coulomb limit counts as active within this relative margin.
constexpr double kSlidingMargin = 1e-6;
// The sphere's inertia I = 2/5 m r^2 (solid sphere).
constexpr double kSolidSphereInertia = 0.4;

const CoefficientTable* table_of(const btCollisionObject* a, const btCollisionObject* b) {
  const auto* table = static_cast<const CoefficientTable*>(a->getUserPointer());
  return table != nullptr && table == b->getUserPointer() ? table : nullptr;
}

// Bullet combines per-body values (restitution and friction as products, rolling friction as
// r_a mu_b + r_b mu_a); our pairs mix by the minimum (physics.md sec. 1). These callbacks give every pair of
// one world its own value from the world's table and leave foreign objects to Bullet's rules.
btScalar combined_restitution(const btCollisionObject* a, const btCollisionObject* b) {
  const CoefficientTable* t = table_of(a, b);
  return t ? t->at(a->getUserIndex(), b->getUserIndex()).restitution : btManifoldResult::calculateCombinedRestitution(a, b);
}
btScalar combined_friction(const btCollisionObject* a, const btCollisionObject* b) {
  const CoefficientTable* t = table_of(a, b);
  return t ? t->at(a->getUserIndex(), b->getUserIndex()).friction : btManifoldResult::calculateCombinedFriction(a, b);
}
btScalar combined_rolling(const btCollisionObject* a, const btCollisionObject* b) {
  const CoefficientTable* t = table_of(a, b);
  return t ? t->at(a->getUserIndex(), b->getUserIndex()).rolling_length
           : btManifoldResult::calculateCombinedRollingFriction(a, b);
}
btScalar combined_spinning(const btCollisionObject* a, const btCollisionObject* b) {
  const CoefficientTable* t = table_of(a, b);
  return t ? t->at(a->getUserIndex(), b->getUserIndex()).spinning_length
           : btManifoldResult::calculateCombinedSpinningFriction(a, b);
}

void install_combine_callbacks() {
  gCalculateCombinedRestitutionCallback = &combined_restitution;
  gCalculateCombinedFrictionCallback = &combined_friction;
  gCalculateCombinedRollingFrictionCallback = &combined_rolling;
  gCalculateCombinedSpinningFrictionCallback = &combined_spinning;
}

std::unique_ptr<btCollisionShape> make_shape(const BodySpec& b) {
  switch (b.shape) {
    case Shape::sphere: return std::make_unique<btSphereShape>(b.radius);
    case Shape::box: return std::make_unique<btBoxShape>(to_bullet(b.half_extents));
    case Shape::plate: {
      const Vec3 n = b.normal.normalized();
      return std::make_unique<btStaticPlaneShape>(to_bullet(n), n.dot(b.position));
    }
  }
  return nullptr;
}

}  // namespace

btScalar RecordingSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies,
                                                        const btContactSolverInfo& infoGlobal) {
  // A rolling/spinning row changes w_A by invI_A m_relpos1CrossNormal lambda: its angular impulse
  // on A is m_relpos1CrossNormal lambda (and the opposite on B). m_frictionIndex names the contact row.
  for (int k = 0; k < m_tmpSolverContactRollingFrictionConstraintPool.size(); ++k) {
    const btSolverConstraint& row = m_tmpSolverContactRollingFrictionConstraintPool[k];
    const auto* point = static_cast<const btManifoldPoint*>(
        m_tmpSolverContactConstraintPool[row.m_frictionIndex].m_originalContactPoint);
    torsional[point].on_a += row.m_relpos1CrossNormal * btScalar(row.m_appliedImpulse);
  }
  return btSequentialImpulseConstraintSolver::solveGroupCacheFriendlyFinish(bodies, numBodies, infoGlobal);
}

CaseWorld::CaseWorld(const Case& c) : case_(c) {
  install_combine_callbacks();
  const int n = static_cast<int>(c.bodies.size());
  table_.body_count = n;
  table_.pairs.resize(static_cast<std::size_t>(n * n));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      if (a != b) table_.pairs[static_cast<std::size_t>(a * n + b)] = pair_coefficients(c, a, b);

  configuration_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(configuration_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<RecordingSolver>();
  world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                     configuration_.get());
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_splitImpulsePenetrationThreshold = kSplitImpulsePenetrationThreshold;
  info.m_restitutionVelocityThreshold = kRestitutionVelocityThreshold;

  const bool settle = c.settle_time > 0.0;
  for (int k = 0; k < n; ++k) {
    const BodySpec& spec = c.bodies[static_cast<std::size_t>(k)];
    shapes_.push_back(make_shape(spec));
    btCollisionShape* shape = shapes_.back().get();
    const bool dynamic = spec.motion == Motion::free && spec.shape != Shape::plate;
    const double mass = dynamic ? spec.mass : 0.0;
    btVector3 inertia(0, 0, 0);
    if (dynamic && spec.shape == Shape::sphere) {
      const double i = kSolidSphereInertia * spec.mass * spec.radius * spec.radius;
      inertia.setValue(i, i, i);
    } else if (dynamic) {
      shape->calculateLocalInertia(mass, inertia);  // box: m/12 (l_y^2 + l_z^2), ...
    }
    btTransform pose;
    pose.setIdentity();
    if (spec.shape != Shape::plate) pose.setOrigin(to_bullet(spec.position));
    btRigidBody::btRigidBodyConstructionInfo construction(mass, nullptr, shape, inertia);
    construction.m_startWorldTransform = pose;
    bodies_.push_back(std::make_unique<btRigidBody>(construction));
    btRigidBody& body = *bodies_.back();
    body.setContactProcessingThreshold(kContactProcessingThreshold);
    body.setActivationState(DISABLE_DEACTIVATION);
    body.setUserPointer(&table_);
    body.setUserIndex(k);
    if (spec.lock_rotation) body.setAngularFactor(btScalar(0.0));  // translates only
    if (dynamic && !settle) {
      body.setLinearVelocity(to_bullet(spec.velocity));
      body.setAngularVelocity(to_bullet(spec.angular_velocity));
    }
    world_->addRigidBody(&body);
  }
  set_gravity(c.gravity);
}

CaseWorld::~CaseWorld() {
  for (auto& body : bodies_) world_->removeRigidBody(body.get());
}

void CaseWorld::set_gravity(const Vec3& g) { world_->setGravity(to_bullet(g)); }

void CaseWorld::launch() {
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const BodySpec& spec = case_.bodies[k];
    if (spec.motion != Motion::free || spec.shape == Shape::plate) continue;
    bodies_[k]->setLinearVelocity(to_bullet(spec.velocity));
    bodies_[k]->setAngularVelocity(to_bullet(spec.angular_velocity));
  }
}

void CaseWorld::step() {
  solver_->torsional.clear();
  // maxSubSteps = 0: exactly one internal step of dt, no interpolation.
  world_->stepSimulation(case_.dt, 0);
}

Frame CaseWorld::step_recorded(double time) {
  Frame f;
  f.time = time;
  f.bodies.reserve(bodies_.size());
  for (const auto& b : bodies_) {
    BodySample s;
    s.position = to_eigen(b->getWorldTransform().getOrigin());
    s.velocity = to_eigen(b->getLinearVelocity());
    s.angular_velocity = to_eigen(b->getAngularVelocity());
    f.bodies.push_back(s);
  }
  step();
  const double dt = case_.dt;
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const btRigidBody& b = *bodies_[k];
    if (b.getInvMass() == 0.0) continue;
    // Impulse-based: the total force and torque of the step are the momentum changes / dt.
    BodySample& s = f.bodies[k];
    s.force = (to_eigen(b.getLinearVelocity()) - s.velocity) / (b.getInvMass() * dt);
    const btVector3 dw = to_bullet((to_eigen(b.getAngularVelocity()) - s.angular_velocity) / dt);
    s.torque = to_eigen(b.getInvInertiaTensorWorld().inverse() * dw);
  }
  read_contacts(f);
  return f;
}

void CaseWorld::read_contacts(Frame& f) const {
  const double dt = case_.dt;
  for (int m = 0; m < dispatcher_->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher_->getManifoldByIndexInternal(m);
    const int a = manifold->getBody0()->getUserIndex();
    const int b = manifold->getBody1()->getUserIndex();
    // body_j is the plate of a plate contact, else the larger index.
    const bool a_is_j = case_.bodies[static_cast<std::size_t>(a)].shape == Shape::plate ||
                        (case_.bodies[static_cast<std::size_t>(b)].shape != Shape::plate && a > b);
    const int i = a_is_j ? b : a;
    const int j = a_is_j ? a : b;
    const double mu = table_.at(a, b).friction;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& cp = manifold->getContactPoint(p);
      if (cp.getDistance() > kContactProcessingThreshold) continue;  // not solved this step
      // m_normalWorldOnB points from B (body1) to A (body0); the normal impulse pushes A along it.
      const Vec3 normal_b_to_a = to_eigen(cp.m_normalWorldOnB);
      const Vec3 normal = a_is_j ? normal_b_to_a : Vec3(-normal_b_to_a);  // from i to j
      // Lateral rows push A along +m_lateralFrictionDir and B the other way.
      const Vec3 friction_on_a = to_eigen(cp.m_lateralFrictionDir1 * cp.m_appliedImpulseLateral1 +
                                          cp.m_lateralFrictionDir2 * cp.m_appliedImpulseLateral2) / dt;
      ContactSample s;
      s.body_i = i;
      s.body_j = j;
      s.point = p;
      s.overlap = -cp.getDistance();
      s.normal = normal;
      s.normal_force = cp.getAppliedImpulse() / dt * normal;  // repulsive: on j along n
      s.tangential_force = a_is_j ? friction_on_a : Vec3(-friction_on_a);
      const auto found = solver_->torsional.find(&cp);
      if (found != solver_->torsional.end()) {
        const Vec3 on_a = to_eigen(found->second.on_a) / dt;
        const Vec3 on_i = a_is_j ? Vec3(-on_a) : on_a;
        s.spinning_torque = on_i.dot(normal) * normal;
        s.rolling_torque = on_i - s.spinning_torque;
      }
      // Bullet does not report whether the Coulomb clip was active: |F_t| >= mu |F_n| (1 - 1e-6).
      const double f_n = s.normal_force.norm();
      s.sliding = f_n > 0.0 && s.tangential_force.norm() >= mu * f_n * (1.0 - kSlidingMargin);
      f.contacts.push_back(s);
    }
  }
}

}  // namespace demcheck::bullet
