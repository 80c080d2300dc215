// SoilBed: construction, particles and walls in and out, external bodies registered and
// read, snapshots (the public API of soil_bed.h). The stages of a step are in
// bed_rebuild.cpp, pair_forces.cpp, external_forces.cpp and integration.cpp.

#include "soil/bed/soil_bed.h"

#include "soil/bed/fnv_hash.h"
#include "soil/bed/soil_bed_helpers.h"
#include "soil/bed/soil_bed_impl.h"
#include "soil/bed/time_step.h"
#include "soil/contact/elastic_pair.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace seedtwin::soil {

// ---------------------------------------------------------------------------------------
// construction
// ---------------------------------------------------------------------------------------

SoilBed::Impl::Impl(const SoilBedSettings& settings_in, const BedDomain& domain_in,
                    const SoilBedOptions& options_in)
    : settings(settings_in), domain(domain_in), options(options_in) {
  settings.validate();
  if (options.threads < 1) {
    throw std::invalid_argument("the soil bed needs at least one thread");
  }
  radius = 0.5 * settings.particle_diameter;
  max_radius = radius;
  const double plasticity =
      options.model == SoilContactModel::Eepa ? settings.soil_soil.plasticity_ratio : 0.0;
  dt = chooseTimeStep(settings, plasticity);
  clump = makeThreeSphereClump(radius);

  soil_youngs =
      youngsModulusFromShear(settings.material.shear_modulus, settings.material.poisson_ratio);
  const double nu = settings.material.poisson_ratio;
  // Walls: the paper does not give the tray's material; the walls are taken to be of the
  // soil's own material (docs/soil.md), which is also what the benchmark workload specifies.
  const ElasticPair soil_pair = makeElasticPair(soil_youngs, nu, soil_youngs, nu);
  laws.model = options.model;
  // Type-C rolling (Ai et al. 2011) is the only model with a rolling spring to keep and the
  // only one whose dashpot reads the rolling inertia.
  const bool type_c_rolling =
      options.model == SoilContactModel::Eepa
          ? settings.soil_soil.rolling_model == RollingResistanceModel::ElasticPlasticSpring
          : options.hertz_mindlin.rolling_model == RollingResistanceModel::ElasticPlasticSpring;
  needs_rolling_inertia = type_c_rolling;
  pair_history.keeps_rolling_spring = type_c_rolling;
  if (options.model == SoilContactModel::Eepa) {
    laws.eepa_soil = makeEepaLaw(settings.soil_soil, soil_pair);
    laws.eepa_wall = makeEepaLaw(settings.soil_soil, soil_pair);
  } else {
    laws.hertz_soil = makeHertzMindlinLaw(options.hertz_mindlin, soil_pair);
    laws.hertz_wall = makeHertzMindlinLaw(options.hertz_mindlin, soil_pair);
  }

  image.periodic_x = domain.periodic_x;
  image.periodic_y = domain.periodic_y;
  image.length = domain.length;
  image.width = domain.width;
  const double list_range = 2.0 * radius + settings.verlet_skin;
  if ((domain.periodic_x && domain.length < 2.0 * list_range) ||
      (domain.periodic_y && domain.width < 2.0 * list_range)) {
    throw std::invalid_argument("a periodic soil bed must be at least " +
                                millimetres(2.0 * list_range) +
                                " long and wide (two neighbour ranges)");
  }
  // Floor: the plane z = 0 tilted about y, then about x.
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(domain.floor_tilt_about_x, Vec3::UnitX()) *
                                Eigen::AngleAxisd(-domain.floor_tilt_about_y, Vec3::UnitY()))
                                   .toRotationMatrix();
  walls.push_back(Wall{Vec3::Zero(), tilt * Vec3::UnitZ()});
  if (!domain.periodic_x) {
    walls.push_back(Wall{Vec3::Zero(), Vec3::UnitX()});
    walls.push_back(Wall{Vec3(domain.length, 0, 0), -Vec3::UnitX()});
  }
  if (!domain.periodic_y) {
    walls.push_back(Wall{Vec3::Zero(), Vec3::UnitY()});
    walls.push_back(Wall{Vec3(0, domain.width, 0), -Vec3::UnitY()});
  }
  domain_walls = walls.size();
}

