#pragma once
// The implementation of SoilBed (soil/bed/soil_bed.h). Internal to soil/bed/.

#include "soil/bed/bed_contact_law.h"
#include "soil/bed/bed_state.h"
#include "soil/bed/clump.h"
#include "soil/bed/neighbour_search.h"
#include "soil/bed/pair_histories.h"
#include "soil/bed/soil_bed.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace seedtwin::soil {

// A candidate contact between a sphere and a wall, listed at each neighbour rebuild.
struct WallContactSlot {
  std::uint32_t sphere = 0;
  int wall = 0;
};

// The result of a listed pair whose partner j is in a later pair block, which j collects in
// gatherBodyForce.
struct PairReaction {
  Vec3 force = Vec3::Zero();    // on the listing sphere i (j gets minus this), N
  Vec3 torque_j = Vec3::Zero(); // about the centre of sphere j, N m
};

// What one soil sphere gets from its contacts in a force evaluation.
struct SphereReaction {
  Vec3 force;  // N
  Vec3 torque; // about the sphere's centre, N m
};

// The soil spheres an external body can touch until its reach is listed again, each with the
// member spheres that can reach it. Listed from the cell grid with a margin of the Verlet
// skin, so that it holds while the soil spheres stay within half the skin of the grid's
// positions (until the next rebuild) and the body's members within half the skin of where
// they were when listed (`position`, `orientation`):
// the per-step force pass then looks at a few members of a few hundred spheres instead of
// querying the grid for every member sphere and sorting the result at every step.
struct ExternalReach {
  bool valid = false;           // cleared at every rebuild
  Vec3 position = Vec3::Zero(); // the body's pose when listed
  Quaternion orientation = Quaternion::Identity();
  std::vector<std::uint32_t> spheres;        // soil sphere slots, ascending by stable id
  std::vector<std::uint32_t> member_offsets; // members of spheres[k]: [offsets[k], offsets[k+1])
  std::vector<std::uint32_t> members;        // member sphere indices, ascending per sphere
};

struct ExternalBody {
  ExternalBodyDescription description;
  EepaLaw law;
  ExternalBodyState state;
  double bounding_radius = 0.0; // m, centre of mass to the farthest surface point
  // Histories of the soil particles it touched at the last step, by stable sphere id.
  std::vector<std::pair<std::uint32_t, ContactHistory>> contacts;
  ExternalBodyWrench last;
  ExternalBodyWrench sum;
  int steps_averaged = 0;
  // Pose when the active region was last computed (a rebuild is due when it moved by half
  // the skin).
  Vec3 reference_position = Vec3::Zero();
  Quaternion reference_orientation = Quaternion::Identity();
  // Set by setExternalBodyStateAtStepEnd: the state is the one at the end of the next step,
  // so that step does not move the body.
  bool state_at_step_end = false;
  bool alive = true;
  ExternalReach reach;
};

// The first failed health check of a step, by the smallest index, so the message does not
// depend on the thread count.
struct HealthFailure {
  bool failed = false;
  std::uint64_t order = 0; // smallest wins
  std::string message;
};

// One thread's scratch of the force loop for a run of consecutive in-play spheres: their listed
// pairs' separations (one entry per listed pair), then their touching pairs (one entry per
// touching pair, in pair order), as arrays so that the distance test, the contact kinematics
// and the batched Hertz-Mindlin law run as vector loops. Sized once and reused every step.
struct PairBatch {
  // per listed pair of the batch (index q), in pair order: the minimum-image separation
  // x_i - x_j (m), its square and the square of the contact range (m^2)
  std::vector<double> listed_x, listed_y, listed_z, listed_squared, listed_range_squared;
  // the listed pairs whose contact ended this step (neighbour-list indices); written for every
  // listed pair at the next free entry, like the per-touching-pair arrays below
  std::vector<std::uint32_t> ended_pairs;
  // per touching pair (index c), in pair order; written for every listed pair at the next
  // free entry, so sized for the batch's listed pairs
  std::vector<std::uint32_t> listed_index; // its index q among the batch's listed pairs
  std::vector<std::uint32_t> pair;         // index into the neighbour list
  std::vector<std::uint32_t> sphere_i, sphere_j;
  std::vector<std::uint32_t> body_i, body_j;
  // From the centre of sphere i (j) to the contact point in the middle of the overlap, m
  std::vector<double> lever_i_x, lever_i_y, lever_i_z;
  std::vector<double> lever_j_x, lever_j_y, lever_j_z;
  std::vector<double> rolling_x, rolling_y, rolling_z;    // rolling torque on i, N m
  std::vector<double> torque_i_x, torque_i_y, torque_i_z; // about the centre of i, N m
  std::vector<double> torque_j_x, torque_j_y, torque_j_z; // about the centre of j, N m
  std::vector<double> overlap_allowance; // m, max_overlap_fraction x the smaller radius
  HertzMindlinBatch law;                 // kinematics in, forces and springs out
  // The pair block being computed: its first sphere (a partner before it lies in an earlier
  // block, so its reaction goes to its spill slot) and, per sphere j of the block, at
  // j - block_first_sphere, the sums of the reactions of the block's own pairs where j is the
  // partner: the force on i (j gets minus it), N, and the torque about j's centre, N m. A
  // block's worth stays in the thread's cache, where whole-bed arrays went through memory at
  // every step.
  std::uint32_t block_first_sphere = 0;
  std::vector<Vec3> partner_force;
  std::vector<Vec3> partner_torque;

