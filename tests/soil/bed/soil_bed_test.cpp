// Claims about the soil bed's mechanics, each against a closed-form result or a conservation
// law: free flight under gravity is exact; a sphere rests on the floor at the Hertz static
// overlap; a conservative system (e = 1, no plasticity, friction or adhesion) conserves energy
// within 0.5 % over 1e5 steps; a torque-free clump keeps its angular momentum; type-A rolling
// friction decelerates a sphere at the analytic rate (on the floor and spinning in a pocket of
// fixed particles) and type C brings it to rest without jitter; periodic boundaries carry
// particles and forces across; contact histories survive neighbour rebuilds; results are the
// same bit for bit run to run and for 1 and 2 threads.

#include "soil/bed/soil_bed.h"
#include "soil/bed/time_step.h"
#include "soil/contact/elastic_pair.h"
#include "test_seed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace seedtwin::soil {
namespace {

constexpr double kParticleRadius = 0.5e-3;

// The benchmark's non-cohesive material: E 5e6 Pa, nu 0.3, rho 2600 kg/m^3.
SoilBedSettings hertzSettings() {
  SoilBedSettings settings;
  settings.material.shear_modulus = 5e6 / (2.0 * 1.3);
  settings.material.poisson_ratio = 0.3;
  settings.material.density = 2600.0;
  return settings;
}

SoilBedOptions hertzOptions(double restitution, double friction, double rolling = 0.0) {
  SoilBedOptions options;
  options.model = SoilContactModel::HertzMindlin;
  options.hertz_mindlin.restitution = restitution;
  options.hertz_mindlin.sliding_friction = friction;
  options.hertz_mindlin.rolling_friction = rolling;
  return options;
}

BedDomain closedBox(double length, double width) {
  BedDomain domain;
  domain.length = length;
  domain.width = width;
  domain.periodic_x = false;
  domain.periodic_y = false;
  return domain;
}

double effectiveYoungs(const SoilBedSettings& settings) {
  const double youngs =
      youngsModulusFromShear(settings.material.shear_modulus, settings.material.poisson_ratio);
  return makeElasticPair(youngs, settings.material.poisson_ratio, youngs,
                         settings.material.poisson_ratio)
      .effective_youngs_modulus;
}

// Elastic energy of Hertz contacts: the integral of (4/3) E* sqrt(R*) delta^(3/2).
double hertzElasticEnergy(const SoilBed& bed) {
  const double modulus = effectiveYoungs(bed.settings());
  double energy = 0.0;
  for (const BedContact& contact : bed.contacts()) {
    energy +=
        8.0 / 15.0 * modulus * std::sqrt(contact.effective_radius) * std::pow(contact.overlap, 2.5);
  }
  return energy;
}

// A loose random gas of spheres and clumps on a lattice (no initial overlaps).
void addRandomGas(SoilBed& bed, std::uint64_t seed, int per_side_x, int per_side_y, int layers,
                  double speed, double base_height = 0.9e-3) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double spacing = 1.8e-3;
  for (int layer = 0; layer < layers; ++layer) {
    for (int iy = 0; iy < per_side_y; ++iy) {
      for (int ix = 0; ix < per_side_x; ++ix) {
        const Vec3 position((ix + 0.5) * spacing, (iy + 0.5) * spacing,
                            base_height + layer * spacing);
        const Vec3 velocity(speed * unit(random), speed * unit(random), speed * unit(random));
        if ((ix + iy + layer) % 2 == 0) {
          const Quaternion orientation =
              Quaternion(unit(random), unit(random), unit(random), unit(random)).normalized();
          bed.addClump(position, orientation, velocity);
        } else {
          bed.addSphere(position, velocity);
        }
      }
    }
  }
}

TEST(SoilBed, FreeFlightUnderGravityIsExact) {
  SoilBed bed(hertzSettings(), closedBox(0.02, 0.02), hertzOptions(0.5, 0.5));
  const Vec3 start(0.01, 0.01, 0.05);
  const Vec3 velocity(0.1, -0.05, 0.2);
  const std::uint32_t id = bed.addSphere(start, velocity);
  bed.steps(2000);
  const double t = bed.time();
  const Vec3 gravity = bed.domain().gravity;
  // Velocity Verlet integrates a constant force exactly (up to round-off).
  EXPECT_LT((bed.particle(id).position - (start + velocity * t + 0.5 * gravity * t * t)).norm(),
            1e-12);
  EXPECT_LT((bed.particle(id).velocity - (velocity + gravity * t)).norm(), 1e-12);
}