std::uint32_t SoilBed::Impl::addBody(std::uint32_t id, ParticleShape shape, const Vec3& position,
                                     const Quaternion& orientation, const Vec3& velocity,
                                     const Vec3& angular_velocity, double sphere_radius,
                                     bool fixed) {
  if (!(sphere_radius > 0.0)) {
    throw std::invalid_argument("a soil sphere needs a radius > 0");
  }
  if (id >= (1u << 30)) {
    throw std::invalid_argument("too many soil particles (ids above 2^30)");
  }
  const double density = settings.material.density;
  double mass = 0.0;
  Vec3 inertia;
  if (shape == ParticleShape::Sphere) {
    mass = density * sphereVolume(sphere_radius);
    inertia = Vec3::Constant(density * sphereInertiaPerDensity(sphere_radius));
  } else {
    mass = density * clump.volume;
    inertia = density * clump.principal_inertia_per_density;
  }
  bodies.position.push_back(position);
  bodies.velocity.push_back(fixed ? Vec3::Zero() : velocity);
  bodies.angular_velocity.push_back(fixed ? Vec3::Zero() : angular_velocity);
  bodies.orientation.push_back(orientation); // normalised by the callers that take user input
  bodies.rotation.push_back(orientation.toRotationMatrix());
  bodies.force.push_back(Vec3::Zero());
  bodies.torque.push_back(Vec3::Zero());
  bodies.mass.push_back(mass);
  bodies.principal_inertia.push_back(inertia);
  bodies.integrated.push_back(0);
  bodies.first_sphere.push_back(0);
  bodies.sphere_count.push_back(shape == ParticleShape::Sphere ? 1 : 3);
  bodies.id.push_back(id);
  bodies.shape.push_back(shape);
  bodies.sphere_radius.push_back(sphere_radius);
  bodies.user_fixed.push_back(fixed ? 1 : 0);
  if (slot_of_id.size() <= id) {
    slot_of_id.resize(id + 1, kNoSlot);
  }
  const auto slot = static_cast<std::uint32_t>(bodies.size() - 1);
  slot_of_id[id] = slot;
  next_id = std::max(next_id, id + 1);
  // Its spheres go to the end of the sphere arrays at once, so the measurements (heights,
  // solid fraction) see a bed that has not been stepped yet, e.g. one loaded from a file.
  // They take no part in the computation before the rebuild that requireRebuild asks for.
  bodies.first_sphere[slot] = static_cast<std::uint32_t>(spheres.size());
  for (int member = 0; member < bodies.sphere_count[slot]; ++member) {
    spheres.position.push_back(position);
    spheres.arm.push_back(Vec3::Zero());
    spheres.radius.push_back(sphere_radius);
    spheres.body.push_back(slot);
    spheres.role.push_back(SphereRole::Excluded);
    spheres.id.push_back(sphereIdOf(id, member));
  }
  updateSpheresOfBody(slot);
  for (std::uint32_t sphere = bodies.first_sphere[slot]; sphere < spheres.size(); ++sphere) {
    spheres.reference.push_back(spheres.position[sphere]);
  }
  max_radius = std::max(max_radius, sphere_radius);
  requireRebuild();
  return id;
}

std::uint32_t SoilBed::Impl::bodySlot(std::uint32_t id) const {
  if (id >= slot_of_id.size() || slot_of_id[id] == kNoSlot) {
    throw std::out_of_range("no soil particle with id " + std::to_string(id));
  }
  return slot_of_id[id];
}

std::string SoilBed::Impl::describeSphere(std::uint32_t sphere) const {
  const std::uint32_t body = spheres.body[sphere];
  std::string text = "soil particle " + std::to_string(bodies.id[body]);
  if (bodies.shape[body] == ParticleShape::Clump3) {
    text += " (clump sphere " + std::to_string(spheres.id[sphere] % 4) + ")";
  }
  return text;
}

// ---------------------------------------------------------------------------------------
// SoilBed
// ---------------------------------------------------------------------------------------

SoilBed::SoilBed(const SoilBedSettings& settings, const BedDomain& domain,
                 const SoilBedOptions& options)
    : impl_(std::make_unique<Impl>(settings, domain, options)) {}
