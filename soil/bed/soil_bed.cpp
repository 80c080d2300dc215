#include "soil/bed/soil_bed.h"

#include "soil/bed/fnv_hash.h"
#include "soil/bed/soil_bed_impl.h"
#include "soil/bed/time_step.h"
#include "soil/contact/elastic_pair.h"
#include "soil/contact/vector_clones.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace seedtwin::soil {

namespace {

constexpr std::uint32_t kNoSlot = std::numeric_limits<std::uint32_t>::max();
// Above this many spheres the pair loop prefetches its partners' data: the per-pair and
// per-sphere arrays of 100 000 spheres (some 30 MB) no longer fit the cache.
constexpr std::size_t kPrefetchAboveSpheres = 100000;
// Listed pairs per batch of the force loop: the batch's arrays stay in the L1/L2 cache.
constexpr std::size_t kBatchPairs = 512;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// q advanced by a rotation of angle |theta| about theta (world frame). A DEM step turns a
// particle by 1e-3 rad or less: there the series of cos(a/2) and sin(a/2)/a to a^6 are exact
// to round-off (next terms below 1e-19) and much cheaper than sincos.
Quaternion rotated(const Quaternion& orientation, const Vec3& theta) {
  const double angle_squared = theta.squaredNorm();
  if (angle_squared == 0.0) {
    return orientation;
  }
  double cos_half = 0.0;
  double sin_half_over_angle = 0.0;
  if (angle_squared < 1e-6) {
    const double a2 = 0.25 * angle_squared; // (angle / 2)^2
    cos_half = 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0));
    sin_half_over_angle = 0.5 * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0)));
  } else {
    const double angle = std::sqrt(angle_squared);
    cos_half = std::cos(0.5 * angle);
    sin_half_over_angle = std::sin(0.5 * angle) / angle;
  }
  const Quaternion turn(cos_half, sin_half_over_angle * theta.x(), sin_half_over_angle * theta.y(),
                        sin_half_over_angle * theta.z());
  return (turn * orientation).normalized();
}

// 21 bits of each cell coordinate interleaved (Morton order, z-order curve).
std::uint64_t spreadBits(std::uint64_t value) {
  value &= 0x1fffff;
  value = (value | value << 32) & 0x1f00000000ffffULL;
  value = (value | value << 16) & 0x1f0000ff0000ffULL;
  value = (value | value << 8) & 0x100f00f00f00f00fULL;
  value = (value | value << 4) & 0x10c30c30c30c30c3ULL;
  value = (value | value << 2) & 0x1249249249249249ULL;
  return value;
}

std::uint64_t mortonCode(const Vec3& position, double cell) {
  const auto coordinate = [&](double x) {
    return static_cast<std::uint64_t>(std::clamp(std::floor(x / cell) + 1048576.0, 0.0, 2097151.0));
  };
  return spreadBits(coordinate(position.x())) | spreadBits(coordinate(position.y())) << 1 |
         spreadBits(coordinate(position.z())) << 2;
}

std::uint64_t wallKey(std::uint32_t sphere_id, int wall) {
  return (static_cast<std::uint64_t>(sphere_id) << 8) | static_cast<std::uint64_t>(wall);
}

const ContactHistory* findHistory(const std::vector<KeyedHistory>& sorted, std::uint64_t key,
                                  std::vector<std::uint8_t>& used) {
  const auto found = std::lower_bound(
      sorted.begin(), sorted.end(), key,
      [](const KeyedHistory& entry, std::uint64_t wanted) { return entry.key < wanted; });
  if (found == sorted.end() || found->key != key) {
    return nullptr;
  }
  used[static_cast<std::size_t>(found - sorted.begin())] = 1;
  return &found->history;
}

void sortByKey(std::vector<KeyedHistory>& histories) {
  std::sort(histories.begin(), histories.end(),
            [](const KeyedHistory& a, const KeyedHistory& b) { return a.key < b.key; });
}

// The union of two key-sorted history lists with disjoint keys, sorted.
std::vector<KeyedHistory> mergedByKey(const std::vector<KeyedHistory>& a,
                                      const std::vector<KeyedHistory>& b) {
  std::vector<KeyedHistory> merged(a.size() + b.size());
  std::merge(a.begin(), a.end(), b.begin(), b.end(), merged.begin(),
             [](const KeyedHistory& x, const KeyedHistory& y) { return x.key < y.key; });
  return merged;
}

// After a rebuild: the dormant store keeps its entries that no listed pair took and whose
// spheres are all frozen, and takes the listed ones that left the list frozen. Both inputs are
// sorted and disjoint; the store stays sorted. In place: the store holds the histories of the
// whole frozen bed and is far larger than the listed ones.
template <class Frozen>
void keepDormant(std::vector<KeyedHistory>& dormant, const std::vector<std::uint8_t>& used_dormant,
                 const std::vector<KeyedHistory>& listed,
                 const std::vector<std::uint8_t>& used_listed, const Frozen& frozen) {
  std::size_t kept = 0;
  for (std::size_t k = 0; k < dormant.size(); ++k) {
    if (!used_dormant[k] && frozen(dormant[k].key)) {
      if (kept != k) {
        dormant[kept] = dormant[k];
      }
      ++kept;
    }
  }
  dormant.resize(kept);
  for (std::size_t k = 0; k < listed.size(); ++k) {
    if (!used_listed[k] && frozen(listed[k].key)) {
      dormant.push_back(listed[k]);
    }
  }
  std::inplace_merge(dormant.begin(), dormant.begin() + static_cast<std::ptrdiff_t>(kept),
                     dormant.end(),
                     [](const KeyedHistory& x, const KeyedHistory& y) { return x.key < y.key; });
}

const ContactHistory* findHistoryIn(const std::vector<KeyedHistory>& listed,
                                    std::vector<std::uint8_t>& used_listed,
                                    const std::vector<KeyedHistory>& dormant,
                                    std::vector<std::uint8_t>& used_dormant, std::uint64_t key) {
  const ContactHistory* history = findHistory(listed, key, used_listed);
  return history != nullptr ? history : findHistory(dormant, key, used_dormant);
}

std::string millimetres(double metres) {
  std::ostringstream text;
  text.precision(4);
  text << metres * 1e3 << " mm";
  return text.str();
}

} // namespace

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

// ---------------------------------------------------------------------------------------
// sphere arrays and roles
// ---------------------------------------------------------------------------------------

void SoilBed::Impl::updateSpheresOfBody(std::uint32_t body) {
  const std::uint32_t first = bodies.first_sphere[body];
  if (bodies.shape[body] == ParticleShape::Sphere) {
    spheres.position[first] = bodies.position[body];
    return;
  }
  const Eigen::Matrix3d& rotation = bodies.rotation[body];
  for (int member = 0; member < 3; ++member) {
    const Vec3 arm = rotation * clump.member_offsets[member];
    spheres.arm[first + member] = arm;
    spheres.position[first + member] = bodies.position[body] + arm;
  }
}

void SoilBed::Impl::rebuildSphereArrays() {
  std::size_t sphere_count = 0;
  for (std::size_t body = 0; body < bodies.size(); ++body) {
    bodies.first_sphere[body] = static_cast<std::uint32_t>(sphere_count);
    sphere_count += bodies.sphere_count[body];
  }
  spheres.position.assign(sphere_count, Vec3::Zero());
  spheres.arm.assign(sphere_count, Vec3::Zero());
  spheres.radius.resize(sphere_count);
  spheres.body.resize(sphere_count);
  spheres.role.assign(sphere_count, SphereRole::Excluded);
  spheres.id.resize(sphere_count);
  for (std::size_t body = 0; body < bodies.size(); ++body) {
    for (int member = 0; member < bodies.sphere_count[body]; ++member) {
      const std::uint32_t sphere = bodies.first_sphere[body] + member;
      spheres.radius[sphere] = bodies.sphere_radius[body];
      spheres.body[sphere] = static_cast<std::uint32_t>(body);
      spheres.id[sphere] = sphereIdOf(bodies.id[body], member);
    }
    updateSpheresOfBody(static_cast<std::uint32_t>(body));
  }
  spheres.reference = spheres.position;
}

