#include "machines/rigid_world.h"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <algorithm>
#include <btBulletDynamicsCommon.h>
#include <cassert>
#include <cmath>

namespace seedtwin::machines {

SurfacePairMapping mapSeedAndSurface(const ContactPairCoefficients& seed_seed,
                                     const ContactPairCoefficients& seed_surface,
                                     double seed_radius) {
  assert(seed_seed.restitution > 0.0 && seed_seed.sliding_friction > 0.0 && seed_radius > 0.0);
  SurfacePairMapping mapping;
  // e_ss = e_s^2, e_sb = e_s e_b (and likewise for sliding friction).
  mapping.seed.restitution = std::sqrt(seed_seed.restitution);
  mapping.surface.restitution = seed_surface.restitution / mapping.seed.restitution;
  mapping.seed.friction = std::sqrt(seed_seed.sliding_friction);
  mapping.surface.friction = seed_surface.sliding_friction / mapping.seed.friction;
  // rho_ss = 2 rho_s mu_s; rho_sb = rho_s mu_b + rho_b mu_s, with rho = mu_r R.
  const double rho_seed_seed = seed_seed.rolling_friction * seed_radius;
  const double rho_seed_surface = seed_surface.rolling_friction * seed_radius;
  mapping.seed.rolling_friction = rho_seed_seed / (2.0 * mapping.seed.friction);
  const double surface_rolling =
      (rho_seed_surface - mapping.seed.rolling_friction * mapping.surface.friction) /
      mapping.seed.friction;
  mapping.rolling_exact = surface_rolling >= 0.0;
  mapping.surface.rolling_friction = std::max(surface_rolling, 0.0);
  mapping.seed_surface_rolling_achieved =
      (mapping.seed.rolling_friction * mapping.surface.friction +
       mapping.surface.rolling_friction * mapping.seed.friction) /
      seed_radius;
  return mapping;
}

namespace {

constexpr double kMachinePartMargin = 5.0e-5; // m

btVector3 toBullet(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
Eigen::Vector3d fromBullet(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}
btQuaternion toBullet(const Eigen::Quaterniond& q) {
  return {q.x(), q.y(), q.z(), q.w()};
}
Eigen::Quaterniond fromBullet(const btQuaternion& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

void applyMaterial(btCollisionObject& object, const BulletMaterial& material) {
  object.setRestitution(material.restitution);
  object.setFriction(material.friction);
  object.setRollingFriction(material.rolling_friction);
  // Without a torsional limit a seed resting on the belt keeps whatever spin it has about
  // the contact normal forever (seen: 7.5 rad/s after 3 s). The same length as the rolling
  // value, combined by Bullet the same way, stands for the contact patch's resistance.
  object.setSpinningFriction(material.rolling_friction);
}

} // namespace

struct RigidWorld::Impl {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;
  std::vector<std::unique_ptr<btRigidBody>> seeds;
  std::vector<bool> seed_active;
  std::vector<std::unique_ptr<btDefaultMotionState>> kinematic_motions;
  std::vector<btRigidBody*> kinematic_bodies;
  std::vector<std::unique_ptr<std::vector<double>>> height_data; // read in place by Bullet

  ~Impl() {
    for (size_t i = 0; i < seeds.size(); ++i)
      if (seed_active[i])
        world.removeRigidBody(seeds[i].get());
    for (auto& body : static_bodies)
      world.removeRigidBody(body.get());
  }

  btRigidBody& seed(BodyHandle handle) {
    assert(handle >= 0 && static_cast<size_t>(handle) < seeds.size());
    return *seeds[static_cast<size_t>(handle)];
  }

  // A body moved by the machine: infinite mass, posed through its motion state.
  KinematicHandle addKinematic(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                               const BulletMaterial& material) {
    auto motion = std::make_unique<btDefaultMotionState>(pose);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, motion.get(), shape.get());
    auto body = std::make_unique<btRigidBody>(info);
    applyMaterial(*body, material);
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    body->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(body.get());
    kinematic_bodies.push_back(body.get());
    kinematic_motions.push_back(std::move(motion));
    shapes.push_back(std::move(shape));
    static_bodies.push_back(std::move(body));
    return static_cast<KinematicHandle>(kinematic_bodies.size() - 1);
  }

  void addStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                 const BulletMaterial& material) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
    info.m_startWorldTransform = pose;
    auto body = std::make_unique<btRigidBody>(info);
    applyMaterial(*body, material);
    world.addRigidBody(body.get());
    shapes.push_back(std::move(shape));
    static_bodies.push_back(std::move(body));
  }
};