SoilBed::~SoilBed() = default;
SoilBed::SoilBed(SoilBed&&) noexcept = default;
SoilBed& SoilBed::operator=(SoilBed&&) noexcept = default;

std::uint32_t SoilBed::addSphere(const Vec3& position, const Vec3& velocity, bool fixed) {
  return impl_->addBody(impl_->next_id, ParticleShape::Sphere, position, Quaternion::Identity(),
                        velocity, Vec3::Zero(), impl_->radius, fixed);
}

std::uint32_t SoilBed::addClump(const Vec3& position, const Quaternion& orientation,
                                const Vec3& velocity, bool fixed) {
  return impl_->addBody(impl_->next_id, ParticleShape::Clump3, position, orientation.normalized(),
                        velocity, Vec3::Zero(), impl_->radius, fixed);
}

std::uint32_t SoilBed::addSphereOfRadius(const Vec3& position, double radius, const Vec3& velocity,
                                         bool fixed) {
  return impl_->addBody(impl_->next_id, ParticleShape::Sphere, position, Quaternion::Identity(),
                        velocity, Vec3::Zero(), radius, fixed);
}

void SoilBed::removeParticles(const std::vector<std::uint32_t>& ids) {
  Impl& bed = *impl_;
  std::vector<std::uint8_t> remove(bed.bodies.size(), 0);
  for (std::uint32_t id : ids) {
    remove[bed.bodySlot(id)] = 1;
  }
  // Keep the pair histories through the removal: store them by id, then compact.
  bed.dormant_pairs = bed.carriedPairHistories();
  bed.dormant_walls = bed.carriedWallHistories();
  bed.list = HalfNeighbourList{};
  bed.wall_slots.clear();
  BodyArrays& b = bed.bodies;
  std::size_t kept = 0;
  for (std::size_t body = 0; body < b.size(); ++body) {
    if (remove[body]) {
      bed.slot_of_id[b.id[body]] = kNoSlot;
      continue;
    }
    const auto move = [&](auto& values) { values[kept] = values[body]; };
    move(b.position);
    move(b.velocity);
    move(b.angular_velocity);
    move(b.orientation);
    move(b.rotation);
    move(b.force);
    move(b.torque);
    move(b.mass);
    move(b.principal_inertia);
    move(b.integrated);
    move(b.first_sphere);
    move(b.sphere_count);
    move(b.id);
    move(b.shape);
    move(b.sphere_radius);
    move(b.user_fixed);
    bed.slot_of_id[b.id[kept]] = static_cast<std::uint32_t>(kept);
    ++kept;
  }
  const auto shrink = [&](auto& values) { values.resize(kept); };
  shrink(b.position);
  shrink(b.velocity);
  shrink(b.angular_velocity);
  shrink(b.orientation);
  shrink(b.rotation);
  shrink(b.force);
  shrink(b.torque);
  shrink(b.mass);
  shrink(b.principal_inertia);
  shrink(b.integrated);
  shrink(b.first_sphere);
  shrink(b.sphere_count);
  shrink(b.id);
  shrink(b.shape);
  shrink(b.sphere_radius);
  shrink(b.user_fixed);
  bed.rebuildSphereArrays();
  // Histories with a removed sphere are dropped.
  const auto gone = [&](std::uint32_t sphere_id) {
    const std::uint32_t body_id = bodyIdOfSphere(sphere_id);
    return body_id >= bed.slot_of_id.size() || bed.slot_of_id[body_id] == kNoSlot;
  };
  std::erase_if(bed.dormant_pairs, [&](const KeyedHistory& entry) {
    return gone(static_cast<std::uint32_t>(entry.key >> 32)) ||
           gone(static_cast<std::uint32_t>(entry.key & 0xffffffffu));
  });
  std::erase_if(bed.dormant_walls, [&](const KeyedHistory& entry) {
    return gone(static_cast<std::uint32_t>(entry.key >> 8));
  });
  bed.requireRebuild();
}

void SoilBed::setParticleVelocity(std::uint32_t id, const Vec3& velocity,
                                  const Vec3& angular_velocity) {
  const std::uint32_t slot = impl_->bodySlot(id);
  impl_->bodies.velocity[slot] = velocity;
  impl_->bodies.angular_velocity[slot] = angular_velocity;
}