TEST(SoilBed, SphereRestsOnTheFloorAtTheHertzStaticOverlap) {
  const SoilBedSettings settings = hertzSettings();
  SoilBed bed(settings, closedBox(0.01, 0.01), hertzOptions(0.3, 0.5));
  const std::uint32_t id = bed.addSphere(Vec3(0.005, 0.005, kParticleRadius));
  bed.steps(40000);
  const double weight = bed.particleMass(id) * 9.81;
  // m g = (4/3) E* sqrt(R) delta^(3/2), R* = R for a wall.
  const double expected = std::pow(
      weight / (4.0 / 3.0 * effectiveYoungs(settings) * std::sqrt(kParticleRadius)), 2.0 / 3.0);
  const double overlap = kParticleRadius - bed.particle(id).position.z();
  EXPECT_NEAR(overlap, expected, 1e-3 * expected);
}

// Two spheres stacked on the floor and left to settle: the pair's contact force carries the top
// sphere's weight, when the bed records it, and recording it changes no bit of the state.
SoilBed settledStack(bool record_contact_forces) {
  SoilBedOptions options = hertzOptions(0.3, 0.5);
  options.record_contact_forces = record_contact_forces;
  SoilBed bed(hertzSettings(), closedBox(0.01, 0.01), options);
  bed.addSphere(Vec3(0.005, 0.005, kParticleRadius));
  bed.addSphere(Vec3(0.005, 0.005, 3.0 * kParticleRadius));
  bed.steps(40000);
  return bed;
}

TEST(SoilBed, RecordedPairForceCarriesTheWeightAboveAndChangesNoBit) {
  const SoilBed recorded = settledStack(true);
  const SoilBed unrecorded = settledStack(false);
  EXPECT_EQ(recorded.stateHash(), unrecorded.stateHash());
  const double top_weight = recorded.particleMass(recorded.particles().back().id) * 9.81;
  const auto pairContact = [](const SoilBed& bed) {
    for (const BedContact& contact : bed.contacts()) {
      if (contact.wall < 0) {
        return contact;
      }
    }
    ADD_FAILURE() << "the two spheres must touch";
    return BedContact{};
  };
  const BedContact pair = pairContact(recorded);
  EXPECT_NEAR(pair.normal_force, top_weight, 1e-3 * top_weight);
  // The force acts on sphere i: down if i is the lower sphere (sphere id = 4 x particle id).
  const bool i_is_lower = recorded.particle(pair.sphere_i / 4).position.z() < 2.0 * kParticleRadius;
  EXPECT_NEAR(pair.force.z(), i_is_lower ? -top_weight : top_weight, 1e-3 * top_weight);
  EXPECT_TRUE(std::isnan(pairContact(unrecorded).normal_force)) << "not recorded: no force";
  EXPECT_EQ(pairContact(unrecorded).overlap, pair.overlap);
}

// The largest relative drift of the total energy over 1e5 steps of a conservative system
// (e = 1, no friction, no rolling friction, Hertz: no plasticity, no adhesion): spheres and
// clumps in a periodic box over the floor, under gravity, stepped at `rayleigh_fraction`.
double worstEnergyDriftOverHundredThousandSteps(double rayleigh_fraction) {
  BedDomain domain;
  domain.length = 7.2e-3;
  domain.width = 7.2e-3;
  SoilBedSettings settings = hertzSettings();
  settings.rayleigh_fraction = rayleigh_fraction;
  SoilBed bed(settings, domain, hertzOptions(1.0, 0.0));
  addRandomGas(bed, testing::testSeed(5), 4, 4, 4, 0.3);
  const auto energy = [&] {
    return bed.kineticEnergy() + bed.gravitationalPotentialEnergy() + hertzElasticEnergy(bed);
  };
  bed.step();
  const double initial = energy();
  double worst = 0.0;
  long long contacts_seen = 0;
  for (int block = 0; block < 100; ++block) {
    bed.steps(1000);
    worst = std::max(worst, std::abs(energy() - initial) / initial);
    contacts_seen += static_cast<long long>(bed.contacts().size());
  }
  std::cout << "rayleigh fraction " << rayleigh_fraction << ": largest relative energy drift "
            << worst << "\n";
  EXPECT_GT(contacts_seen, 100) << "the particles must collide for the test to mean anything";
  return worst;
}