RigidWorld::RigidWorld(const RigidWorldSettings& settings) : impl_(std::make_unique<Impl>()) {
  impl_->world.setGravity(toBullet(settings.gravity));
  btContactSolverInfo& solver_info = impl_->world.getSolverInfo();
  solver_info.m_numIterations = settings.solver_iterations;
  solver_info.m_restitutionVelocityThreshold = settings.restitution_velocity_threshold;
  // Penetration recovery must not add bounce energy: split impulse for every penetration
  // (Bullet's default uses velocity-level Baumgarte recovery for penetrations shallower than
  // 4 cm, i.e. for every seed contact, and the rebound then exceeds e v).
  solver_info.m_splitImpulse = 1;
  solver_info.m_splitImpulsePenetrationThreshold = 0.0;
}

RigidWorld::~RigidWorld() = default;

void RigidWorld::addStaticPlane(const Eigen::Vector3d& normal, double offset,
                                const BulletMaterial& material) {
  btTransform identity;
  identity.setIdentity();
  impl_->addStatic(std::make_unique<btStaticPlaneShape>(toBullet(normal.normalized()), offset),
                   identity, material);
}

void RigidWorld::addStaticHeightField(const HeightField& field, const BulletMaterial& material) {
  auto& heights =
      impl_->height_data.emplace_back(std::make_unique<std::vector<double>>(field.heights));
  const auto [lowest, highest] = std::minmax_element(heights->begin(), heights->end());
  // Bullet's grid: heightStickWidth points along local x, heightStickLength along y, data
  // row-major in y, unit spacing scaled by the local scaling; the shape's origin is the centre
  // of its bounding box.
  auto shape = std::make_unique<btHeightfieldTerrainShape>(
      field.columns, field.rows, heights->data(), *lowest, *highest, 2, false);
  shape->setLocalScaling(btVector3(field.spacing, field.spacing, 1.0));
  btTransform pose;
  pose.setIdentity();
  pose.setOrigin(btVector3(field.x0 + 0.5 * (field.columns - 1) * field.spacing,
                           field.y0 + 0.5 * (field.rows - 1) * field.spacing,
                           0.5 * (*lowest + *highest)));
  impl_->addStatic(std::move(shape), pose, material);
}

void RigidWorld::addStaticBox(const Eigen::Vector3d& half_extents, const Eigen::Vector3d& centre,
                              const Eigen::Quaterniond& orientation,
                              const BulletMaterial& material) {
  const btTransform pose(toBullet(orientation), toBullet(centre));
  impl_->addStatic(std::make_unique<btBoxShape>(toBullet(half_extents)), pose, material);
}

KinematicHandle RigidWorld::addKinematicBox(const Eigen::Vector3d& half_extents,
                                            const Eigen::Vector3d& centre,
                                            const Eigen::Quaterniond& orientation,
                                            const BulletMaterial& material) {
  return impl_->addKinematic(std::make_unique<btBoxShape>(toBullet(half_extents)),
                             btTransform(toBullet(orientation), toBullet(centre)), material);
}

void RigidWorld::moveKinematic(KinematicHandle box, const Eigen::Vector3d& centre) {
  // Bullet reads a kinematic body's pose from its motion state at each step and derives
  // its velocity from the change.
  btDefaultMotionState& motion = *impl_->kinematic_motions[static_cast<size_t>(box)];
  btTransform pose;
  motion.getWorldTransform(pose);
  pose.setOrigin(toBullet(centre));
  motion.setWorldTransform(pose);
}

KinematicHandle RigidWorld::addKinematicCompound(const std::vector<CompoundPart>& parts,
                                                 const Eigen::Vector3d& origin,
                                                 const Eigen::Quaterniond& orientation,
                                                 const BulletMaterial& material) {
  assert(!parts.empty());
  auto compound = std::make_unique<btCompoundShape>(true);
  for (const CompoundPart& part : parts) {
    std::unique_ptr<btCollisionShape> child;
    if (part.shape == PartShape::Box)
      child = std::make_unique<btBoxShape>(toBullet(part.half_extents));
    else
      child = std::make_unique<btCylinderShape>(toBullet(part.half_extents));
    // Bullet keeps a convex part's surface at its extents and rounds its edges with the
    // collision margin (by default a tenth of the smallest half extent here). A 0.05 mm
    // margin keeps the guard's end and the fin tips sharp at the seed's millimetre scale.
    child->setMargin(kMachinePartMargin);
    compound->addChildShape(btTransform(toBullet(part.orientation), toBullet(part.centre)),
                            child.get());
    impl_->shapes.push_back(std::move(child));
  }
  return impl_->addKinematic(std::move(compound),
                             btTransform(toBullet(orientation), toBullet(origin)), material);
}