std::size_t SoilBed::particleCount() const {
  return impl_->bodies.size();
}

std::size_t SoilBed::sphereCount() const {
  std::size_t count = 0;
  for (std::uint8_t members : impl_->bodies.sphere_count) {
    count += members;
  }
  return count;
}

ParticleState SoilBed::particle(std::uint32_t id) const {
  const std::uint32_t slot = impl_->bodySlot(id);
  const BodyArrays& b = impl_->bodies;
  ParticleState state;
  state.id = id;
  state.shape = b.shape[slot];
  state.fixed = b.user_fixed[slot] != 0;
  state.position = b.position[slot];
  state.orientation = b.orientation[slot];
  state.velocity = b.velocity[slot];
  state.angular_velocity = b.angular_velocity[slot];
  return state;
}

std::vector<ParticleState> SoilBed::particles() const {
  std::vector<ParticleState> states;
  states.reserve(particleCount());
  for (std::uint32_t id = 0; id < impl_->slot_of_id.size(); ++id) {
    if (impl_->slot_of_id[id] != kNoSlot) {
      states.push_back(particle(id));
    }
  }
  return states;
}

double SoilBed::particleMass(std::uint32_t id) const {
  return impl_->bodies.mass[impl_->bodySlot(id)];
}

double SoilBed::sphereRadius() const {
  return impl_->radius;
}

const std::vector<Wall>& SoilBed::walls() const {
  return impl_->walls;
}

int SoilBed::addWall(const Wall& wall) {
  Wall added = wall;
  added.normal.normalize();
  impl_->walls.push_back(added);
  impl_->requireRebuild();
  return static_cast<int>(impl_->walls.size() - 1);
}

ExternalBodyId SoilBed::addExternalBody(const ExternalBodyDescription& body,
                                        const ExternalBodyState& state) {
  if (body.spheres.empty()) {
    throw std::invalid_argument("an external body needs at least one sphere");
  }
  if (!(body.mass > 0.0) || !(body.shear_modulus > 0.0)) {
    throw std::invalid_argument("an external body needs a mass > 0 and a shear modulus > 0");
  }
  ExternalBody external;
  external.description = body;
  const ElasticPair elastic = makeElasticPair(
      youngsModulusFromShear(body.shear_modulus, body.poisson_ratio), body.poisson_ratio,
      impl_->soil_youngs, impl_->settings.material.poisson_ratio);
  external.law = makeEepaLaw(body.contact, elastic);
  external.state = state;
  external.state.orientation.normalize();
  for (const ExternalSphere& sphere : body.spheres) {
    if (!(sphere.radius > 0.0)) {
      throw std::invalid_argument("an external body's sphere needs a radius > 0");
    }
    external.bounding_radius =
        std::max(external.bounding_radius, sphere.centre.norm() + sphere.radius);
  }
  external.reference_position = state.position;
  external.reference_orientation = external.state.orientation;
  impl_->externals.push_back(std::move(external));
  if (impl_->active_distance > 0.0) {
    impl_->requireRebuild();
  }
  impl_->forces_valid = false;
  return static_cast<ExternalBodyId>(impl_->externals.size() - 1);
}

namespace {
ExternalBody& externalAt(std::vector<ExternalBody>& externals, ExternalBodyId body) {
  if (body < 0 || static_cast<std::size_t>(body) >= externals.size() || !externals[body].alive) {
    throw std::out_of_range("no external body " + std::to_string(body));
  }
  return externals[body];
}
} // namespace

void SoilBed::setExternalBodyState(ExternalBodyId body, const ExternalBodyState& state) {
  ExternalBody& external = externalAt(impl_->externals, body);
  external.state = state;
  external.state.orientation.normalize();
  external.sum = ExternalBodyWrench{};
  external.steps_averaged = 0;
  external.state_at_step_end = false;
}

void SoilBed::setExternalBodyStateAtStepEnd(ExternalBodyId body, const ExternalBodyState& state) {
  setExternalBodyState(body, state);
  externalAt(impl_->externals, body).state_at_step_end = true;
}

ExternalBodyState SoilBed::externalBodyState(ExternalBodyId body) const {
  return externalAt(impl_->externals, body).state;
}