TEST(SoilBed, ConservativeSystemConservesEnergyOverHundredThousandSteps) {
  EXPECT_LT(worstEnergyDriftOverHundredThousandSteps(SoilBedSettings{}.rayleigh_fraction), 0.005);
}

// The strip bench steps at 0.3 of the Rayleigh time (configs/strip_width_bench.yaml): the
// integration must conserve energy there too. It is the largest of the steps tried that did
// on four random gases (seeds 5-8: 0.22-0.47 %); at 0.35 one of the four drifted 0.65 %, at
// 0.4 all four 0.52-2.1 % (docs/soil.md, "The strip bench's step").
TEST(SoilBed, ConservativeSystemConservesEnergyAtTheStripBenchsStep) {
  EXPECT_LT(worstEnergyDriftOverHundredThousandSteps(0.3), 0.005);
}

TEST(SoilBed, TorqueFreeClumpKeepsAngularMomentumAndEnergy) {
  BedDomain domain = closedBox(0.02, 0.02);
  domain.gravity = Vec3::Zero();
  SoilBed bed(hertzSettings(), domain, hertzOptions(0.5, 0.5));
  const std::uint32_t id = bed.addClump(
      Vec3(0.01, 0.01, 0.01), Quaternion(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized())));
  bed.setParticleVelocity(id, Vec3::Zero(), Vec3(40.0, 12.0, 200.0));
  const auto momentum = [&] { return bed.particle(id).angular_velocity; };
  bed.step();
  const double energy = bed.kineticEnergy();
  const Vec3 spin_start = momentum();
  const Quaternion orientation_start = bed.particle(id).orientation;
  bed.steps(20000);
  EXPECT_NEAR(bed.kineticEnergy(), energy, 1e-6 * energy);
  // The spin vector itself precesses (the clump is not a sphere): it must have changed.
  EXPECT_GT((momentum() - spin_start).norm(), 1.0);
  // For the symmetric clump (I_xx = I_yy) the spin about the symmetry axis is conserved
  // (Euler's equations: I_zz dw_z/dt = (I_xx - I_yy) w_x w_y = 0).
  const Vec3 axis_start = orientation_start * Vec3::UnitZ();
  const Vec3 axis_end = bed.particle(id).orientation * Vec3::UnitZ();
  EXPECT_NEAR(spin_start.dot(axis_start), momentum().dot(axis_end),
              1e-6 * std::abs(spin_start.dot(axis_start)));
}

// A sphere rolling on the flat floor with type-A rolling resistance: (m + I/R^2) a = M_r / R
// with M_r = mu_r R* m g and R* = R, so a = (5/7) mu_r g.
TEST(SoilBed, TypeARollingOnTheFloorDeceleratesAtFiveSeventhsMuRG) {
  SoilBedSettings settings;
  settings.soil_soil.surface_energy = 0.0; // no adhesion: F_n = m g exactly
  settings.soil_soil.rolling_friction = 0.2;
  settings.soil_soil.restitution = 0.3;
  settings.soil_soil.rolling_model = RollingResistanceModel::ConstantTorque;
  SoilBed bed(settings, closedBox(0.05, 0.01));
  const std::uint32_t id = bed.addSphere(Vec3(0.005, 0.005, kParticleRadius));
  bed.steps(20000); // settle on the floor
  const double speed = 0.1;
  bed.setParticleVelocity(id, Vec3(speed, 0, 0), Vec3(0, speed / kParticleRadius, 0));
  const double t0 = bed.time();
  bed.steps(1000);
  const double t1 = bed.time();
  const double v1 = bed.particle(id).velocity.x();
  bed.steps(4000);
  const double t2 = bed.time();
  const double v2 = bed.particle(id).velocity.x();
  (void)t0;
  const double deceleration = (v1 - v2) / (t2 - t1);
  const double expected = 5.0 / 7.0 * 0.2 * 9.81;
  EXPECT_GT(v2, 0.0) << "still rolling at the end of the window";
  EXPECT_NEAR(deceleration, expected, 0.02 * expected);
}

// A sphere spinning about a horizontal axis (y) in the pocket of four fixed touching spheres
// (centres (+-a, 0), (0, +-a), a = r sqrt 2; contact normals at 45 degrees), without sliding
// friction. Type A on the rolling part w_r = w - (w.n) n of each contact: the two contacts in
// the x-z plane give mu_r R* F_n each along -y, the two in the y-z plane mu_r R* F_n / sqrt 2
// each, so I dw/dt = -(2 + sqrt 2) mu_r R* F_n with F_n = m g / (4 cos 45 deg) and R* = r / 2.
struct Pocket {
  SoilBed bed;
  std::uint32_t top;
};