void RigidWorld::moveKinematic(KinematicHandle body, const Eigen::Vector3d& origin,
                               const Eigen::Quaterniond& orientation) {
  impl_->kinematic_motions[static_cast<size_t>(body)]->setWorldTransform(
      btTransform(toBullet(orientation), toBullet(origin)));
}

bool RigidWorld::touches(BodyHandle seed, KinematicHandle body) const {
  const btCollisionObject* seed_object = impl_->seeds[static_cast<size_t>(seed)].get();
  const btCollisionObject* machine = impl_->kinematic_bodies[static_cast<size_t>(body)];
  const btCollisionDispatcher& dispatcher = impl_->dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool pair = (manifold->getBody0() == seed_object && manifold->getBody1() == machine) ||
                      (manifold->getBody0() == machine && manifold->getBody1() == seed_object);
    if (!pair)
      continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p)
      if (manifold->getContactPoint(p).getDistance() <= 0.0)
        return true;
  }
  return false;
}

BodyHandle RigidWorld::addSeed(const SeedBodyDescription& description) {
  assert(!description.shape.centres.empty() &&
         description.shape.centres.size() == description.shape.radii.size());
  auto compound = std::make_unique<btCompoundShape>(false);
  for (size_t i = 0; i < description.shape.centres.size(); ++i) {
    auto sphere = std::make_unique<btSphereShape>(description.shape.radii[i]);
    btTransform local;
    local.setIdentity();
    local.setOrigin(toBullet(description.shape.centres[i]));
    compound->addChildShape(local, sphere.get());
    impl_->shapes.push_back(std::move(sphere));
  }
  btRigidBody::btRigidBodyConstructionInfo info(description.mass, nullptr, compound.get(),
                                                toBullet(description.principal_inertia));
  info.m_startWorldTransform = btTransform(toBullet(description.initial.orientation),
                                           toBullet(description.initial.position));
  auto body = std::make_unique<btRigidBody>(info);
  applyMaterial(*body, description.material);
  body->setLinearVelocity(toBullet(description.initial.velocity));
  body->setAngularVelocity(toBullet(description.initial.angular_velocity));
  // Bullet's speculative contacts (points kept while still apart) aim at "touch, then bounce"
  // and subtract gap/dt from the rebound, so the restitution a seed shows depends on where
  // in a step it meets the surface. Solving contacts only once they touch makes the rebound
  // e times the approach speed (tested). At 2 m/s and 1e-4 s a seed moves 0.2 mm per step,
  // far below its radius, so nothing tunnels.
  body->setContactProcessingThreshold(0.0);
  // The twin decides when a seed rests; Bullet's own sleeping would freeze seeds silently.
  body->setActivationState(DISABLE_DEACTIVATION);
  impl_->world.addRigidBody(body.get());
  impl_->shapes.push_back(std::move(compound));
  impl_->seeds.push_back(std::move(body));
  impl_->seed_active.push_back(true);
  return static_cast<BodyHandle>(impl_->seeds.size() - 1);
}

void RigidWorld::setSeedActive(BodyHandle body, bool active) {
  const size_t index = static_cast<size_t>(body);
  if (impl_->seed_active[index] == active)
    return;
  if (active)
    impl_->world.addRigidBody(impl_->seeds[index].get());
  else
    impl_->world.removeRigidBody(impl_->seeds[index].get());
  impl_->seed_active[index] = active;
}

void RigidWorld::applyWrench(BodyHandle body, const Eigen::Vector3d& force,
                             const Eigen::Vector3d& torque) {
  btRigidBody& seed = impl_->seed(body);
  seed.applyCentralForce(toBullet(force));
  seed.applyTorque(toBullet(torque));
}

void RigidWorld::step(double dt) {
  assert(dt > 0.0);
  // maxSubSteps = 0: one step of exactly dt (Bullet clears applied forces afterwards).
  impl_->world.stepSimulation(dt, 0, dt);
}

RigidBodyState RigidWorld::state(BodyHandle body) const {
  const btRigidBody& seed = impl_->seed(body);
  const btTransform& pose = seed.getWorldTransform();
  return {fromBullet(pose.getOrigin()), fromBullet(pose.getRotation()),
          fromBullet(seed.getLinearVelocity()), fromBullet(seed.getAngularVelocity())};
}

void RigidWorld::setState(BodyHandle body, const RigidBodyState& state) {
  btRigidBody& seed = impl_->seed(body);
  seed.setWorldTransform(btTransform(toBullet(state.orientation), toBullet(state.position)));
  seed.setLinearVelocity(toBullet(state.velocity));
  seed.setAngularVelocity(toBullet(state.angular_velocity));
}

int RigidWorld::seedCount() const {
  return static_cast<int>(impl_->seeds.size());
}

} // namespace seedtwin::machines