ExternalBodyReport SoilBed::externalBodyReport(ExternalBodyId body) const {
  const ExternalBody& external = externalAt(impl_->externals, body);
  ExternalBodyReport report;
  report.last = external.last;
  report.steps_averaged = external.steps_averaged;
  if (external.steps_averaged > 0) {
    report.mean.force = external.sum.force / external.steps_averaged;
    report.mean.torque = external.sum.torque / external.steps_averaged;
  }
  report.contacts = static_cast<int>(external.contacts.size());
  return report;
}

void SoilBed::removeExternalBody(ExternalBodyId body) {
  externalAt(impl_->externals, body).alive = false;
  impl_->requireRebuild();
}

void SoilBed::setActiveRegion(double distance) {
  impl_->active_distance = distance;
  impl_->requireRebuild();
}

std::size_t SoilBed::activeParticleCount() const {
  return impl_->active_bodies;
}

std::size_t SoilBed::activeSphereCount() const {
  return impl_->active_spheres;
}

std::vector<IntegratedSphere> SoilBed::integratedSpheres() const {
  const BodyArrays& b = impl_->bodies;
  const SphereArrays& s = impl_->spheres;
  std::vector<IntegratedSphere> integrated;
  for (std::size_t body = 0; body < b.size(); ++body) {
    if (b.integrated[body] == 0) {
      continue;
    }
    for (int k = 0; k < b.sphere_count[body]; ++k) {
      const std::uint32_t sphere = b.first_sphere[body] + k;
      integrated.push_back({b.id[body], s.position[sphere], s.radius[sphere],
                            b.velocity[body] + b.angular_velocity[body].cross(s.arm[sphere])});
    }
  }
  return integrated;
}

double SoilBed::timeStep() const {
  return impl_->dt;
}

void SoilBed::setThreads(int threads) {
  if (threads < 1) {
    throw std::invalid_argument("the soil bed needs at least one thread");
  }
  impl_->options.threads = threads;
}

void SoilBed::step() {
  impl_->step();
}

void SoilBed::steps(long long count) {
  for (long long k = 0; k < count; ++k) {
    impl_->step();
  }
}

long long SoilBed::stepCount() const {
  return impl_->step_count;
}
double SoilBed::time() const {
  return impl_->time;
}

double SoilBed::kineticEnergy() const {
  const BodyArrays& b = impl_->bodies;
  double energy = 0.0;
  for (std::size_t body = 0; body < b.size(); ++body) {
    const Vec3 spin_body = b.orientation[body].conjugate() * b.angular_velocity[body];
    energy += 0.5 * b.mass[body] * b.velocity[body].squaredNorm() +
              0.5 * spin_body.dot(b.principal_inertia[body].cwiseProduct(spin_body));
  }
  return energy;
}

double SoilBed::translationalKineticEnergy() const {
  const BodyArrays& b = impl_->bodies;
  double energy = 0.0;
  for (std::size_t body = 0; body < b.size(); ++body) {
    energy += 0.5 * b.mass[body] * b.velocity[body].squaredNorm();
  }
  return energy;
}

double SoilBed::gravitationalPotentialEnergy() const {
  const BodyArrays& b = impl_->bodies;
  double energy = 0.0;
  for (std::size_t body = 0; body < b.size(); ++body) {
    energy -= b.mass[body] * impl_->domain.gravity.dot(b.position[body]);
  }
  return energy;
}

double SoilBed::maxParticleSpeed() const {
  double speed = 0.0;
  for (const Vec3& velocity : impl_->bodies.velocity) {
    speed = std::max(speed, velocity.norm());
  }
  return speed;
}