  std::size_t capacity() const { return pair.size(); }
  void reserve(std::size_t pairs);
};

class SoilBed::Impl {
public:
  Impl(const SoilBedSettings& settings, const BedDomain& domain, const SoilBedOptions& options);

  std::uint32_t addBody(std::uint32_t id, ParticleShape shape, const Vec3& position,
                        const Quaternion& orientation, const Vec3& velocity,
                        const Vec3& angular_velocity, double radius, bool fixed);
  void step();
  void rebuild();
  void computeForces();
  std::vector<KeyedHistory> listedPairHistories() const; // touching listed pairs, sorted
  std::vector<KeyedHistory> listedWallHistories() const;
  std::vector<KeyedHistory> carriedPairHistories() const; // listed and dormant, sorted
  std::vector<KeyedHistory> carriedWallHistories() const;
  std::uint32_t bodySlot(std::uint32_t id) const;
  void updateSpheresOfBody(std::uint32_t body);
  void rebuildSphereArrays();
  void assignRoles();
  // Threads for a loop over `work` items (SoilBedOptions::min_work_per_thread).
  int threadsFor(std::size_t work) const {
    const std::size_t per_thread = std::max<std::size_t>(1, options.min_work_per_thread);
    return static_cast<int>(
        std::clamp<std::size_t>(work / per_thread, 1, static_cast<std::size_t>(options.threads)));
  }
  // Threads of a force evaluation, and of the integration steps around it: the integration
  // splits the moving bodies statically over the same threads as the force loop's gather
  // (gatherBodyForce), so each body is kicked by the thread whose core just wrote its force.
  // Splitting by the bodies' own count instead left a 10 000-grain bed (about 5 000 bodies,
  // below min_work_per_thread per thread) integrating on one thread that read the other
  // core's half of the forces: slower on 2 threads than on 1 (docs/soil.md).
  int forceThreads() const { return threadsFor(in_play_spheres.size()); }
  void requireRebuild() {
    rebuild_needed = true;
    forces_valid = false;
  }

  template <class SoilCall, class WallCall>
  void pairAndWallForces(const SoilCall& soil_call, const WallCall& wall_call);
  // The stages of pairAndWallForces for the pairs [first_pair, end_pair) of the neighbour list
  // (those of a run of in-play spheres) and the `count` of them that touch, collected in
  // `batch`.
  std::size_t collectTouchingPairs(std::uint32_t first_pair, std::uint32_t end_pair,
                                   PairBatch& batch);
  template <bool kUniformRadius>
  void listedSeparations(std::uint32_t first_pair, std::uint32_t end_pair, PairBatch& batch) const;
  // kSpheresAreBodies: every body is one sphere, in the same slot, with no arm.
  // kUniformRadius: every sphere has the radius uniform_radius.
  template <bool kSpheresAreBodies, bool kUniformRadius>
  void pairKinematics(std::size_t count, std::uint32_t first_pair, PairBatch& batch) const;
  template <class SoilCall>
  void pairLaw(const SoilCall& soil_call, std::size_t count, PairBatch& batch);
  void storePairResults(std::size_t first, std::size_t last, std::size_t count, PairBatch& batch,
                        HealthFailure& failure);
  void assignPairBlocks();
  template <class SoilCall>
  void pairBlockForces(const SoilCall& soil_call, std::size_t begin, std::size_t end,
                       PairBatch& batch, HealthFailure& failure);
  template <class WallCall>
  void wallForces(const WallCall& wall_call, std::size_t slot, ContactKinematics& kinematics,
                  HealthFailure& failure);
  // Called in pairAndWallForces' parallel region, after every pair and wall result is stored.
  void gatherBodyForce(std::uint32_t body);
  std::size_t firstPairOfBlock(std::size_t block) const; // the pair count for the block count
  std::vector<std::size_t> threadFirstBlocks(int thread_count);
  void updateThreadShares(const std::vector<std::size_t>& first_block,
                          const std::vector<double>& seconds);
  SphereReaction sphereReaction(std::uint32_t sphere) const;
  void externalBodyForces();
  void listExternalReach(ExternalBody& external, const std::vector<Vec3>& member_centres,
                         const std::vector<Vec3>& wrapped_centres);
  static double movedSince(const ExternalBody& external, const Vec3& position,
                           const Quaternion& orientation);
  static bool reachHolds(const ExternalBody& external, double half_skin);
  void kickBody(std::uint32_t body, double half_step);
  void kick(double half_step);
  double kickAndDrift();
  void checkHealth();
  std::string describeSphere(std::uint32_t sphere) const;
  double rollingInertia(std::uint32_t body, double sphere_radius) const;
  double reducedRollingInertia(std::uint32_t body_i, double radius_i, std::uint32_t body_j,
                               double radius_j) const;