// Integrated: free bodies (all of them, or those near an external body when the active
// region is on). Boundary: fixed ones and the shell of one interaction range around the
// active region. The rest is excluded from the computation.
void SoilBed::Impl::assignRoles() {
  // The shell must hold every sphere a moving sphere can touch before the next rebuild: up
  // to 2 r_max + skin from a moving sphere. A body moves when its nearest sphere is within
  // the distance, so its farthest sphere may lie a member span further out (the distance
  // between two clump centres), and the shell is widened by it. Without the span a far clump
  // sphere met soil that was never listed and pushed into it unresisted (0.2 mm overlaps,
  // found with an 8 mm tray patch).
  double member_span = 0.0;
  for (const Vec3& a : clump.member_offsets) {
    for (const Vec3& b : clump.member_offsets) {
      member_span = std::max(member_span, (a - b).norm());
    }
  }
  const double shell = 2.0 * max_radius + settings.verlet_skin + member_span;
  active_bodies = 0;
  moving_bodies.clear();
  in_play_spheres.clear();
  for (std::size_t body = 0; body < bodies.size(); ++body) {
    bool in_play = true;
    bool integrated = bodies.user_fixed[body] == 0;
    if (active_distance > 0.0) {
      // Distance from the body's spheres to the nearest external sphere surface.
      double nearest = std::numeric_limits<double>::max();
      for (const ExternalBody& external : externals) {
        if (!external.alive) {
          continue;
        }
        const double reach =
            active_distance + shell + external.bounding_radius + clump.bounding_radius;
        if (image.shortest(bodies.position[body] - image.wrapped(external.state.position))
                .squaredNorm() > reach * reach) {
          continue;
        }
        const Eigen::Matrix3d rotation = external.state.orientation.toRotationMatrix();
        for (const ExternalSphere& member : external.description.spheres) {
          const Vec3 centre = image.wrapped(external.state.position + rotation * member.centre);
          for (int k = 0; k < bodies.sphere_count[body]; ++k) {
            const std::uint32_t sphere = bodies.first_sphere[body] + k;
            const double gap =
                image.shortest(spheres.position[sphere] - centre).norm() - member.radius;
            nearest = std::min(nearest, gap);
          }
        }
      }
      in_play = nearest <= active_distance + shell;
      integrated = integrated && nearest <= active_distance;
    }
    if (!integrated) {
      // A body that is not integrated is held still (docs/soil.md, active region). Its force
      // is what gatherBodyForce would give it (no moving sphere: gravity alone), which it
      // then skips it.
      bodies.velocity[body].setZero();
      bodies.angular_velocity[body].setZero();
      bodies.force[body] = bodies.mass[body] * domain.gravity;
      bodies.torque[body].setZero();
    } else {
      moving_bodies.push_back(static_cast<std::uint32_t>(body));
    }
    bodies.integrated[body] = integrated ? 1 : 0;
    active_bodies += integrated ? 1 : 0;
    const SphereRole role =
        !in_play ? SphereRole::Excluded : (integrated ? SphereRole::Moving : SphereRole::Boundary);
    for (int k = 0; k < bodies.sphere_count[body]; ++k) {
      spheres.role[bodies.first_sphere[body] + k] = role;
      if (in_play) {
        in_play_spheres.push_back(bodies.first_sphere[body] + k);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------
// neighbour rebuild
// ---------------------------------------------------------------------------------------

std::vector<KeyedHistory> SoilBed::Impl::listedPairHistories() const {
  std::vector<KeyedHistory> listed;
  for (std::size_t i = 0; i + 1 < list.offsets.size(); ++i) {
    for (std::uint32_t pair = list.offsets[i]; pair < list.offsets[i + 1]; ++pair) {
      if (!pair_touching[pair]) {
        continue;
      }
      const std::uint32_t id_i = spheres.id[i];
      const std::uint32_t id_j = spheres.id[list.partners[pair]];
      if (id_i < id_j) {
        listed.push_back({pairKey(id_i, id_j), pair_history.get(pair)});
      } else {
        listed.push_back({pairKey(id_j, id_i), mirrored(pair_history.get(pair))});
      }
    }
  }
  sortByKey(listed);
  return listed;
}

std::vector<KeyedHistory> SoilBed::Impl::listedWallHistories() const {
  std::vector<KeyedHistory> listed;
  for (std::size_t slot = 0; slot < wall_slots.size(); ++slot) {
    if (wall_touching[slot]) {
      listed.push_back({wallKey(spheres.id[wall_slots[slot].sphere], wall_slots[slot].wall),
                        wall_history[slot]});
    }
  }
  sortByKey(listed);
  return listed;
}

std::vector<KeyedHistory> SoilBed::Impl::carriedPairHistories() const {
  return mergedByKey(dormant_pairs, listedPairHistories());
}

std::vector<KeyedHistory> SoilBed::Impl::carriedWallHistories() const {
  return mergedByKey(dormant_walls, listedWallHistories());
}

void SoilBed::Impl::rebuild() {
  const auto start = Clock::now();
  // Histories of the listed contacts; those of frozen contacts stay in the dormant stores.
  const std::vector<KeyedHistory> listed_pairs = listedPairHistories();
  const std::vector<KeyedHistory> listed_walls = listedWallHistories();

  // Periodic wrap (only a moved body can have left the box; spheres follow their body), then
  // (optionally) reorder the bodies along a Morton curve. With the active region on the bed
  // is not reordered: most of it is frozen in place, and reordering it would cost a pass over
  // every body at every rebuild for the few that move.
  for (std::size_t body = 0; body < bodies.size(); ++body) {
    const Vec3 wrapped = image.wrapped(bodies.position[body]);
    if (wrapped != bodies.position[body]) {
      bodies.position[body] = wrapped;
      updateSpheresOfBody(static_cast<std::uint32_t>(body));
    }
  }
  const double cell = 2.0 * max_radius + settings.verlet_skin;
  if (options.sort_along_curve && active_distance <= 0.0 && bodies.size() > 1) {
    std::vector<std::uint64_t> code(bodies.size());
    for (std::size_t body = 0; body < bodies.size(); ++body) {
      code[body] = mortonCode(bodies.position[body], cell);
    }
    std::vector<std::uint32_t> order(bodies.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return code[a] != code[b] ? code[a] < code[b] : bodies.id[a] < bodies.id[b];
    });
    const auto permute = [&](auto& values) {
      auto copy = values;
      for (std::size_t k = 0; k < order.size(); ++k) {
        values[k] = copy[order[k]];
      }
    };
    permute(bodies.position);
    permute(bodies.velocity);
    permute(bodies.angular_velocity);
    permute(bodies.orientation);
    permute(bodies.rotation);
    permute(bodies.force);
    permute(bodies.torque);
    permute(bodies.mass);
    permute(bodies.principal_inertia);
    permute(bodies.integrated);
    permute(bodies.sphere_count);
    permute(bodies.id);
    permute(bodies.shape);
    permute(bodies.sphere_radius);
    permute(bodies.user_fixed);
    for (std::size_t body = 0; body < bodies.size(); ++body) {
      slot_of_id[bodies.id[body]] = static_cast<std::uint32_t>(body);
    }
    rebuildSphereArrays();
  }
  // Unsorted, the sphere arrays are current: addBody appends, removeParticles and the sort
  // rebuild them, drift and the wrap move them.
  assignRoles();
  for (std::uint32_t sphere : in_play_spheres) {
    spheres.reference[sphere] = spheres.position[sphere];
  }

  const NeighbourInput input{spheres.position, spheres.radius, spheres.body,
                             spheres.role,     image,          settings.verlet_skin};
  grid.build(input, cell);
  buildHalfNeighbourList(input, grid, threadsFor(spheres.size()), list);
  const std::size_t sphere_count = spheres.size();
  const std::size_t pair_count = list.pairCount();

  assignPairBlocks();

  // Contact histories survive the rebuild by the stable ids of their spheres.
  pair_history.assign(pair_count);
  pair_touching.assign(pair_count, 0);
  pair_force.assign(options.record_contact_forces ? pair_count : 0, Vec3::Zero());
  std::vector<std::uint8_t> used_listed(listed_pairs.size(), 0);
  std::vector<std::uint8_t> used_dormant(dormant_pairs.size(), 0);
  for (std::size_t i = 0; i < sphere_count; ++i) {
    for (std::uint32_t pair = list.offsets[i]; pair < list.offsets[i + 1]; ++pair) {
      const std::uint32_t id_i = spheres.id[i];
      const std::uint32_t id_j = spheres.id[list.partners[pair]];
      const bool forward = id_i < id_j;
      const ContactHistory* history =
          findHistoryIn(listed_pairs, used_listed, dormant_pairs, used_dormant,
                        forward ? pairKey(id_i, id_j) : pairKey(id_j, id_i));
      if (history != nullptr) {
        pair_history.set(pair, forward ? *history : mirrored(*history));
        pair_touching[pair] = 1;
      }
    }
  }
  // Histories of frozen pairs (both spheres held still or excluded) wait for their spheres.
  const auto frozenSphere = [&](std::uint32_t sphere_id) {
    const std::uint32_t body_id = bodyIdOfSphere(sphere_id);
    if (body_id >= slot_of_id.size() || slot_of_id[body_id] == kNoSlot) {
      return false; // removed
    }
    return bodies.integrated[slot_of_id[body_id]] == 0;
  };
  keepDormant(dormant_pairs, used_dormant, listed_pairs, used_listed, [&](std::uint64_t key) {
    return frozenSphere(static_cast<std::uint32_t>(key >> 32)) &&
           frozenSphere(static_cast<std::uint32_t>(key & 0xffffffffu));
  });

  // Wall candidates: moving spheres closer to a wall than their radius plus the skin.
  wall_slots.clear();
  wall_offsets.assign(sphere_count + 1, 0);
  for (std::size_t sphere = 0; sphere < sphere_count; ++sphere) {
    if (spheres.role[sphere] == SphereRole::Moving) {
      for (std::size_t wall = 0; wall < walls.size(); ++wall) {
        const double gap = (spheres.position[sphere] - walls[wall].point).dot(walls[wall].normal) -
                           spheres.radius[sphere];
        if (gap < settings.verlet_skin) {
          wall_slots.push_back({static_cast<std::uint32_t>(sphere), static_cast<int>(wall)});
        }
      }
    }
    wall_offsets[sphere + 1] = static_cast<std::uint32_t>(wall_slots.size());
  }
  wall_history.assign(wall_slots.size(), ContactHistory{});
  wall_touching.assign(wall_slots.size(), 0);
  wall_force.assign(wall_slots.size(), Vec3::Zero());
  wall_torque.assign(wall_slots.size(), Vec3::Zero());
  std::vector<std::uint8_t> used_listed_walls(listed_walls.size(), 0);
  std::vector<std::uint8_t> used_dormant_walls(dormant_walls.size(), 0);
  for (std::size_t slot = 0; slot < wall_slots.size(); ++slot) {
    const ContactHistory* history =
        findHistoryIn(listed_walls, used_listed_walls, dormant_walls, used_dormant_walls,
                      wallKey(spheres.id[wall_slots[slot].sphere], wall_slots[slot].wall));
    if (history != nullptr) {
      wall_history[slot] = *history;
      wall_touching[slot] = 1;
    }
  }
  keepDormant(
      dormant_walls, used_dormant_walls, listed_walls, used_listed_walls,
      [&](std::uint64_t key) { return frozenSphere(static_cast<std::uint32_t>(key >> 8)); });

  for (ExternalBody& external : externals) {
    external.reference_position = external.state.position;
    external.reference_orientation = external.state.orientation;
    external.reach.valid = false; // the grid and the sphere slots may have changed
  }
  rebuild_needed = false;
  ++timings.rebuilds;
  timings.neighbour_search += secondsSince(start);
}

// The pair blocks of the in-play spheres and the spill slots of the pairs that cross from one
// block into a later one (soil_bed_impl.h). A block is long enough that most partners of its
// spheres lie in it (the spheres are sorted along a Morton curve), short enough that its sums
// stay in the cache, and there are enough blocks to share among threads.
void SoilBed::Impl::assignPairBlocks() {
  constexpr std::size_t kMinBlocks = 16;
  constexpr std::size_t kShortestBlock = 256; // spheres
  constexpr std::size_t kLongestBlock = 4096; // spheres (4096 x 48 bytes of sums)
  const std::size_t in_play_count = in_play_spheres.size();
  const std::size_t block_length =
      std::clamp(in_play_count / kMinBlocks, kShortestBlock, kLongestBlock);
  block_start.clear();
  for (std::size_t k = 0; k < in_play_count; k += block_length) {
    block_start.push_back(static_cast<std::uint32_t>(k));
  }
  block_start.push_back(static_cast<std::uint32_t>(in_play_count));

  const std::size_t sphere_count = spheres.size();
  spill_slot.assign(list.pairCount(), kNoSpill);
  spill_offsets.assign(sphere_count + 1, 0);
  const auto forEachCrossingPair = [&](auto&& visit) {
    for (std::size_t block = 0; block + 1 < block_start.size(); ++block) {
      const std::uint32_t last_sphere = in_play_spheres[block_start[block + 1] - 1];
      for (std::uint32_t k = block_start[block]; k < block_start[block + 1]; ++k) {
        const std::uint32_t i = in_play_spheres[k];
        for (std::uint32_t pair = list.offsets[i]; pair < list.offsets[i + 1]; ++pair) {
          if (list.partners[pair] > last_sphere) {
            visit(pair, list.partners[pair]);
          }
        }
      }
    }
  };
  forEachCrossingPair([&](std::uint32_t, std::uint32_t partner) { ++spill_offsets[partner + 1]; });
  for (std::size_t sphere = 0; sphere < sphere_count; ++sphere) {
    spill_offsets[sphere + 1] += spill_offsets[sphere];
  }
  std::vector<std::uint32_t> fill(spill_offsets.begin(), spill_offsets.end() - 1);
  forEachCrossingPair(
      [&](std::uint32_t pair, std::uint32_t partner) { spill_slot[pair] = fill[partner]++; });
  spill_reaction.assign(spill_offsets.back(), PairReaction{});
}

// ---------------------------------------------------------------------------------------
// forces
// ---------------------------------------------------------------------------------------

void PairBatch::reserve(std::size_t pairs) {
  if (pairs <= capacity()) {
    return;
  }
  for (std::vector<std::uint32_t>* indices :
       {&listed_index, &ended_pairs, &pair, &sphere_i, &sphere_j, &body_i, &body_j}) {
    indices->resize(pairs);
  }
  for (std::vector<double>* values :
       {&lever_i_x,           &lever_i_y,  &lever_i_z,  &lever_j_x,  &lever_j_y,
        &lever_j_z,           &rolling_x,  &rolling_y,  &rolling_z,  &torque_i_x,
        &torque_i_y,          &torque_i_z, &torque_j_x, &torque_j_y, &torque_j_z,
        &overlap_allowance,   &listed_x,   &listed_y,   &listed_z,   &listed_squared,
        &listed_range_squared}) {
    values->resize(pairs);
  }
  law.reserve(pairs);
}

// Stage 1a: the separation (minimum image of x_i - x_j), its square and the squared contact
// range of every listed pair in [first_pair, end_pair), as one vector loop over the pairs
// (the partners' positions are independent loads, which the processor overlaps).
SEEDTWIN_VECTOR_CLONES
void SoilBed::Impl::listedSeparations(std::uint32_t first_pair, std::uint32_t end_pair,
                                      PairBatch& batch) const {
  const std::uint32_t* __restrict owners = list.owners.data();
  const std::uint32_t* __restrict partners = list.partners.data();
  const double* __restrict centres = spheres.position.data()->data();
  const double* __restrict radius = spheres.radius.data();
  double* __restrict listed_x = batch.listed_x.data();
  double* __restrict listed_y = batch.listed_y.data();
  double* __restrict listed_z = batch.listed_z.data();
  double* __restrict listed_squared = batch.listed_squared.data();
  double* __restrict listed_range_squared = batch.listed_range_squared.data();
  // Half a period, or infinity along a direction that is not periodic (no offset exceeds it).
  const double length = image.length;
  const double width = image.width;
  const double infinity = std::numeric_limits<double>::infinity();
  const double half_length = image.periodic_x ? 0.5 * length : infinity;
  const double half_width = image.periodic_y ? 0.5 * width : infinity;
  const std::size_t listed = end_pair - first_pair;
  // The partners' positions ahead of the vector loop, in a bed too large for the cache (see
  // pairKinematics).
  const std::size_t prefetch_count = spheres.size() > kPrefetchAboveSpheres ? listed : 0;
  for (std::size_t q = 0; q < prefetch_count; ++q) {
    __builtin_prefetch(&centres[3 * partners[first_pair + q]]);
  }
#pragma omp simd
  for (std::size_t q = 0; q < listed; ++q) {
    const std::uint32_t i = owners[first_pair + q];
    const std::uint32_t j = partners[first_pair + q];
    // PeriodicImage::shortest, branch-free
    const double offset_x = centres[3 * i] - centres[3 * j];
    const double offset_y = centres[3 * i + 1] - centres[3 * j + 1];
    const double offset_z = centres[3 * i + 2] - centres[3 * j + 2];
    const double x = offset_x > half_length    ? offset_x - length
                     : offset_x < -half_length ? offset_x + length
                                               : offset_x;
    const double y = offset_y > half_width    ? offset_y - width
                     : offset_y < -half_width ? offset_y + width
                                              : offset_y;
    const double contact_range = radius[i] + radius[j];
    listed_x[q] = x;
    listed_y[q] = y;
    listed_z[q] = offset_z;
    listed_squared[q] = x * x + y * y + offset_z * offset_z;
    listed_range_squared[q] = contact_range * contact_range;
  }
}

// Stage 1b: the touching pairs among the listed pairs [first_pair, end_pair) (those of a run of
// in-play spheres, consecutive in the list: spheres out of play list none), as their indices q
// among the listed ones, compacted; the ones that just separated forget their history. Returns
// the number of touching pairs.
std::size_t SoilBed::Impl::collectTouchingPairs(std::uint32_t first_pair, std::uint32_t end_pair,
                                                PairBatch& batch) {
  listedSeparations(first_pair, end_pair, batch);
  const double* __restrict listed_squared = batch.listed_squared.data();
  const double* __restrict listed_range_squared = batch.listed_range_squared.data();
  std::uint8_t* __restrict touching = pair_touching.data();
  std::uint32_t* __restrict listed_index = batch.listed_index.data();
  std::uint32_t* __restrict ended_pairs = batch.ended_pairs.data();
  const std::uint32_t listed = end_pair - first_pair;
  std::size_t count = 0;
  std::size_t ended_count = 0;
  // Branch-free (a third of the listed pairs touch, in no pattern the processor can predict):
  // every index is written at the next free entry of its list, and the count advances only for
  // a pair that belongs there.
  for (std::uint32_t q = 0; q < listed; ++q) {
    const std::uint32_t pair = first_pair + q;
    const std::size_t touches = listed_squared[q] < listed_range_squared[q] ? 1 : 0;
    listed_index[count] = q;
    ended_pairs[ended_count] = pair;
    count += touches;
    ended_count += (touches ^ 1u) & touching[pair];
  }
  // The contacts that just ended forget their history.
  for (std::size_t k = 0; k < ended_count; ++k) {
    const std::uint32_t pair = ended_pairs[k];
    touching[pair] = 0;
    pair_history.reset(pair);
    if (spill_slot[pair] != kNoSpill) {
      spill_reaction[spill_slot[pair]] = PairReaction{};
    }
  }
  return count;
}

// Stage 2: the contact kinematics of the touching pairs (normal, overlap, lever arms, relative
// velocity at the contact point, R*, m*), as one vector loop. The operations are those of the
// scalar expressions they replace (Eigen sums left to right), so the results are the same bits.
SEEDTWIN_VECTOR_CLONES
void SoilBed::Impl::pairKinematics(std::size_t count, std::uint32_t first_pair,
                                   PairBatch& batch) const {
  const std::uint32_t* __restrict sphere_bodies = spheres.body.data();
  const std::uint32_t* __restrict owners = list.owners.data();
  const std::uint32_t* __restrict partners = list.partners.data();
  const std::uint32_t* __restrict listed_index = batch.listed_index.data();
  std::uint32_t* __restrict pair_out = batch.pair.data();
  std::uint32_t* __restrict sphere_i = batch.sphere_i.data();
  std::uint32_t* __restrict sphere_j = batch.sphere_j.data();
  std::uint32_t* __restrict body_i = batch.body_i.data();
  std::uint32_t* __restrict body_j = batch.body_j.data();
  const double* __restrict separation_x = batch.listed_x.data();
  const double* __restrict separation_y = batch.listed_y.data();
  const double* __restrict separation_z = batch.listed_z.data();
  const double* __restrict distance_squared = batch.listed_squared.data();
  const double* __restrict radii = spheres.radius.data();
  const double* __restrict arms = spheres.arm.data()->data();
  const double* __restrict velocities = bodies.velocity.data()->data();
  const double* __restrict spins = bodies.angular_velocity.data()->data();
  const double* __restrict masses = bodies.mass.data();
  double* __restrict lever_i_x = batch.lever_i_x.data();
  double* __restrict lever_i_y = batch.lever_i_y.data();
  double* __restrict lever_i_z = batch.lever_i_z.data();
  double* __restrict lever_j_x = batch.lever_j_x.data();
  double* __restrict lever_j_y = batch.lever_j_y.data();
  double* __restrict lever_j_z = batch.lever_j_z.data();
  HertzMindlinBatch& law = batch.law;
  double* __restrict overlap = law.overlap.data();
  double* __restrict normal_x = law.normal_x.data();
  double* __restrict normal_y = law.normal_y.data();
  double* __restrict normal_z = law.normal_z.data();
  double* __restrict velocity_x = law.velocity_x.data();
  double* __restrict velocity_y = law.velocity_y.data();
  double* __restrict velocity_z = law.velocity_z.data();
  double* __restrict twist_angle = law.twist_angle.data();
  double* __restrict effective_radius = law.effective_radius.data();
  double* __restrict effective_mass = law.effective_mass.data();
  double* __restrict overlap_allowance = batch.overlap_allowance.data();
  const double overlap_limit = settings.max_overlap_fraction;
  const double step = dt;
  // The partners' body data ahead of the vector loop's gathers, in a bed too large for the
  // cache (docs/soil.md, 18 Dec 2026: +4.5 % at 200 000 spheres, -3 % at 50 000, where the data
  // is in the cache and the prefetches are extra work).
  const std::size_t prefetch_count = spheres.size() > kPrefetchAboveSpheres ? count : 0;
  for (std::size_t c = 0; c < prefetch_count; ++c) {
    const std::uint32_t body = sphere_bodies[partners[first_pair + listed_index[c]]];
    __builtin_prefetch(&velocities[3 * body]);
    __builtin_prefetch(&spins[3 * body]);
  }
#pragma omp simd
  for (std::size_t c = 0; c < count; ++c) {
    const std::uint32_t q = listed_index[c];
    const std::uint32_t pair = first_pair + q;
    const std::uint32_t i = owners[pair];
    const std::uint32_t j = partners[pair];
    pair_out[c] = pair;
    sphere_i[c] = i;
    sphere_j[c] = j;
    const std::uint32_t bi = sphere_bodies[i];
    const std::uint32_t bj = sphere_bodies[j];
    body_i[c] = bi;
    body_j[c] = bj;
    const double radius_i = radii[i];
    const double radius_j = radii[j];
    const double contact_range = radius_i + radius_j;
    const double distance = std::sqrt(distance_squared[q]);
    const double delta = contact_range - distance;
    const double inverse_distance = 1.0 / distance;
    const double nx = separation_x[q] * inverse_distance; // from j to i
    const double ny = separation_y[q] * inverse_distance;
    const double nz = separation_z[q] * inverse_distance;
    // Contact point in the middle of the overlap; lever arms from each centre of mass.
    const double reach_i = -(radius_i - 0.5 * delta);
    const double reach_j = radius_j - 0.5 * delta;
    const double sphere_lever_i_x = reach_i * nx;
    const double sphere_lever_i_y = reach_i * ny;
    const double sphere_lever_i_z = reach_i * nz;
    const double sphere_lever_j_x = reach_j * nx;
    const double sphere_lever_j_y = reach_j * ny;
    const double sphere_lever_j_z = reach_j * nz;
    const double li_x = arms[3 * i] + sphere_lever_i_x;
    const double li_y = arms[3 * i + 1] + sphere_lever_i_y;
    const double li_z = arms[3 * i + 2] + sphere_lever_i_z;
    const double lj_x = arms[3 * j] + sphere_lever_j_x;
    const double lj_y = arms[3 * j + 1] + sphere_lever_j_y;
    const double lj_z = arms[3 * j + 2] + sphere_lever_j_z;
    const double wi_x = spins[3 * bi];
    const double wi_y = spins[3 * bi + 1];
    const double wi_z = spins[3 * bi + 2];
    const double wj_x = spins[3 * bj];
    const double wj_y = spins[3 * bj + 1];
    const double wj_z = spins[3 * bj + 2];
    // v_i + w_i x l_i - v_j - w_j x l_j
    velocity_x[c] = velocities[3 * bi] + (wi_y * li_z - wi_z * li_y) - velocities[3 * bj] -
                    (wj_y * lj_z - wj_z * lj_y);
    velocity_y[c] = velocities[3 * bi + 1] + (wi_z * li_x - wi_x * li_z) - velocities[3 * bj + 1] -
                    (wj_z * lj_x - wj_x * lj_z);
    velocity_z[c] = velocities[3 * bi + 2] + (wi_x * li_y - wi_y * li_x) - velocities[3 * bj + 2] -
                    (wj_x * lj_y - wj_y * lj_x);
    const double mean_spin_normal =
        0.5 * (wi_x + wj_x) * nx + 0.5 * (wi_y + wj_y) * ny + 0.5 * (wi_z + wj_z) * nz;
    twist_angle[c] = mean_spin_normal * step;
    overlap[c] = delta;
    normal_x[c] = nx;
    normal_y[c] = ny;
    normal_z[c] = nz;
    lever_i_x[c] = sphere_lever_i_x;
    lever_i_y[c] = sphere_lever_i_y;
    lever_i_z[c] = sphere_lever_i_z;
    lever_j_x[c] = sphere_lever_j_x;
    lever_j_y[c] = sphere_lever_j_y;
    lever_j_z[c] = sphere_lever_j_z;
    effective_radius[c] = radius_i * radius_j / contact_range;
    overlap_allowance[c] = overlap_limit * std::min(radius_i, radius_j);
    const double mass_i = masses[bi];
    const double mass_j = masses[bj];
    effective_mass[c] = mass_i * mass_j / (mass_i + mass_j);
  }
}

// Stage 3: the contact law. Hertz-Mindlin without rolling resistance runs batched; every other
// law is called per contact on ContactKinematics rebuilt from the batch.
template <class SoilCall>
void SoilBed::Impl::pairLaw(const SoilCall& soil_call, std::size_t count, PairBatch& batch) {
  HertzMindlinBatch& law = batch.law;
  if constexpr (std::is_same_v<SoilCall, HertzMindlinCall>) {
    if (soil_call.law->rolling.friction == 0.0) {
      // Only the tangential spring: the law has no other history (the rest stays zero).
      Vec3* __restrict springs = pair_history.tangential_spring.data();
      for (std::size_t c = 0; c < count; ++c) {
        const Vec3& spring = springs[batch.pair[c]];
        law.spring_x[c] = spring.x();
        law.spring_y[c] = spring.y();
        law.spring_z[c] = spring.z();
      }
      hertzMindlinContacts(*soil_call.law, dt, count, law);
      std::fill_n(batch.rolling_x.begin(), count, 0.0);
      std::fill_n(batch.rolling_y.begin(), count, 0.0);
      std::fill_n(batch.rolling_z.begin(), count, 0.0);
      for (std::size_t c = 0; c < count; ++c) {
        springs[batch.pair[c]] = Vec3(law.spring_x[c], law.spring_y[c], law.spring_z[c]);
      }
      return;
    }
  }
  ContactKinematics kinematics;
  kinematics.dt = dt;
  for (std::size_t c = 0; c < count; ++c) {
    const std::uint32_t body_i = batch.body_i[c];
    const std::uint32_t body_j = batch.body_j[c];
    const Vec3& spin_i = bodies.angular_velocity[body_i];
    const Vec3& spin_j = bodies.angular_velocity[body_j];
    kinematics.overlap = law.overlap[c];
    kinematics.normal = Vec3(law.normal_x[c], law.normal_y[c], law.normal_z[c]);
    kinematics.relative_velocity = Vec3(law.velocity_x[c], law.velocity_y[c], law.velocity_z[c]);
    kinematics.relative_angular_velocity = spin_i - spin_j;
    kinematics.mean_angular_velocity = 0.5 * (spin_i + spin_j);
    kinematics.effective_radius = law.effective_radius[c];
    kinematics.effective_mass = law.effective_mass[c];
    if (needs_rolling_inertia) {
      kinematics.rolling_inertia = reducedRollingInertia(body_i, spheres.radius[batch.sphere_i[c]],
                                                         body_j, spheres.radius[batch.sphere_j[c]]);
    }
    const std::uint32_t pair = batch.pair[c];
    const ContactResult result = soil_call(kinematics, pair_history.get(pair));
    pair_history.set(pair, result.history);
    law.force_x[c] = result.force.x();
    law.force_y[c] = result.force.y();
    law.force_z[c] = result.force.z();
    batch.rolling_x[c] = result.rolling_torque.x();
    batch.rolling_y[c] = result.rolling_torque.y();
    batch.rolling_z[c] = result.rolling_torque.z();
  }
}

// Stage 4a: torques about the two centres, l_i x f + M_r on i and -(l_j x f) - M_r on j.
SEEDTWIN_VECTOR_CLONES
static void pairTorques(std::size_t count, PairBatch& batch) {
  const HertzMindlinBatch& law = batch.law;
  const double* __restrict force_x = law.force_x.data();
  const double* __restrict force_y = law.force_y.data();
  const double* __restrict force_z = law.force_z.data();
  const double* __restrict rolling_x = batch.rolling_x.data();
  const double* __restrict rolling_y = batch.rolling_y.data();
  const double* __restrict rolling_z = batch.rolling_z.data();
  const double* __restrict lever_i_x = batch.lever_i_x.data();
  const double* __restrict lever_i_y = batch.lever_i_y.data();
  const double* __restrict lever_i_z = batch.lever_i_z.data();
  const double* __restrict lever_j_x = batch.lever_j_x.data();
  const double* __restrict lever_j_y = batch.lever_j_y.data();
  const double* __restrict lever_j_z = batch.lever_j_z.data();
  double* __restrict torque_i_x = batch.torque_i_x.data();
  double* __restrict torque_i_y = batch.torque_i_y.data();
  double* __restrict torque_i_z = batch.torque_i_z.data();
  double* __restrict torque_j_x = batch.torque_j_x.data();
  double* __restrict torque_j_y = batch.torque_j_y.data();
  double* __restrict torque_j_z = batch.torque_j_z.data();
#pragma omp simd
  for (std::size_t c = 0; c < count; ++c) {
    const double fx = force_x[c];
    const double fy = force_y[c];
    const double fz = force_z[c];
    torque_i_x[c] = (lever_i_y[c] * fz - lever_i_z[c] * fy) + rolling_x[c];
    torque_i_y[c] = (lever_i_z[c] * fx - lever_i_x[c] * fz) + rolling_y[c];
    torque_i_z[c] = (lever_i_x[c] * fy - lever_i_y[c] * fx) + rolling_z[c];
    torque_j_x[c] = -(lever_j_y[c] * fz - lever_j_z[c] * fy) - rolling_x[c];
    torque_j_y[c] = -(lever_j_z[c] * fx - lever_j_x[c] * fz) - rolling_y[c];
    torque_j_z[c] = -(lever_j_x[c] * fy - lever_j_y[c] * fx) - rolling_z[c];
  }
}

// Stage 4b: the pairs' forces and torques into the per-pair arrays (what sphere j gets) and the
// sums over each listing sphere's pairs in list order (what sphere i gets), and the overlap
// health check by the smallest pair index.
void SoilBed::Impl::storePairResults(std::size_t first, std::size_t last, std::size_t count,
                                     PairBatch& batch, HealthFailure& failure) {
  pairTorques(count, batch);
  const HertzMindlinBatch& law = batch.law;
  const double* __restrict force_x = law.force_x.data();
  const double* __restrict force_y = law.force_y.data();
  const double* __restrict force_z = law.force_z.data();
  const double* __restrict torque_i_x = batch.torque_i_x.data();
  const double* __restrict torque_i_y = batch.torque_i_y.data();
  const double* __restrict torque_i_z = batch.torque_i_z.data();
  const double* __restrict torque_j_x = batch.torque_j_x.data();
  const double* __restrict torque_j_y = batch.torque_j_y.data();
  const double* __restrict torque_j_z = batch.torque_j_z.data();
  const std::uint32_t* __restrict pairs = batch.pair.data();
  const std::uint32_t* __restrict partners = batch.sphere_j.data();
  const std::uint32_t* __restrict spills = spill_slot.data();
  std::uint8_t* __restrict touching = pair_touching.data();
  const bool record_forces = options.record_contact_forces;
  const std::uint32_t block_first_sphere = batch.block_first_sphere;
  const std::uint32_t block_last_sphere = batch.block_last_sphere;
  for (std::size_t c = 0; c < count; ++c) {
    const std::uint32_t pair = pairs[c];
    touching[pair] = 1;
    const Vec3 force(force_x[c], force_y[c], force_z[c]);
    const Vec3 torque_j(torque_j_x[c], torque_j_y[c], torque_j_z[c]);
    if (record_forces) {
      pair_force[pair] = force;
    }
    // The partner's block decides, as in assignPairBlocks; comparing indices at hand instead
    // of reading the pair's spill slot spares a load per touching pair from an array as long
    // as the neighbour list.
    if (partners[c] <= block_last_sphere) {
      batch.partner_force[partners[c] - block_first_sphere] += force;
      batch.partner_torque[partners[c] - block_first_sphere] += torque_j;
    } else {
      spill_reaction[spills[pair]] = PairReaction{force, torque_j};
    }
    if (law.overlap[c] > batch.overlap_allowance[c] && (!failure.failed || pair < failure.order)) {
      const std::uint32_t i = batch.sphere_i[c];
      const std::uint32_t j = batch.sphere_j[c];
      failure.failed = true;
      failure.order = pair;
      failure.message = "the overlap between " + describeSphere(i) + " and " + describeSphere(j) +
                        " is " + millimetres(law.overlap[c]) +
                        ", above soil.max_overlap_fraction (" +
                        std::to_string(settings.max_overlap_fraction) + ") of the radius";
    }
  }
  // Per listing sphere, in list order, the sums over its touching pairs (the batch holds them
  // in pair order, so each sphere's are one run). The pairs that do not touch are left out:
  // they would add +0.0, which changes no sum (a sum that starts at +0.0 is never -0.0).
  const std::uint32_t* __restrict owners = batch.sphere_i.data();
  std::size_t c = 0;
  for (std::size_t k = first; k < last; ++k) {
    const std::uint32_t i = in_play_spheres[k];
    double sum_fx = 0.0;
    double sum_fy = 0.0;
    double sum_fz = 0.0;
    double sum_tx = 0.0;
    double sum_ty = 0.0;
    double sum_tz = 0.0;
    for (; c < count && owners[c] == i; ++c) {
      sum_fx += force_x[c];
      sum_fy += force_y[c];
      sum_fz += force_z[c];
      sum_tx += torque_i_x[c];
      sum_ty += torque_i_y[c];
      sum_tz += torque_i_z[c];
    }
    listed_force[i] = Vec3(sum_fx, sum_fy, sum_fz);
    listed_torque[i] = Vec3(sum_tx, sum_ty, sum_tz);
  }
}

// One sphere-wall candidate (the wall list is short: spheres near a wall).
template <class WallCall>
void SoilBed::Impl::wallForces(const WallCall& wall_call, std::size_t slot,
                               ContactKinematics& kinematics, HealthFailure& failure) {
  const double overlap_limit = settings.max_overlap_fraction;
  const std::uint32_t sphere = wall_slots[slot].sphere;
  const Wall& wall = walls[wall_slots[slot].wall];
  const double radius_s = spheres.radius[sphere];
  const double gap = (spheres.position[sphere] - wall.point).dot(wall.normal);
  if (gap >= radius_s) {
    if (wall_touching[slot]) {
      wall_touching[slot] = 0;
      wall_history[slot] = ContactHistory{};
      wall_force[slot].setZero();
      wall_torque[slot].setZero();
    }
    return;
  }
  const double overlap = radius_s - gap;
  const std::uint32_t body = spheres.body[sphere];
  const Vec3 lever_sphere = -(radius_s - 0.5 * overlap) * wall.normal;
  const Vec3 lever = spheres.arm[sphere] + lever_sphere;
  kinematics.overlap = overlap;
  kinematics.normal = wall.normal;
  kinematics.relative_velocity = bodies.velocity[body] + bodies.angular_velocity[body].cross(lever);
  kinematics.relative_angular_velocity = bodies.angular_velocity[body];
  kinematics.mean_angular_velocity = 0.5 * bodies.angular_velocity[body];
  kinematics.effective_radius = radius_s;
  kinematics.effective_mass = bodies.mass[body];
  if (needs_rolling_inertia) {
    kinematics.rolling_inertia = rollingInertia(body, radius_s);
  }
  const ContactResult result = wall_call(kinematics, wall_history[slot]);
  wall_history[slot] = result.history;
  wall_touching[slot] = 1;
  wall_force[slot] = result.force;
  wall_torque[slot] = lever_sphere.cross(result.force) + result.rolling_torque;
  const std::uint64_t order = (1ULL << 40) + slot;
  if (overlap > overlap_limit * radius_s && (!failure.failed || order < failure.order)) {
    failure.failed = true;
    failure.order = order;
    failure.message = "the overlap between " + describeSphere(sphere) + " and wall " +
                      std::to_string(wall_slots[slot].wall) + " is " + millimetres(overlap) +
                      ", above soil.max_overlap_fraction (" + std::to_string(overlap_limit) +
                      ") of the radius";
  }
}

// The pairs listed by the in-play spheres [begin, end) (one pair block), in batches of about
// kBatchPairs listed pairs: the batch's arrays stay in the L1/L2 cache.
template <class SoilCall>
void SoilBed::Impl::pairBlockForces(const SoilCall& soil_call, std::size_t begin, std::size_t end,
                                    PairBatch& batch, HealthFailure& failure) {
  // The block's partner sums, by sphere index from the block's first sphere (in-play spheres
  // ascend, but with an active region they need not be consecutive).
  const std::uint32_t block_first_sphere = in_play_spheres[begin];
  const std::size_t block_span = in_play_spheres[end - 1] - block_first_sphere + 1;
  batch.block_first_sphere = block_first_sphere;
  batch.block_last_sphere = in_play_spheres[end - 1];
  if (batch.partner_force.size() < block_span) {
    batch.partner_force.resize(block_span);
    batch.partner_torque.resize(block_span);
  }
  for (std::size_t k = begin; k < end; ++k) {
    batch.partner_force[in_play_spheres[k] - block_first_sphere].setZero();
    batch.partner_torque[in_play_spheres[k] - block_first_sphere].setZero();
  }
  std::size_t first = begin;
  while (first < end) {
    // The spheres [first, last) list at most the batch's capacity of pairs.
    std::size_t last = first;
    std::size_t listed = 0;
    while (last < end) {
      const std::uint32_t sphere = in_play_spheres[last];
      const std::size_t pairs = list.offsets[sphere + 1] - list.offsets[sphere];
      if (last > first && listed + pairs > kBatchPairs) {
        break;
      }
      listed += pairs;
      ++last;
    }
    batch.reserve(listed); // only a sphere with more than kBatchPairs partners grows it
    const std::uint32_t first_pair = list.offsets[in_play_spheres[first]];
    const std::uint32_t end_pair = list.offsets[in_play_spheres[last - 1] + 1];
    const std::size_t count = collectTouchingPairs(first_pair, end_pair, batch);
    pairKinematics(count, first_pair, batch);
    pairLaw(soil_call, count, batch);
    storePairResults(first, last, count, batch, failure);
    first = last;
  }
  // Every pair of the block is in: its partner sums are complete (later blocks add through
  // spill slots), so each sphere's listed sums take them now, the first operation of
  // gatherBodyForce's fixed order.
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t sphere = in_play_spheres[k];
    listed_force[sphere] = listed_force[sphere] - batch.partner_force[sphere - block_first_sphere];
    listed_torque[sphere] =
        listed_torque[sphere] + batch.partner_torque[sphere - block_first_sphere];
  }
}

template <class SoilCall, class WallCall>
void SoilBed::Impl::pairAndWallForces(const SoilCall& soil_call, const WallCall& wall_call) {
  const int thread_count = forceThreads();
  std::vector<HealthFailure> failures(thread_count);
  if (pair_batches.size() < static_cast<std::size_t>(thread_count)) {
    pair_batches.resize(thread_count);
  }
  listed_force.resize(spheres.size());
  listed_torque.resize(spheres.size());
  // A thread takes whole pair blocks; each sum has an order fixed by the blocks
  // (soil_bed_impl.h), so the thread count never changes a bit of the result.
  // The threads share the blocks by their listed pairs (the work), not by their spheres.
  const std::size_t block_count = block_start.size() - 1;
  const auto firstPairOfBlock = [&](std::size_t block) -> std::size_t {
    return block < block_count ? list.offsets[in_play_spheres[block_start[block]]]
                               : list.offsets[in_play_spheres.back() + 1];
  };
  std::vector<std::size_t> thread_first_block(thread_count + 1, block_count);
  if (block_count > 0) {
    const std::size_t first_pair = firstPairOfBlock(0);
    const std::size_t pairs = firstPairOfBlock(block_count) - first_pair;
    for (int thread = 0; thread < thread_count; ++thread) {
      const std::size_t share = first_pair + pairs * thread / thread_count;
      std::size_t block = thread == 0 ? 0 : thread_first_block[thread - 1];
      while (block < block_count && firstPairOfBlock(block) < share) {
        ++block;
      }
      thread_first_block[thread] = thread == 0 ? 0 : block;
    }
  }
#pragma omp parallel num_threads(thread_count)
  {
    const int thread = omp_get_thread_num();
    HealthFailure& failure = failures[thread];
    PairBatch& batch = pair_batches[thread];
    batch.reserve(kBatchPairs);
    for (std::size_t block = thread_first_block[thread]; block < thread_first_block[thread + 1];
         ++block) {
      pairBlockForces(soil_call, block_start[block], block_start[block + 1], batch, failure);
    }

    // Walls (the list is short: spheres near a wall).
    ContactKinematics kinematics;
    kinematics.dt = dt;
#pragma omp for schedule(static)
    for (std::size_t slot = 0; slot < wall_slots.size(); ++slot) {
      wallForces(wall_call, slot, kinematics, failure);
    }
    // (the loop's barrier: every pair and wall result is stored)
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < moving_bodies.size(); ++k) {
      gatherBodyForce(moving_bodies[k]);
    }
  }
  for (const HealthFailure& failure : failures) {
    if (failure.failed && (!health.failed || failure.order < health.order)) {
      health = failure;
    }
  }
}

// Per body: gravity plus the pair, wall and member-sphere sums in a fixed order.
// Bodies not integrated keep the gravity-only force assignRoles gave them.
void SoilBed::Impl::gatherBodyForce(std::uint32_t body) {
  Vec3 force = bodies.mass[body] * domain.gravity;
  Vec3 torque = Vec3::Zero();
  const std::uint32_t first = bodies.first_sphere[body];
  for (std::uint32_t sphere = first; sphere < first + bodies.sphere_count[body]; ++sphere) {
    if (spheres.role[sphere] != SphereRole::Moving) {
      continue;
    }
    Vec3 sphere_force = listed_force[sphere];
    Vec3 sphere_torque = listed_torque[sphere];
    for (std::uint32_t k = spill_offsets[sphere]; k < spill_offsets[sphere + 1]; ++k) {
      sphere_force -= spill_reaction[k].force;
      sphere_torque += spill_reaction[k].torque_j;
    }
    for (std::uint32_t slot = wall_offsets[sphere]; slot < wall_offsets[sphere + 1]; ++slot) {
      sphere_force += wall_force[slot];
      sphere_torque += wall_torque[slot];
    }
    force += sphere_force;
    torque += sphere_torque + spheres.arm[sphere].cross(sphere_force);
  }
  bodies.force[body] = force;
  bodies.torque[body] = torque;
}

// Lists the soil spheres and member spheres that can touch while the reach holds
// (ExternalReach, soil_bed_impl.h). Until the reach is listed again a member centre moves at
// most half the skin; until the next rebuild (which clears every reach) a soil sphere stays
// within half the skin of its position at the last rebuild, so within one skin of where it is
// now. A pair apart by more than both radii plus 1.5 skins now cannot touch before then. The
// grid bins the last rebuild's positions, another half skin away, hence the query of 2 skins.
void SoilBed::Impl::listExternalReach(ExternalBody& external,
                                      const std::vector<Vec3>& member_centres,
                                      const std::vector<Vec3>& wrapped_centres) {
  const double skin = settings.verlet_skin;
  // A rounding allowance far below any length of the contact (m).
  constexpr double kRoundingAllowance = 1e-9;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> reachable; // (sphere, member)
  for (std::uint32_t member = 0; member < member_centres.size(); ++member) {
    const double member_radius = external.description.spheres[member].radius;
    const Vec3& wrapped_centre = wrapped_centres[member];
    grid.forEachNear(
        member_centres[member], member_radius + max_radius + 2.0 * skin, [&](std::uint32_t sphere) {
          const double distance = image.shortest(wrapped_centre - spheres.position[sphere]).norm();
          const double reach =
              member_radius + spheres.radius[sphere] + 1.5 * skin + kRoundingAllowance;
          if (distance <= reach) {
            reachable.emplace_back(sphere, member);
          }
        });
  }
  std::sort(reachable.begin(), reachable.end(), [&](const auto& a, const auto& b) {
    return spheres.id[a.first] != spheres.id[b.first] ? spheres.id[a.first] < spheres.id[b.first]
                                                      : a.second < b.second;
  });
  reachable.erase(std::unique(reachable.begin(), reachable.end()), reachable.end());
  ExternalReach& reach = external.reach;
  reach.spheres.clear();
  reach.members.clear();
  reach.member_offsets.clear();
  for (const auto& [sphere, member] : reachable) {
    if (reach.spheres.empty() || reach.spheres.back() != sphere) {
      reach.spheres.push_back(sphere);
      reach.member_offsets.push_back(static_cast<std::uint32_t>(reach.members.size()));
    }
    reach.members.push_back(member);
  }
  reach.member_offsets.push_back(static_cast<std::uint32_t>(reach.members.size()));
  reach.position = external.state.position;
  reach.orientation = external.state.orientation;
  reach.valid = true;
}

// An upper bound on how far any point of an external body has moved since it was at
// (position, orientation), m: a turn by angle a moves a point at distance r from the centre
// of mass by at most a r, and the body lies within its bounding radius.
double SoilBed::Impl::movedSince(const ExternalBody& external, const Vec3& position,
                                 const Quaternion& orientation) {
  const double turn = external.state.orientation.angularDistance(orientation);
  return (external.state.position - position).norm() + turn * external.bounding_radius;
}

// Whether no member centre can have moved more than half the skin since the reach was listed.
bool SoilBed::Impl::reachHolds(const ExternalBody& external, double half_skin) {
  return external.reach.valid &&
         movedSince(external, external.reach.position, external.reach.orientation) <= half_skin;
}

// External bodies, serially and in a fixed order: one contact per (body, soil sphere), at
// the member sphere that overlaps that soil sphere most (docs/soil.md: no double stiffness
// or adhesion where overlapping member spheres touch one soil particle). The soil spheres
// are those of the body's reach, in the order of their stable ids.
void SoilBed::Impl::externalBodyForces() {
  std::vector<Vec3> member_centres;
  std::vector<Vec3> wrapped_centres;
  for (ExternalBody& external : externals) {
    if (!external.alive) {
      continue;
    }
    const Eigen::Matrix3d rotation = external.state.orientation.toRotationMatrix();
    member_centres.clear();
    wrapped_centres.clear();
    for (const ExternalSphere& member : external.description.spheres) {
      member_centres.push_back(external.state.position + rotation * member.centre);
      // Wrapped first: a seed may be any number of periods away from the soil patch.
      wrapped_centres.push_back(image.wrapped(member_centres.back()));
    }
    if (!reachHolds(external, 0.5 * settings.verlet_skin)) {
      listExternalReach(external, member_centres, wrapped_centres);
    }
    const ExternalReach& reach = external.reach;

    std::vector<std::pair<std::uint32_t, ContactHistory>> touched;
    Vec3 force_sum = Vec3::Zero();
    Vec3 torque_sum = Vec3::Zero();
    for (std::size_t k = 0; k < reach.spheres.size(); ++k) {
      const std::uint32_t sphere = reach.spheres[k];
      const double radius_s = spheres.radius[sphere];
      int deepest = -1;
      double deepest_overlap = 0.0;
      Vec3 deepest_separation = Vec3::Zero();
      for (std::uint32_t slot = reach.member_offsets[k]; slot < reach.member_offsets[k + 1];
           ++slot) {
        const std::uint32_t member = reach.members[slot];
        const Vec3 separation = image.shortest(wrapped_centres[member] - spheres.position[sphere]);
        const double overlap =
            external.description.spheres[member].radius + radius_s - separation.norm();
        if (overlap > deepest_overlap) {
          deepest = static_cast<int>(member);
          deepest_overlap = overlap;
          deepest_separation = separation;
        }
      }
      if (deepest < 0) {
        continue;
      }
      const double radius_m = external.description.spheres[deepest].radius;
      const Vec3 normal = deepest_separation.normalized(); // from the soil sphere to the body
      const std::uint32_t body = spheres.body[sphere];
      const Vec3 lever_soil_sphere = (radius_s - 0.5 * deepest_overlap) * normal;
      const Vec3 lever_soil = spheres.arm[sphere] + lever_soil_sphere;
      const Vec3 lever_body = (member_centres[deepest] - external.state.position) -
                              (radius_m - 0.5 * deepest_overlap) * normal;
      ContactKinematics kinematics;
      kinematics.dt = dt;
      kinematics.overlap = deepest_overlap;
      kinematics.normal = normal;
      kinematics.relative_velocity =
          external.state.velocity + external.state.angular_velocity.cross(lever_body) -
          bodies.velocity[body] - bodies.angular_velocity[body].cross(lever_soil);
      kinematics.relative_angular_velocity =
          external.state.angular_velocity - bodies.angular_velocity[body];
      kinematics.mean_angular_velocity =
          0.5 * (external.state.angular_velocity + bodies.angular_velocity[body]);
      // Ai et al. 2011 eq. 17 with the external body's inertia about the contact taken as
      // that of its member sphere, (7/5) m r^2 scaled by its mass share: the seed is massive
      // compared with a soil grain, so the soil grain's term dominates the reduced inertia.
      kinematics.rolling_inertia = rollingInertia(body, radius_s);
      kinematics.effective_radius = radius_m * radius_s / (radius_m + radius_s);
      // Eq. 12 (EDEM): the seed's rolling torque has the lever from its centre of mass to the
      // contact, not R* (about 8 times smaller against a 1 mm grain). The grain gets its own
      // eq.-12 torque with its own lever, its radius.
      kinematics.rolling_arm = lever_body.norm();
      kinematics.effective_mass = external.description.mass * bodies.mass[body] /
                                  (external.description.mass + bodies.mass[body]);
      const std::uint32_t sphere_id = spheres.id[sphere];
      const auto previous = std::lower_bound(
          external.contacts.begin(), external.contacts.end(), sphere_id,
          [](const auto& entry, std::uint32_t wanted) { return entry.first < wanted; });
      const ContactHistory history =
          previous != external.contacts.end() && previous->first == sphere_id ? previous->second
                                                                              : ContactHistory{};
      const ContactResult result = eepaContact(external.law, kinematics, history);
      touched.emplace_back(sphere_id, result.history);
      force_sum += result.force;
      torque_sum += lever_body.cross(result.force) + result.rolling_torque;
      if (bodies.integrated[body]) {
        bodies.force[body] -= result.force;
        bodies.torque[body] += lever_soil.cross(-result.force) -
                               result.rolling_torque * (radius_s / kinematics.rolling_arm);
      }
      if (deepest_overlap > settings.max_overlap_fraction * radius_s && !health.failed) {
        health.failed = true;
        health.order = 0;
        health.message = "the overlap between external body " +
                         std::to_string(&external - externals.data()) + " and " +
                         describeSphere(sphere) + " is " + millimetres(deepest_overlap) +
                         ", above soil.max_overlap_fraction (" +
                         std::to_string(settings.max_overlap_fraction) + ") of the radius";
      }
    }
    external.contacts = std::move(touched);
    external.last = ExternalBodyWrench{force_sum, torque_sum};
    external.sum.force += force_sum;
    external.sum.torque += torque_sum;
    ++external.steps_averaged;
  }
}

void SoilBed::Impl::computeForces() {
  const auto start = Clock::now();
  laws.visit([&](const auto& soil_call, const auto& wall_call) {
    pairAndWallForces(soil_call, wall_call);
  });
  externalBodyForces();
  forces_valid = true;
  timings.contact_forces += secondsSince(start);
}

// ---------------------------------------------------------------------------------------
// integration: velocity Verlet (kick - drift - force - kick); rigid clumps rotate with the
// angular momentum kicked by the torque and the orientation turned by the angular velocity
// that this momentum gives in the current orientation (a symplectic splitting).
// ---------------------------------------------------------------------------------------

void SoilBed::Impl::kickBody(std::uint32_t body, double half_step) {
  bodies.velocity[body] += (half_step / bodies.mass[body]) * bodies.force[body];
  if (bodies.shape[body] == ParticleShape::Sphere) {
    bodies.angular_velocity[body] +=
        (half_step / bodies.principal_inertia[body].x()) * bodies.torque[body];
  } else {
    const Eigen::Matrix3d& rotation = bodies.rotation[body];
    const Vec3& inertia = bodies.principal_inertia[body];
    const Vec3 momentum =
        rotation * inertia.cwiseProduct(rotation.transpose() * bodies.angular_velocity[body]) +
        half_step * bodies.torque[body];
    bodies.angular_velocity[body] =
        rotation * (rotation.transpose() * momentum).cwiseQuotient(inertia);
  }
}

void SoilBed::Impl::kick(double half_step) {
  const std::size_t moving_count = moving_bodies.size();
#pragma omp parallel for schedule(static) num_threads(forceThreads())
  for (std::size_t k = 0; k < moving_count; ++k) {
    kickBody(moving_bodies[k], half_step);
  }
}

// The first half kick and the drift in one pass (each body's kick, then its drift: the same
// operations as two passes). Moves bodies and their spheres; returns the largest squared
// displacement of a sphere since the last neighbour rebuild.
double SoilBed::Impl::kickAndDrift() {
  const std::size_t moving_count = moving_bodies.size();
  double max_displacement_squared = 0.0;
  const int thread_count = forceThreads();
  std::vector<HealthFailure> failures(thread_count);
#pragma omp parallel num_threads(thread_count) reduction(max : max_displacement_squared)
  {
    HealthFailure& failure = failures[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < moving_count; ++k) {
      const std::uint32_t body = moving_bodies[k];
      kickBody(body, 0.5 * dt);
      const Vec3 step_displacement = dt * bodies.velocity[body];
      bodies.position[body] += step_displacement;
      if (bodies.shape[body] == ParticleShape::Clump3) {
        const Eigen::Matrix3d& rotation = bodies.rotation[body];
        const Vec3& inertia = bodies.principal_inertia[body];
        const Vec3 momentum =
            rotation * inertia.cwiseProduct(rotation.transpose() * bodies.angular_velocity[body]);
        // Turn with the angular velocity of the half-turned body (second order; a first-order
        // turn with the start value drifts the energy of a spinning clump).
        const Quaternion half_turned =
            rotated(bodies.orientation[body], 0.5 * dt * bodies.angular_velocity[body]);
        const Eigen::Matrix3d half_rotation = half_turned.toRotationMatrix();
        const Vec3 half_spin =
            half_rotation * (half_rotation.transpose() * momentum).cwiseQuotient(inertia);
        bodies.orientation[body] = rotated(bodies.orientation[body], dt * half_spin);
        bodies.rotation[body] = bodies.orientation[body].toRotationMatrix();
        const Eigen::Matrix3d& turned = bodies.rotation[body];
        bodies.angular_velocity[body] =
            turned * (turned.transpose() * momentum).cwiseQuotient(inertia);
      }
      const double step_length =
          step_displacement.norm() +
          (bodies.shape[body] == ParticleShape::Clump3
               ? dt * bodies.angular_velocity[body].norm() * clump.bounding_radius
               : 0.0);
      const double half_radius = 0.5 * bodies.sphere_radius[body];
      if (!(step_length <= half_radius) && (!failure.failed || body < failure.order)) {
        failure.failed = true;
        failure.order = body;
        failure.message = std::isfinite(step_length)
                              ? "soil particle " + std::to_string(bodies.id[body]) + " moved " +
                                    millimetres(step_length) +
                                    " in one step, more than half its radius (" +
                                    millimetres(half_radius) + ")"
                              : "soil particle " + std::to_string(bodies.id[body]) +
                                    " has a position or velocity that is not a number";
      }
      updateSpheresOfBody(static_cast<std::uint32_t>(body));
      const std::uint32_t first = bodies.first_sphere[body];
      for (std::uint32_t sphere = first; sphere < first + bodies.sphere_count[body]; ++sphere) {
        max_displacement_squared =
            std::max(max_displacement_squared,
                     (spheres.position[sphere] - spheres.reference[sphere]).squaredNorm());
      }
    }
  }
  for (HealthFailure& failure : failures) {
    if (failure.failed && (!health.failed || failure.order < health.order)) {
      health = failure;
      health.order = 0; // motion failures come first
    }
  }
  return max_displacement_squared;
}

// I + m r^2 of a body rolling on a sphere of radius r about its contact point (Ai et al.
// 2011, eq. 17; for a clump the smallest principal moment stands in for I).
double SoilBed::Impl::rollingInertia(std::uint32_t body, double sphere_radius) const {
  return bodies.principal_inertia[body].minCoeff() +
         bodies.mass[body] * sphere_radius * sphere_radius;
}

double SoilBed::Impl::reducedRollingInertia(std::uint32_t body_i, double radius_i,
                                            std::uint32_t body_j, double radius_j) const {
  const double inertia_i = rollingInertia(body_i, radius_i);
  const double inertia_j = rollingInertia(body_j, radius_j);
  return inertia_i * inertia_j / (inertia_i + inertia_j);
}

std::string SoilBed::Impl::describeSphere(std::uint32_t sphere) const {
  const std::uint32_t body = spheres.body[sphere];
  std::string text = "soil particle " + std::to_string(bodies.id[body]);
  if (bodies.shape[body] == ParticleShape::Clump3) {
    text += " (clump sphere " + std::to_string(spheres.id[sphere] % 4) + ")";
  }
  return text;
}

void SoilBed::Impl::checkHealth() {
  if (!health.failed) {
    return;
  }
  std::ostringstream message;
  message << "soil bed stopped at step " << step_count << " (t = " << time
          << " s): " << health.message << ". Remedy: reduce the time step (now " << dt
          << " s; soil.time_step_s or soil.rayleigh_fraction), and check the initial state for "
             "overlapping particles or particles inside a wall.";
  health = HealthFailure{};
  throw SoilBedHealthError(message.str());
}

void SoilBed::Impl::step() {
  if (rebuild_needed) {
    rebuild();
  }
  if (forces_from_snapshot) {
    forces_valid = true; // the snapshot carried the forces of its last evaluation
    forces_from_snapshot = false;
  }
  if (!forces_valid) {
    computeForces();
    checkHealth();
  }
  const auto start = Clock::now();
  const double max_displacement_squared = kickAndDrift();
  timings.integration += secondsSince(start);
  checkHealth();

  bool external_moved = false;
  for (ExternalBody& external : externals) {
    if (!external.alive) {
      continue;
    }
    // A body placed at the step's end is already there. (When the forces were invalid, the
    // evaluation at the top of this step also saw it there, v dt ahead of the grains; that
    // happens only on a window's first step, where the twin's seed is 3 mm above the soil or,
    // on a window opened at the edge of the last, off by about 1e-7 m.)
    if (external.state_at_step_end) {
      external.state_at_step_end = false;
    } else {
      external.state.position += dt * external.state.velocity;
      external.state.orientation =
          rotated(external.state.orientation, dt * external.state.angular_velocity);
    }
    if (active_distance > 0.0) {
      const double moved =
          movedSince(external, external.reference_position, external.reference_orientation);
      external_moved = external_moved || moved > 0.5 * settings.verlet_skin;
    }
  }
  const double half_skin = 0.5 * settings.verlet_skin;
  if (rebuild_needed || external_moved || max_displacement_squared > half_skin * half_skin) {
    rebuild();
  }
  computeForces();
  const auto second_kick = Clock::now();
  kick(0.5 * dt);
  timings.integration += secondsSince(second_kick);
  ++step_count;
  time += dt;
  checkHealth();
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