std::vector<BedContact> SoilBed::contacts() const {
  const Impl& bed = *impl_;
  std::vector<BedContact> found;
  for (std::size_t i = 0; i + 1 < bed.list.offsets.size(); ++i) {
    for (std::uint32_t pair = bed.list.offsets[i]; pair < bed.list.offsets[i + 1]; ++pair) {
      if (!bed.pair_touching[pair]) {
        continue;
      }
      const std::uint32_t j = bed.list.partners[pair];
      const Vec3 separation = bed.image.shortest(bed.spheres.position[i] - bed.spheres.position[j]);
      BedContact contact;
      contact.sphere_i = bed.spheres.id[i];
      contact.sphere_j = bed.spheres.id[j];
      contact.overlap = bed.spheres.radius[i] + bed.spheres.radius[j] - separation.norm();
      contact.effective_radius = bed.spheres.radius[i] * bed.spheres.radius[j] /
                                 (bed.spheres.radius[i] + bed.spheres.radius[j]);
      contact.normal = separation.normalized();
      contact.force = bed.options.record_contact_forces
                          ? bed.pair_force[pair]
                          : Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      contact.normal_force = contact.force.dot(contact.normal);
      found.push_back(contact);
    }
  }
  for (std::size_t slot = 0; slot < bed.wall_slots.size(); ++slot) {
    if (!bed.wall_touching[slot]) {
      continue;
    }
    const std::uint32_t sphere = bed.wall_slots[slot].sphere;
    const Wall& wall = bed.walls[bed.wall_slots[slot].wall];
    BedContact contact;
    contact.sphere_i = bed.spheres.id[sphere];
    contact.sphere_j = std::numeric_limits<std::uint32_t>::max();
    contact.wall = bed.wall_slots[slot].wall;
    contact.overlap =
        bed.spheres.radius[sphere] - (bed.spheres.position[sphere] - wall.point).dot(wall.normal);
    contact.effective_radius = bed.spheres.radius[sphere];
    contact.normal = wall.normal;
    contact.force = bed.wall_force[slot];
    contact.normal_force = contact.force.dot(contact.normal);
    found.push_back(contact);
  }
  return found;
}

double SoilBed::contactsPerSphere() const {
  const Impl& bed = *impl_;
  std::size_t touching = 0;
  for (std::uint8_t flag : bed.pair_touching) {
    touching += flag;
  }
  const std::size_t count = bed.spheres.size();
  return count == 0 ? 0.0 : 2.0 * static_cast<double>(touching) / static_cast<double>(count);
}

double SoilBed::contactsPerParticle() const {
  const Impl& bed = *impl_;
  std::size_t touching = 0;
  for (std::size_t i = 0; i + 1 < bed.list.offsets.size(); ++i) {
    for (std::uint32_t pair = bed.list.offsets[i]; pair < bed.list.offsets[i + 1]; ++pair) {
      touching += bed.pair_touching[pair];
    }
  }
  const std::size_t count = bed.bodies.size();
  return count == 0 ? 0.0 : 2.0 * static_cast<double>(touching) / static_cast<double>(count);
}

double SoilBed::solidFraction(const Vec3& lower, const Vec3& upper, double spacing) const {
  const Impl& bed = *impl_;
  // Positions may have left the periodic box since the last rebuild; the grid bins them where
  // they were, so the query is made through a freshly binned copy of all spheres.
  std::vector<SphereRole> roles(bed.spheres.size(), SphereRole::Boundary);
  std::vector<Vec3> positions(bed.spheres.size());
  for (std::size_t sphere = 0; sphere < positions.size(); ++sphere) {
    positions[sphere] = bed.image.wrapped(bed.spheres.position[sphere]);
  }
  const NeighbourInput input{positions, bed.spheres.radius, bed.spheres.body,
                             roles,     bed.image,          0.0};
  CellGrid grid;
  grid.build(input, 2.0 * bed.max_radius);
  long long inside = 0;
  long long total = 0;
  for (double z = lower.z() + 0.5 * spacing; z < upper.z(); z += spacing) {
    for (double y = lower.y() + 0.5 * spacing; y < upper.y(); y += spacing) {
      for (double x = lower.x() + 0.5 * spacing; x < upper.x(); x += spacing) {
        const Vec3 point = bed.image.wrapped(Vec3(x, y, z));
        bool covered = false;
        grid.forEachNear(point, bed.max_radius, [&](std::uint32_t sphere) {
          const double r = bed.spheres.radius[sphere];
          covered = covered || bed.image.shortest(point - positions[sphere]).squaredNorm() <= r * r;
        });
        inside += covered ? 1 : 0;
        ++total;
      }
    }
  }
  return total == 0 ? 0.0 : static_cast<double>(inside) / static_cast<double>(total);
}