  SoilBedSettings settings;
  BedDomain domain;
  SoilBedOptions options;
  SoilLaws laws;
  ClumpShape clump;
  double radius = 0.0;     // settings' sphere radius, m
  double max_radius = 0.0; // largest sphere radius in the bed, m
  double dt = 0.0;
  double soil_youngs = 0.0;
  bool needs_rolling_inertia = false; // only the type-C rolling dashpot reads I_r
  // Every body is a single sphere in the sphere slot of its own index, arm zero (set at each
  // neighbour rebuild; the force loop's fast path for such beds).
  bool spheres_are_bodies = false;
  // The radius of every sphere of the bed when they all have one (the soil of Table 1 and the
  // sphere workload), else 0 (set at each neighbour rebuild; the force loop's fast path).
  double uniform_radius = 0.0;
  PeriodicImage image;
  std::vector<Wall> walls;
  std::size_t domain_walls = 0;

  BodyArrays bodies;
  SphereArrays spheres;
  std::vector<std::uint32_t> slot_of_id; // body slot by body id (UINT32_MAX if removed)
  std::uint32_t next_id = 0;

  // neighbour list and per-pair data
  CellGrid grid;
  HalfNeighbourList list;
  PairHistories pair_history;
  std::vector<std::uint8_t> pair_touching;
  // The force on the listing sphere i of each touching listed pair, N (for contacts(); written
  // in pair order, read by nothing in the step); empty unless options.record_contact_forces.
  std::vector<Vec3> pair_force;
  // Pair blocks: the in-play spheres in fixed runs, in-play indices
  // [block_start[b], block_start[b + 1]). Their length depends on the bed alone, never on the
  // thread count; a thread takes whole blocks. A pair whose partner j lies in the listing
  // sphere's own block adds its reaction to j's block sums (PairBatch::partner_force,
  // partner_torque) as it is computed, in pair order, and at the block's end they are merged
  // into j's listed sums; a pair whose partner lies in an earlier block (partners are < i)
  // stores it at j's spill slot, which gatherBodyForce reads. Either way every sum has an order
  // fixed by the blocks, so the thread count never changes a bit.
  std::vector<std::uint32_t> block_start;
  // Each thread's share of the listed pairs in the force loop (sums to 1), from the threads'
  // measured rates (updateThreadShares); it moves where the threads' blocks are cut, no result.
  std::vector<double> thread_pair_share;
  // Per listed pair: its place in spill_reaction, or kNoSpill when the partner is in the
  // listing sphere's block. The spill slots of a sphere are contiguous, ascending pair order:
  // spill_offsets is their CSR form by partner sphere.
  static constexpr std::uint32_t kNoSpill = 0xffffffffu;
  std::vector<std::uint32_t> spill_slot;
  std::vector<std::uint32_t> spill_offsets;
  std::vector<PairReaction> spill_reaction; // zero while the pair does not touch
  // Per sphere: the sums of force and torque (about its centre) over the pairs it lists, in
  // list order, minus (for the torque: plus) its block sums as the partner j: the first part
  // of gatherBodyForce's fixed order, written by the pair loop.
  std::vector<Vec3> listed_force;
  std::vector<Vec3> listed_torque;
  std::vector<PairBatch> pair_batches;     // one per thread
  std::vector<KeyedHistory> dormant_pairs; // touching pairs left out of the list (frozen)

  std::vector<WallContactSlot> wall_slots; // sorted by sphere
  std::vector<std::uint32_t> wall_offsets; // CSR by sphere
  std::vector<ContactHistory> wall_history;
  std::vector<std::uint8_t> wall_touching;
  std::vector<Vec3> wall_force;
  std::vector<Vec3> wall_torque;
  std::vector<KeyedHistory> dormant_walls; // key = sphere id << 8 | wall

  std::vector<ExternalBody> externals;
  double active_distance = 0.0; // m, <= 0: the whole bed is integrated
  std::size_t active_bodies = 0;
  std::size_t active_spheres = 0; // the spheres of the integrated bodies
  // Set by assignRoles, ascending slots: the per-step loops run over these only, so a mostly
  // frozen bed (active region) costs in proportion to the soil in play.
  std::vector<std::uint32_t> moving_bodies;   // integrated bodies
  std::vector<std::uint32_t> in_play_spheres; // Moving and Boundary spheres

  bool rebuild_needed = true;
  bool forces_valid = false;
  bool forces_from_snapshot = false; // set by fromSnapshot; cleared by the first step
  long long step_count = 0;
  double time = 0.0;
  BedTimings timings;
  HealthFailure health;
};

} // namespace seedtwin::soil