Pocket makePocket(RollingResistanceModel model) {
  SoilBedSettings settings;
  settings.soil_soil.surface_energy = 0.0;
  settings.soil_soil.sliding_friction = 0.0;
  settings.soil_soil.rolling_friction = 0.3;
  settings.soil_soil.restitution = 0.2;
  settings.soil_soil.rolling_model = model;
  settings.soil_soil.rolling_damping_ratio =
      model == RollingResistanceModel::ElasticPlasticSpring ? 0.5 : 0.0;
  Pocket pocket{SoilBed(settings, closedBox(0.01, 0.01)), 0};
  const double a = kParticleRadius * std::sqrt(2.0);
  const Vec3 centre(0.005, 0.005, 0.002);
  for (const Vec3& offset : {Vec3(a, 0, 0), Vec3(-a, 0, 0), Vec3(0, a, 0), Vec3(0, -a, 0)}) {
    pocket.bed.addSphere(centre + offset, Vec3::Zero(), true);
  }
  pocket.top = pocket.bed.addSphere(centre + Vec3(0, 0, a));
  pocket.bed.steps(30000); // settle into the pocket
  return pocket;
}

TEST(SoilBed, TypeASpinInAPocketOfFixedParticlesDeceleratesAtTheAnalyticRate) {
  Pocket pocket = makePocket(RollingResistanceModel::ConstantTorque);
  SoilBed& bed = pocket.bed;
  const double mass = bed.particleMass(pocket.top);
  const double inertia = 0.4 * mass * kParticleRadius * kParticleRadius;
  const double normal_force = mass * 9.81 / (4.0 * std::cos(std::numbers::pi / 4.0));
  const double expected =
      (2.0 + std::sqrt(2.0)) * 0.3 * (0.5 * kParticleRadius) * normal_force / inertia;
  bed.setParticleVelocity(pocket.top, Vec3::Zero(), Vec3(0, 200.0, 0));
  bed.steps(200);
  const double t1 = bed.time();
  const double w1 = bed.particle(pocket.top).angular_velocity.y();
  bed.steps(1000);
  const double t2 = bed.time();
  const double w2 = bed.particle(pocket.top).angular_velocity.y();
  ASSERT_GT(w2, 0.0);
  EXPECT_NEAR((w1 - w2) / (t2 - t1), expected, 0.01 * expected);
  // The sphere stays in its pocket: no net torque about x or z.
  EXPECT_LT(std::abs(bed.particle(pocket.top).angular_velocity.x()), 1e-6 * w2);
}

// Type A's torque keeps its full size as the spin goes to zero, so in velocity Verlet the
// half-step spin flips sign every step and the sphere keeps a spurious spin of the order of
// the torque's change per step, alpha dt; type C's spring-dashpot lets it come to rest.
TEST(SoilBed, TypeCComesToRestWithoutJitterWhereTypeAJitters) {
  const auto largestSpinAfterStop = [](RollingResistanceModel model) {
    Pocket pocket = makePocket(model);
    pocket.bed.setParticleVelocity(pocket.top, Vec3::Zero(), Vec3(0, 20.0, 0));
    pocket.bed.steps(30000); // long after the analytic stopping time (~2 ms)
    double largest = 0.0;
    for (int k = 0; k < 2000; ++k) {
      pocket.bed.step();
      largest = std::max(largest, pocket.bed.particle(pocket.top).angular_velocity.norm());
    }
    // alpha = (2 + sqrt 2) mu_r R* F_n / I, as in the test above.
    const double mass = pocket.bed.particleMass(pocket.top);
    const double alpha = (2.0 + std::sqrt(2.0)) * 0.3 * (0.5 * kParticleRadius) *
                         (mass * 9.81 / (4.0 * std::cos(std::numbers::pi / 4.0))) /
                         (0.4 * mass * kParticleRadius * kParticleRadius);
    return std::make_pair(largest, alpha * pocket.bed.timeStep());
  };
  const auto [type_c_spin, type_c_kick] =
      largestSpinAfterStop(RollingResistanceModel::ElasticPlasticSpring);
  const auto [type_a_spin, type_a_kick] =
      largestSpinAfterStop(RollingResistanceModel::ConstantTorque);
  EXPECT_LT(type_c_spin, 1e-6) << "type C must come to rest (rad/s)";
  EXPECT_LT(type_c_spin, 1e-4 * type_c_kick);
  EXPECT_GT(type_a_spin, 0.01 * type_a_kick) << "type A is expected to chatter";
  EXPECT_LT(type_a_spin, type_a_kick);
}

