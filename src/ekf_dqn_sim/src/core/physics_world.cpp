#include "ekf_dqn_sim/physics_world.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

namespace ekf_dqn_sim {
namespace {

// Collision groups: the robot is excluded from sonar rays.
constexpr int kGroupStatic = 1;
constexpr int kGroupRobot = 2;
constexpr int kGroupPerson = 4;

// A contact counts once the shapes are this close (metres); Bullet keeps
// manifold points up to its breaking threshold, which is well above this.
constexpr btScalar kTouchDistance = 1e-3;

enum class Kind { kBox, kPerson };

struct Tag {
  Kind kind;
  std::string name;
};

}  // namespace

struct PhysicsWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<Tag>> tags;
  std::vector<btRigidBody*> people;
  std::vector<double> people_z;
  btRigidBody* robot = nullptr;
  double robot_z = 0.0;

  btRigidBody* add(std::unique_ptr<btCollisionShape> shape, double mass, const btTransform& tf,
                   int group, int mask, Kind kind, const std::string& name) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
    info.m_startWorldTransform = tf;
    info.m_friction = 0.0;
    info.m_restitution = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    tags.push_back(std::make_unique<Tag>(Tag{kind, name}));
    body->setUserPointer(tags.back().get());
    world.addRigidBody(body.get(), group, mask);
    shapes.push_back(std::move(shape));
    bodies.push_back(std::move(body));
    return bodies.back().get();
  }
};

PhysicsWorld::PhysicsWorld(const WorldConfig& w, const RobotParams& r)
    : impl_(std::make_unique<Impl>()) {
  auto& im = *impl_;
  im.world.setGravity(btVector3(0, 0, 0));
  // Walls and obstacles never move: their bounding boxes are computed once when added
  // instead of at every substep (people and the robot never sleep, so theirs still are).
  im.world.setForceUpdateAllAabbs(false);
  const int all = kGroupStatic | kGroupRobot | kGroupPerson;
  for (const auto& b : w.boxes) {
    btTransform tf(btQuaternion(btVector3(0, 0, 1), b.yaw),
                   btVector3(b.center.x, b.center.y, b.size_z / 2.0));
    im.add(std::make_unique<btBoxShape>(btVector3(b.size_x / 2, b.size_y / 2, b.size_z / 2)), 0.0,
           tf, kGroupStatic, all, Kind::kBox, b.name);
  }
  for (const auto& p : w.people) {
    const double cyl = p.height - 2.0 * p.radius;
    const double z = p.height / 2.0;
    btTransform tf(btQuaternion::getIdentity(), btVector3(p.path.front().x, p.path.front().y, z));
    btRigidBody* body = im.add(std::make_unique<btCapsuleShapeZ>(p.radius, cyl), 0.0, tf,
                               kGroupPerson, all, Kind::kPerson, p.name);
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    body->setActivationState(DISABLE_DEACTIVATION);
    im.people.push_back(body);
    im.people_z.push_back(z);
  }
  im.robot_z = r.height / 2.0;
  btTransform tf(btQuaternion::getIdentity(), btVector3(0, 0, im.robot_z));
  im.robot =
      im.add(std::make_unique<btBoxShape>(btVector3(r.length / 2, r.width / 2, r.height / 2)),
             r.mass, tf, kGroupRobot, kGroupStatic | kGroupPerson, Kind::kBox, "robot");
  // Planar body: no roll, pitch or heave, no sleeping between commands.
  im.robot->setLinearFactor(btVector3(1, 1, 0));
  im.robot->setAngularFactor(btVector3(0, 0, 1));
  im.robot->setActivationState(DISABLE_DEACTIVATION);
  im.robot->setDamping(0, 0);
}

PhysicsWorld::~PhysicsWorld() {
  for (auto& b : impl_->bodies) impl_->world.removeRigidBody(b.get());
}

void PhysicsWorld::placeRobot(const Pose2D& pose) {
  auto& im = *impl_;
  btTransform tf(btQuaternion(btVector3(0, 0, 1), pose.theta),
                 btVector3(pose.x, pose.y, im.robot_z));
  im.robot->setWorldTransform(tf);
  im.robot->setInterpolationWorldTransform(tf);
  im.robot->setLinearVelocity(btVector3(0, 0, 0));
  im.robot->setAngularVelocity(btVector3(0, 0, 0));
  im.robot->clearForces();
  // Drop cached contact points of the previous episode's pose.
  im.world.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
      im.robot->getBroadphaseHandle(), &im.dispatcher);
  im.world.updateSingleAabb(im.robot);
}

void PhysicsWorld::placePeople(const std::vector<Vec2>& positions) {
  auto& im = *impl_;
  for (size_t i = 0; i < im.people.size() && i < positions.size(); ++i) {
    btTransform tf(btQuaternion::getIdentity(),
                   btVector3(positions[i].x, positions[i].y, im.people_z[i]));
    im.people[i]->setWorldTransform(tf);
  }
}

void PhysicsWorld::step(const BodyTwist& twist, double dt) {
  auto& im = *impl_;
  const Pose2D p = robotPose();
  const double half = twist.omega * dt / 2.0;
  // Chord of the arc: the straight segment between its end points.
  const double sinc = std::abs(half) < 1e-9 ? 1.0 : std::sin(half) / half;
  const double speed = twist.v * sinc;
  im.robot->setLinearVelocity(
      btVector3(speed * std::cos(p.theta + half), speed * std::sin(p.theta + half), 0));
  im.robot->setAngularVelocity(btVector3(0, 0, twist.omega));
  im.world.stepSimulation(dt, 0, dt);
}

Pose2D PhysicsWorld::robotPose() const {
  const btTransform& tf = impl_->robot->getWorldTransform();
  btScalar yaw, pitch, roll;
  tf.getBasis().getEulerZYX(yaw, pitch, roll);
  return {tf.getOrigin().x(), tf.getOrigin().y(), static_cast<double>(yaw)};
}

Contact PhysicsWorld::contact() const {
  Contact c;
  auto& d = impl_->dispatcher;
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    const btCollisionObject* other = nullptr;
    if (m->getBody0() == impl_->robot) other = m->getBody1();
    if (m->getBody1() == impl_->robot) other = m->getBody0();
    if (!other) continue;
    bool touching = false;
    for (int j = 0; j < m->getNumContacts(); ++j)
      touching = touching || m->getContactPoint(j).getDistance() < kTouchDistance;
    if (!touching) continue;
    const auto* tag = static_cast<const Tag*>(other->getUserPointer());
    if (tag->kind == Kind::kPerson) {
      c.person = true;
    } else {
      c.obstacle = true;
    }
    if (c.name.empty()) c.name = tag->name;
  }
  return c;
}

double PhysicsWorld::rayDistance(double fx, double fy, double fz, double tx, double ty,
                                 double tz) const {
  const btVector3 from(fx, fy, fz), to(tx, ty, tz);
  btCollisionWorld::ClosestRayResultCallback cb(from, to);
  cb.m_collisionFilterGroup = kGroupRobot;
  cb.m_collisionFilterMask = kGroupStatic | kGroupPerson;
  impl_->world.rayTest(from, to, cb);
  if (!cb.hasHit()) return -1.0;
  return cb.m_closestHitFraction * (to - from).length();
}

}  // namespace ekf_dqn_sim
