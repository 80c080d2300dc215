// The neighbour rebuild of SoilBed: the sphere arrays and roles, the Morton sort, the half
// Verlet list and the contact histories carried across it (docs/soil.md, "Neighbour search").

#include "soil/bed/soil_bed_helpers.h"
#include "soil/bed/soil_bed_impl.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace seedtwin::soil {

namespace {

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

} // namespace

// ---------------------------------------------------------------------------------------
// sphere arrays and roles
// ---------------------------------------------------------------------------------------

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
  active_spheres = 0;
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
    active_spheres += integrated ? static_cast<std::size_t>(bodies.sphere_count[body]) : 0;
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
  // A bed of single spheres (the sphere workload other DEM codes are compared on): the force
  // loop then skips the sphere-to-body map and the zero arms.
  spheres_are_bodies = spheres.size() == bodies.size();
  for (std::size_t body = 0; spheres_are_bodies && body < bodies.size(); ++body) {
    spheres_are_bodies =
        bodies.shape[body] == ParticleShape::Sphere && bodies.first_sphere[body] == body;
  }

  uniform_radius = spheres.size() > 0 ? spheres.radius[0] : 0.0;
  for (std::size_t sphere = 1; uniform_radius > 0.0 && sphere < spheres.size(); ++sphere) {
    uniform_radius = spheres.radius[sphere] == uniform_radius ? uniform_radius : 0.0;
  }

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
// block into an earlier one (soil_bed_impl.h). A block is long enough that most partners of its
// spheres lie in it (the spheres are sorted along a Morton curve), short enough that its sums
// stay in the cache, and there are enough blocks to share among threads.
void SoilBed::Impl::assignPairBlocks() {
  constexpr std::size_t kMinBlocks = 32;
  constexpr std::size_t kShortestBlock = 256; // spheres
  constexpr std::size_t kLongestBlock = 8192; // spheres (8192 x 48 bytes of sums, in L2)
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
      const std::uint32_t first_sphere = in_play_spheres[block_start[block]];
      for (std::uint32_t k = block_start[block]; k < block_start[block + 1]; ++k) {
        const std::uint32_t i = in_play_spheres[k];
        for (std::uint32_t pair = list.offsets[i]; pair < list.offsets[i + 1]; ++pair) {
          if (list.partners[pair] < first_sphere) {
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

} // namespace seedtwin::soil
