// The force loop of SoilBed: pair and wall contacts in pair blocks and batches, the per-body
// gather (docs/soil.md, "Forces and threads").

#include "soil/bed/soil_bed_helpers.h"
#include "soil/bed/soil_bed_impl.h"
#include "soil/contact/vector_clones.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

namespace seedtwin::soil {

namespace {

// Above this many spheres the pair loop prefetches its partners' data: the per-pair and
// per-sphere arrays of 100 000 spheres (some 30 MB) no longer fit the cache.
constexpr std::size_t kPrefetchAboveSpheres = 100000;
// Listed pairs per batch of the force loop: the batch's arrays stay in the L1/L2 cache.
constexpr std::size_t kBatchPairs = 512;

} // namespace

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
// kUniformRadius: every sphere of the bed has the radius uniform_radius (the soil of Table 1,
// single spheres and clumps of one sphere size, and the sphere workload): the loop then reads
// no radii; the same operations on the same values, so the same bits.
template <bool kUniformRadius>
SEEDTWIN_VECTOR_CLONES void SoilBed::Impl::listedSeparations(std::uint32_t first_pair,
                                                             std::uint32_t end_pair,
                                                             PairBatch& batch) const {
  const std::uint32_t* __restrict owners = list.owners.data();
  const std::uint32_t* __restrict partners = list.partners.data();
  const double* __restrict centres = spheres.position.data()->data();
  const double* __restrict radius = spheres.radius.data();
  const double common_radius = uniform_radius;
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
    const double contact_range =
        kUniformRadius ? common_radius + common_radius : radius[i] + radius[j];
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
  if (uniform_radius > 0.0) {
    listedSeparations<true>(first_pair, end_pair, batch);
  } else {
    listedSeparations<false>(first_pair, end_pair, batch);
  }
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
// In a bed of single spheres (kSpheresAreBodies) a sphere's body is in its own slot and its arm
// is zero: the loop then reads neither (two of the seven arrays it gathers per partner; 7 % of
// the sphere workload's step, docs/soil.md) and adds the arm as the constant +0.0, the same
// operations and so the same bits as the general loop. kUniformRadius: as in
// listedSeparations.
template <bool kSpheresAreBodies, bool kUniformRadius>
SEEDTWIN_VECTOR_CLONES void
SoilBed::Impl::pairKinematics(std::size_t count, std::uint32_t first_pair, PairBatch& batch) const {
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
  const double common_radius = uniform_radius;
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
    const std::uint32_t partner = partners[first_pair + listed_index[c]];
    const std::uint32_t body = kSpheresAreBodies ? partner : sphere_bodies[partner];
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
    const std::uint32_t bi = kSpheresAreBodies ? i : sphere_bodies[i];
    const std::uint32_t bj = kSpheresAreBodies ? j : sphere_bodies[j];
    body_i[c] = bi;
    body_j[c] = bj;
    const double radius_i = kUniformRadius ? common_radius : radii[i];
    const double radius_j = kUniformRadius ? common_radius : radii[j];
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
    const double li_x = (kSpheresAreBodies ? 0.0 : arms[3 * i]) + sphere_lever_i_x;
    const double li_y = (kSpheresAreBodies ? 0.0 : arms[3 * i + 1]) + sphere_lever_i_y;
    const double li_z = (kSpheresAreBodies ? 0.0 : arms[3 * i + 2]) + sphere_lever_i_z;
    const double lj_x = (kSpheresAreBodies ? 0.0 : arms[3 * j]) + sphere_lever_j_x;
    const double lj_y = (kSpheresAreBodies ? 0.0 : arms[3 * j + 1]) + sphere_lever_j_y;
    const double lj_z = (kSpheresAreBodies ? 0.0 : arms[3 * j + 2]) + sphere_lever_j_z;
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

// Stage 4b: what sphere j gets (into the block's sums for j, or, for a partner in an earlier
// block, at the pair's spill slot) and the sums over each listing sphere's pairs in list order
// (what sphere i gets), and the overlap health check by the smallest pair index.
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
    if (partners[c] >= block_first_sphere) {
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
    const bool uniform = uniform_radius > 0.0;
    if (spheres_are_bodies && uniform) {
      pairKinematics<true, true>(count, first_pair, batch);
    } else if (spheres_are_bodies) {
      pairKinematics<true, false>(count, first_pair, batch);
    } else if (uniform) {
      pairKinematics<false, true>(count, first_pair, batch);
    } else {
      pairKinematics<false, false>(count, first_pair, batch);
    }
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

// The first listed pair of a pair block, or the end of the list for block == block count.
// Only for a bed with at least one block (some sphere in play).
std::size_t SoilBed::Impl::firstPairOfBlock(std::size_t block) const {
  const std::size_t block_count = block_start.size() - 1;
  return block < block_count ? list.offsets[in_play_spheres[block_start[block]]]
                             : list.offsets[in_play_spheres.back() + 1];
}

// Each thread's first pair block (and, last, the block count): contiguous runs, so that a
// thread finds in its cache the partners its neighbouring blocks share, cut at the block
// boundaries nearest to the threads' shares of the listed pairs.
std::vector<std::size_t> SoilBed::Impl::threadFirstBlocks(int thread_count) {
  const std::size_t block_count = block_start.size() - 1;
  std::vector<std::size_t> first_block(thread_count + 1, block_count);
  if (thread_pair_share.size() != static_cast<std::size_t>(thread_count)) {
    thread_pair_share.assign(thread_count, 1.0 / thread_count);
  }
  if (block_count == 0) {
    return first_block;
  }
  const std::size_t first_pair = firstPairOfBlock(0);
  const double pairs = static_cast<double>(firstPairOfBlock(block_count) - first_pair);
  double share_before = 0.0;
  for (int thread = 0; thread < thread_count; ++thread) {
    const double share = static_cast<double>(first_pair) + pairs * share_before;
    share_before += thread_pair_share[thread];
    const std::size_t previous = thread == 0 ? 0 : first_block[thread - 1];
    std::size_t block = previous;
    while (block < block_count && static_cast<double>(firstPairOfBlock(block)) < share) {
      ++block;
    }
    if (block > previous && share - static_cast<double>(firstPairOfBlock(block - 1)) <
                                static_cast<double>(firstPairOfBlock(block)) - share) {
      --block;
    }
    first_block[thread] = thread == 0 ? 0 : block;
  }
  return first_block;
}

// The threads do not go through listed pairs at one rate: on the 2-core machine of 25 Dec 2026
// the thread holding the later blocks took 6-15 % longer per pair than the other, in either
// orientation of the list, though every block costs the same on one thread (the cause was not
// pinned down; docs/soil.md, "Partners behind the listing sphere"). So each thread's share of
// the pairs follows its measured rate in the last evaluation, halfway each time (a damped
// step: a block that changes thread may change its cost). Only the speed depends on it; the
// results do not.
void SoilBed::Impl::updateThreadShares(const std::vector<std::size_t>& first_block,
                                       const std::vector<double>& seconds) {
  const std::size_t thread_count = seconds.size();
  if (block_start.size() < 2) {
    return; // no sphere in play: no pair was computed (and firstPairOfBlock has no end)
  }
  std::vector<double> rate(thread_count, 0.0); // listed pairs per second
  double rate_sum = 0.0;
  for (std::size_t thread = 0; thread < thread_count; ++thread) {
    const double pairs = static_cast<double>(firstPairOfBlock(first_block[thread + 1]) -
                                             firstPairOfBlock(first_block[thread]));
    if (pairs == 0.0 || !(seconds[thread] > 0.0)) {
      return; // a thread without blocks, or too fast for the clock: keep the shares
    }
    rate[thread] = pairs / seconds[thread];
    rate_sum += rate[thread];
  }
  for (std::size_t thread = 0; thread < thread_count; ++thread) {
    thread_pair_share[thread] = 0.5 * thread_pair_share[thread] + 0.5 * rate[thread] / rate_sum;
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
  // (soil_bed_impl.h), so neither the thread count nor the blocks' split among the threads
  // changes a bit of the result.
  const std::vector<std::size_t> thread_first_block = threadFirstBlocks(thread_count);
  std::vector<double> thread_seconds(thread_count, 0.0);
#pragma omp parallel num_threads(thread_count)
  {
    const int thread = omp_get_thread_num();
    HealthFailure& failure = failures[thread];
    PairBatch& batch = pair_batches[thread];
    batch.reserve(kBatchPairs);
    const auto blocks_start = Clock::now();
    for (std::size_t block = thread_first_block[thread]; block < thread_first_block[thread + 1];
         ++block) {
      pairBlockForces(soil_call, block_start[block], block_start[block + 1], batch, failure);
    }
    thread_seconds[thread] = secondsSince(blocks_start);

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
  updateThreadShares(thread_first_block, thread_seconds);
  for (const HealthFailure& failure : failures) {
    if (failure.failed && (!health.failed || failure.order < health.order)) {
      health = failure;
    }
  }
}

// A sphere's force and torque about its own centre: its pair sums, its spill slots and its
// wall contacts, in that order.
inline SphereReaction SoilBed::Impl::sphereReaction(std::uint32_t sphere) const {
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
  return SphereReaction{sphere_force, sphere_torque};
}

// Per moving body: gravity plus its spheres' reactions in a fixed order, the torque about the
// body's centre of mass. Every sphere of a moving body is SphereRole::Moving (assignRoles gives
// a body's role to each of its spheres). Bodies not integrated keep the gravity-only force
// assignRoles gave them.
void SoilBed::Impl::gatherBodyForce(std::uint32_t body) {
  Vec3 force = bodies.mass[body] * domain.gravity;
  Vec3 torque = Vec3::Zero();
  if (spheres_are_bodies) {
    // The sphere in the body's own slot, at the centre of mass: no arm, no lever torque. The
    // same bits as the loop below with a zero arm (its lever torque is +-0.0, and the sum
    // starts at +0.0), without its work: 2.5-4 % of the sphere workload's step.
    const SphereReaction sphere = sphereReaction(body);
    force += sphere.force;
    torque += sphere.torque;
  } else {
    const std::uint32_t first = bodies.first_sphere[body];
    for (std::uint32_t k = first; k < first + bodies.sphere_count[body]; ++k) {
      const SphereReaction sphere = sphereReaction(k);
      force += sphere.force;
      torque += sphere.torque + spheres.arm[k].cross(sphere.force);
    }
  }
  bodies.force[body] = force;
  bodies.torque[body] = torque;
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

void SoilBed::Impl::computeForces() {
  const auto start = Clock::now();
  laws.visit([&](const auto& soil_call, const auto& wall_call) {
    pairAndWallForces(soil_call, wall_call);
  });
  externalBodyForces();
  forces_valid = true;
  timings.contact_forces += secondsSince(start);
}

} // namespace seedtwin::soil