// Why the soil-soil pair is type C (soil/bed/soil_bed_settings.h): a sphere on a floor whose
// slope (tan = mu_r / 2) is below what its rolling resistance holds. The continuous type A
// holds it still (the torque is set-valued at zero spin); the discrete one flips with the
// spin every few steps and its mean spin is of the size of one step's kick, so the sphere
// creeps downhill at a speed proportional to the step. Type C holds it with its spring: after
// the load is taken up it does not move on.
double creepSpeedDownhill(RollingResistanceModel model, double rayleigh_fraction) {
  SoilBedSettings settings;
  settings.soil_soil.surface_energy = 0.0;
  settings.soil_soil.rolling_friction = 0.2;
  settings.soil_soil.restitution = 0.3;
  settings.soil_soil.rolling_model = model;
  settings.rayleigh_fraction = rayleigh_fraction;
  BedDomain domain = closedBox(0.05, 0.01);
  const double slope = std::atan(0.5 * settings.soil_soil.rolling_friction);
  domain.gravity = 9.81 * Vec3(std::sin(slope), 0.0, -std::cos(slope));
  SoilBed bed(settings, domain);
  const std::uint32_t id = bed.addSphere(Vec3(0.025, 0.005, kParticleRadius));
  const auto stepFor = [&](double seconds) {
    bed.steps(static_cast<long long>(std::llround(seconds / bed.timeStep())));
  };
  stepFor(0.25); // the contact's springs take up the load (type C moves 0.07 um doing so)
  const double start_x = bed.particle(id).position.x();
  const double start_time = bed.time();
  stepFor(0.2);
  return (bed.particle(id).position.x() - start_x) / (bed.time() - start_time);
}

TEST(SoilBed, TypeACreepsDownABelowLimitSlopeAtASpeedSetByTheStepWhereTypeCHolds) {
  const double type_a = creepSpeedDownhill(RollingResistanceModel::ConstantTorque, 0.2);
  const double type_a_half_step = creepSpeedDownhill(RollingResistanceModel::ConstantTorque, 0.1);
  const double type_c = creepSpeedDownhill(RollingResistanceModel::ElasticPlasticSpring, 0.2);
  std::printf("creep downhill: type A %.3g m/s (step 0.2 of Rayleigh), %.3g m/s (0.1); type C "
              "%.3g m/s\n",
              type_a, type_a_half_step, type_c);
  EXPECT_GT(type_a, 0.0);
  // First order in the step: halving it halves the creep.
  EXPECT_NEAR(type_a_half_step / type_a, 0.5, 0.1);
  // Type C only swings on its undamped rolling spring (hundredths of a micrometre either way
  // here: 0.2 s x 6e-8 m/s), 1 % of type A's creep in the same window.
  EXPECT_LT(std::abs(type_c), 0.02 * type_a);
}

TEST(SoilBed, PeriodicBoundaryCarriesParticlesAndForcesAcross) {
  BedDomain domain;
  domain.length = 0.006;
  domain.width = 0.006;
  domain.gravity = Vec3::Zero();
  SoilBed bed(hertzSettings(), domain, hertzOptions(1.0, 0.0));
  // Two spheres 0.95 mm apart through the x boundary (overlapping by 0.05 mm).
  const std::uint32_t left = bed.addSphere(Vec3(0.0002, 0.003, 0.003));
  const std::uint32_t right = bed.addSphere(Vec3(0.00525, 0.003, 0.003));
  bed.step();
  // They push each other apart through the boundary: left goes +x, right goes -x.
  EXPECT_GT(bed.particle(left).velocity.x(), 0.0);
  EXPECT_LT(bed.particle(right).velocity.x(), 0.0);
  EXPECT_NEAR(bed.particle(left).velocity.x(), -bed.particle(right).velocity.x(), 1e-15);
  // A free particle crossing the boundary comes back on the other side.
  const std::uint32_t runner = bed.addSphere(Vec3(0.003, 0.001, 0.001), Vec3(1.0, 0, 0));
  const double start = bed.time();
  bed.steps(2000);
  const double travelled = 1.0 * (bed.time() - start);
  const double expected_x = std::fmod(0.003 + travelled, domain.length);
  const double x = std::fmod(bed.particle(runner).position.x() + domain.length, domain.length);
  EXPECT_NEAR(x, expected_x, 1e-9);
}

