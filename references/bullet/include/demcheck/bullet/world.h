// One Case as one btDiscreteDynamicsWorld: the bodies, the solver settings that make Bullet usable
// for this comparison (physics.md sec. 10), stepping, and the read-back of bodies and contacts into a Frame.
// Exposed (with Bullet's headers) so that tests can inspect the configuration.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <map>
#include <memory>
#include <type_traits>
#include <vector>

#include "demcheck/bullet/bullet.h"
#include "demcheck/core/trajectory.h"

static_assert(std::is_same_v<btScalar, double>, "link the float64 Bullet build (pkg-config bullet-float64)");

namespace demcheck::bullet {

// What the solver applied to one contact point during the last step, read inside the solver
// before it discards its constraint rows: the angular impulse of the rolling and spinning rows on
// body A of the manifold.
struct TorsionalImpulse {
  btVector3 on_a{0, 0, 0};
};

// btSequentialImpulseConstraintSolver keeps the rolling/spinning rows (unlike the normal and
// lateral impulses) only inside the solve; this subclass copies them out before they are reset.
class RecordingSolver : public btSequentialImpulseConstraintSolver {
 public:
  std::map<const btManifoldPoint*, TorsionalImpulse> torsional;  // cleared before every step
 protected:
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies,
                                         const btContactSolverInfo& infoGlobal) override;
};

// The per-pair coefficient table a world's bodies point to (btCollisionObject user pointer); the
// combine callbacks installed by CaseWorld read it (physics.md sec. 1 minimum instead of Bullet's product).
struct CoefficientTable {
  int body_count = 0;
  std::vector<PairCoefficients> pairs;  // body_count^2, symmetric
  const PairCoefficients& at(int a, int b) const { return pairs[static_cast<std::size_t>(a * body_count + b)]; }
};

class CaseWorld {
 public:
  explicit CaseWorld(const Case& c);
  ~CaseWorld();
  CaseWorld(const CaseWorld&) = delete;
  CaseWorld& operator=(const CaseWorld&) = delete;

  // One fixed step of Case::dt (stepSimulation(dt, 0)).
  void step();
  // One step, returning the frame of the state it started from (time `time`), as the solver runner
  // records forces at the state they act on: the bodies at that state; force and torque = the
  // momentum change of the step / dt; the contacts = every point Bullet detected at that state
  // and solved in the step (distance <= the processing threshold 0), with the step's impulses / dt.
  Frame step_recorded(double time);
  // Free bodies receive their BodySpec velocities (the launch after settling).
  void launch();
  void set_gravity(const Vec3& g);

  btDiscreteDynamicsWorld& world() { return *world_; }
  btRigidBody& body(int k) { return *bodies_[static_cast<std::size_t>(k)]; }

 private:
  const Case& case_;
  CoefficientTable table_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<RecordingSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  void read_contacts(Frame& f) const;
};

inline Vec3 to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btVector3 to_bullet(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace demcheck::bullet