double SoilBed::heightQuantile(double fraction) const {
  std::vector<double> heights;
  for (const Vec3& position : impl_->spheres.position) {
    heights.push_back(position.z());
  }
  if (heights.empty()) {
    return 0.0;
  }
  const auto rank = static_cast<std::size_t>(std::clamp(fraction, 0.0, 1.0) *
                                             static_cast<double>(heights.size() - 1));
  std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(rank),
                   heights.end());
  return heights[rank];
}

std::uint64_t SoilBed::stateHash() const {
  Fnv1a hash;
  for (const ParticleState& state : particles()) {
    hash.add(state.id);
    hash.add(state.position);
    hash.add(state.orientation.coeffs());
    hash.add(state.velocity);
    hash.add(state.angular_velocity);
  }
  for (const KeyedHistory& entry : impl_->carriedPairHistories()) {
    hash.add(entry.key);
    hash.add(entry.history);
  }
  for (const KeyedHistory& entry : impl_->carriedWallHistories()) {
    hash.add(entry.key);
    hash.add(entry.history);
  }
  return hash.value();
}

BedTimings SoilBed::timings() const {
  return impl_->timings;
}
const SoilBedSettings& SoilBed::settings() const {
  return impl_->settings;
}
const BedDomain& SoilBed::domain() const {
  return impl_->domain;
}
const SoilBedOptions& SoilBed::options() const {
  return impl_->options;
}

SoilBed::Snapshot SoilBed::snapshot() const {
  Snapshot snapshot;
  for (const ParticleState& state : particles()) {
    const std::uint32_t slot = impl_->bodySlot(state.id);
    snapshot.particles.push_back({state, impl_->bodies.sphere_radius[slot],
                                  impl_->bodies.force[slot], impl_->bodies.torque[slot]});
  }
  for (const KeyedHistory& entry : impl_->carriedPairHistories()) {
    snapshot.pair_histories.push_back({static_cast<std::uint32_t>(entry.key >> 32),
                                       static_cast<std::uint32_t>(entry.key & 0xffffffffu),
                                       entry.history});
  }
  for (const KeyedHistory& entry : impl_->carriedWallHistories()) {
    snapshot.wall_histories.push_back({static_cast<std::uint32_t>(entry.key >> 8),
                                       static_cast<int>(entry.key & 0xffu), entry.history});
  }
  snapshot.extra_walls.assign(
      impl_->walls.begin() + static_cast<std::ptrdiff_t>(impl_->domain_walls), impl_->walls.end());
  snapshot.next_id = impl_->next_id;
  snapshot.step = impl_->step_count;
  snapshot.time = impl_->time;
  return snapshot;
}

SoilBed SoilBed::fromSnapshot(const SoilBedSettings& settings, const BedDomain& domain,
                              const SoilBedOptions& options, const Snapshot& snapshot) {
  SoilBed bed(settings, domain, options);
  Impl& impl = *bed.impl_;
  for (const Snapshot::Particle& particle : snapshot.particles) {
    const ParticleState& state = particle.state;
    impl.addBody(state.id, state.shape, state.position, state.orientation, state.velocity,
                 state.angular_velocity, particle.radius, state.fixed);
    impl.bodies.force.back() = particle.force;
    impl.bodies.torque.back() = particle.torque;
  }
  impl.forces_from_snapshot = !snapshot.particles.empty();
  for (const Wall& wall : snapshot.extra_walls) {
    bed.addWall(wall);
  }
  // The histories are matched to the pairs at the first rebuild.
  for (const Snapshot::PairHistory& entry : snapshot.pair_histories) {
    impl.dormant_pairs.push_back({pairKey(entry.sphere_lo, entry.sphere_hi), entry.history});
  }
  for (const Snapshot::WallHistory& entry : snapshot.wall_histories) {
    impl.dormant_walls.push_back({wallKey(entry.sphere, entry.wall), entry.history});
  }
  sortByKey(impl.dormant_pairs);
  sortByKey(impl.dormant_walls);
  impl.next_id = std::max(impl.next_id, snapshot.next_id);
  impl.step_count = snapshot.step;
  impl.time = snapshot.time;
  return bed;
}

} // namespace seedtwin::soil