// Runs the same frictional, cohesive EEPA system (spheres and clumps in a closed box) with a
// given skin, thread count and ordering; returns the state hash.
std::uint64_t runCohesiveBox(std::uint64_t seed, double skin, int threads, bool sort) {
  SoilBedSettings settings;
  settings.verlet_skin = skin;
  SoilBedOptions options;
  options.threads = threads;
  options.sort_along_curve = sort;
  options.min_work_per_thread = 16; // let the small bed use both threads
  SoilBed bed(settings, closedBox(9e-3, 9e-3), options);
  addRandomGas(bed, seed, 5, 5, 3, 0.2);
  bed.steps(3000);
  return bed.stateHash();
}

TEST(SoilBed, ContactHistorySurvivesNeighbourRebuilds) {
  // A small skin rebuilds the list many times more often than a large one; the contacts, their
  // history and therefore every bit of the state must not notice.
  const std::uint64_t seed = testing::testSeed(3);
  EXPECT_EQ(runCohesiveBox(seed, 0.05e-3, 1, false), runCohesiveBox(seed, 0.4e-3, 1, false));
}

TEST(SoilBed, SameRunGivesTheSameStateHashTwiceAndWithOneOrTwoThreads) {
  const std::uint64_t seed = testing::testSeed(4);
  const std::uint64_t once = runCohesiveBox(seed, 0.2e-3, 1, true);
  EXPECT_EQ(once, runCohesiveBox(seed, 0.2e-3, 1, true));
  EXPECT_EQ(once, runCohesiveBox(seed, 0.2e-3, 2, true));
  EXPECT_NE(once, runCohesiveBox(seed + 1, 0.2e-3, 1, true)) << "the hash must see the state";
}

// A periodic gas of 2 400 spheres (1 200 bodies, half of them clumps) far above the floor and
// without gravity: nothing outside acts on it. That is ten pair blocks of 256 spheres
// (soil_bed_impl.h), so many contacts join spheres of two blocks and hand j's reaction over
// through a spill slot.
SoilBed blockGas(std::uint64_t seed, int threads) {
  SoilBedOptions options = hertzOptions(0.5, 0.5);
  options.threads = threads;
  options.min_work_per_thread = 64; // both threads work on this bed
  BedDomain domain;
  constexpr int kPerSide = 20;
  domain.length = kPerSide * 1.8e-3; // the gas's lattice spacing
  domain.width = domain.length;
  domain.gravity = Vec3::Zero();
  SoilBed bed(hertzSettings(), domain, options);
  addRandomGas(bed, seed, kPerSide, kPerSide, 3, 0.3, 15e-3);
  return bed;
}

Vec3 totalMomentum(const SoilBed& bed) {
  Vec3 momentum = Vec3::Zero();
  for (const ParticleState& particle : bed.particles()) {
    momentum += bed.particleMass(particle.id) * particle.velocity;
  }
  return momentum;
}

double totalMomentumMagnitudes(const SoilBed& bed) {
  double sum = 0.0;
  for (const ParticleState& particle : bed.particles()) {
    sum += bed.particleMass(particle.id) * particle.velocity.norm();
  }
  return sum;
}

TEST(SoilBed, ContactsAcrossPairBlocksConserveMomentumAndKeepTheBitsForTwoThreads) {
  const std::uint64_t seed = testing::testSeed(5);
  SoilBed bed = blockGas(seed, 1);
  ASSERT_EQ(bed.sphereCount(), 2400u);
  const Vec3 start = totalMomentum(bed);
  const double scale = totalMomentumMagnitudes(bed);
  const double start_energy = bed.kineticEnergy();
  bed.steps(2000); // 25 ms: each body crosses some 4 lattice gaps, none reaches the floor
  EXPECT_LT(bed.kineticEnergy(), 0.9 * start_energy) << "the spheres must have collided (e = 0.5)";
  EXPECT_LT((totalMomentum(bed) - start).norm(), 1e-12 * scale)
      << "a pair's two reactions must cancel, also where they cross a block";
  SoilBed two_threads = blockGas(seed, 2);
  two_threads.steps(2000);
  EXPECT_EQ(bed.stateHash(), two_threads.stateHash());
}

} // namespace
} // namespace seedtwin::soil
