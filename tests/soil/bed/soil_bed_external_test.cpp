// Claims about the bed's interfaces to the twin (soil/bed/soil_bed.h): an external rigid body
// pressed into a soil particle feels the EEPA virgin-loading force (4/3) E* sqrt(R*) delta^1.5
// along the normal, and the torque of that force about its centre of mass; the soil gets the
// equal and opposite impulse; a body touching one soil particle through several overlapping
// member spheres gets one contact, not double stiffness; the active region integrates only the
// particles near a body and leaves the rest untouched bit for bit; the health checks stop a
// run with a message naming the particle, step, cause and remedy; a moving clump whose far
// sphere reaches beyond the boundary shell of its near sphere still meets the soil there
// (it cannot pass through a held particle); the active region gives the same state with 1 and
// 2 threads; a body stepped by an outside integrator and placed at the end of each step
// rebounds elastically from an elastic contact (a body a step ahead of the soil is damped).

#include "soil/bed/clump.h"
#include "soil/bed/soil_bed.h"
#include "soil/contact/elastic_pair.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace seedtwin::soil {
namespace {

constexpr double kSoilRadius = 0.5e-3;

BedDomain weightlessBox() {
  BedDomain domain;
  domain.length = 0.02;
  domain.width = 0.02;
  domain.periodic_x = false;
  domain.periodic_y = false;
  domain.gravity = Vec3::Zero();
  return domain;
}

// A seed-like body: Table 9 SN42-soil contact without adhesion (so the force is Hertz-like on
// the virgin branch), shear modulus 1.04 MPa (Boac et al. 2010, notes section 5).
ExternalBodyDescription seedBody(std::vector<ExternalSphere> spheres) {
  ExternalBodyDescription body;
  body.spheres = std::move(spheres);
  body.mass = 0.2e-3;
  body.shear_modulus = 1.04e6;
  body.poisson_ratio = 0.3;
  body.contact.restitution = 0.75;
  body.contact.sliding_friction = 0.254;
  body.contact.rolling_friction = 0.011;
  body.contact.surface_energy = 0.0;
  return body;
}

double effectiveYoungs(const SoilBedSettings& settings, const ExternalBodyDescription& body) {
  return makeElasticPair(youngsModulusFromShear(body.shear_modulus, body.poisson_ratio),
                         body.poisson_ratio,
                         youngsModulusFromShear(settings.material.shear_modulus,
                                                settings.material.poisson_ratio),
                         settings.material.poisson_ratio)
      .effective_youngs_modulus;
}

TEST(SoilBedExternal, BodyPressedIntoAParticleFeelsTheVirginLoadingForceAndItsTorque) {
  const SoilBedSettings settings;
  SoilBed bed(settings, weightlessBox());
  const Vec3 soil(0.01, 0.01, 0.01);
  bed.addSphere(soil, Vec3::Zero(), true);
  // One member sphere of radius 3 mm whose centre is off the body's centre of mass.
  const double member_radius = 3e-3;
  const Vec3 member_offset(1e-3, 0.5e-3, 0.0);
  const ExternalBodyDescription body = seedBody({{member_offset, member_radius}});
  const double overlap = 20e-6;
  const Vec3 direction = Vec3(0.3, -0.2, 1.0).normalized(); // from the soil sphere to the member
  ExternalBodyState state;
  state.position = soil + direction * (kSoilRadius + member_radius - overlap) - member_offset;
  const ExternalBodyId id = bed.addExternalBody(body, state);
  bed.step();
  const ExternalBodyReport report = bed.externalBodyReport(id);
  const double effective_radius = kSoilRadius * member_radius / (kSoilRadius + member_radius);
  const double expected = 4.0 / 3.0 * effectiveYoungs(settings, body) *
                          std::sqrt(effective_radius) * std::pow(overlap, 1.5);
  EXPECT_EQ(report.contacts, 1);
  EXPECT_NEAR(report.last.force.norm(), expected, 1e-9 * expected);
  EXPECT_NEAR(report.last.force.normalized().dot(direction), 1.0, 1e-12);
  // Torque about the centre of mass of a force at the contact point.
  const Vec3 contact_point = soil + direction * (kSoilRadius - 0.5 * overlap);
  const Vec3 torque = (contact_point - state.position).cross(report.last.force);
  EXPECT_LT((report.last.torque - torque).norm(), 1e-9 * torque.norm());
}

TEST(SoilBedExternal, SoilGetsTheEqualAndOppositeImpulse) {
  const SoilBedSettings settings;
  SoilBed bed(settings, weightlessBox());
  const Vec3 soil(0.01, 0.01, 0.01);
  const std::uint32_t grain = bed.addSphere(soil);
  const double member_radius = 3e-3;
  const double overlap = 10e-6;
  ExternalBodyState state;
  state.position = soil + Vec3(0, 0, kSoilRadius + member_radius - overlap);
  const ExternalBodyDescription body = seedBody({{Vec3::Zero(), member_radius}});
  const ExternalBodyId id = bed.addExternalBody(body, state);
  // The force before the first step: the virgin-loading force of both bodies at rest.
  const double first_force =
      4.0 / 3.0 * effectiveYoungs(settings, body) *
      std::sqrt(kSoilRadius * member_radius / (kSoilRadius + member_radius)) *
      std::pow(overlap, 1.5);
  double impulse_on_body = 0.5 * first_force * bed.timeStep();
  double last_force = 0.0;
  for (int k = 0; k < 50; ++k) {
    bed.step();
    last_force = bed.externalBodyReport(id).last.force.z();
    impulse_on_body += last_force * bed.timeStep();
  }
  // Velocity Verlet gives the particle the trapezoidal sum of the reaction forces.
  impulse_on_body -= 0.5 * last_force * bed.timeStep();
  const Vec3 momentum = bed.particleMass(grain) * bed.particle(grain).velocity;
  EXPECT_GT(impulse_on_body, 0.0) << "the soil pushes the body lying on it upwards";
  EXPECT_NEAR(momentum.z(), -impulse_on_body, 1e-9 * impulse_on_body);
  EXPECT_LT(std::abs(momentum.x()) + std::abs(momentum.y()), 1e-12 * impulse_on_body);
}

TEST(SoilBedExternal, OverlappingMemberSpheresMakeOneContactNotDoubleStiffness) {
  const Vec3 soil(0.01, 0.01, 0.01);
  const double member_radius = 3e-3;
  const auto forceWith = [&](const std::vector<ExternalSphere>& members) {
    SoilBed bed(SoilBedSettings{}, weightlessBox());
    bed.addSphere(soil, Vec3::Zero(), true);
    ExternalBodyState state;
    state.position = soil + Vec3(0, 0, kSoilRadius + member_radius - 20e-6);
    const ExternalBodyId id = bed.addExternalBody(seedBody(members), state);
    bed.step();
    return bed.externalBodyReport(id);
  };
  const ExternalBodyReport single = forceWith({{Vec3::Zero(), member_radius}});
  // A second member sphere, shifted sideways by 0.2 mm, also overlaps the soil particle but
  // less deeply; the body's surface is the union of its spheres, so the deepest one decides.
  const ExternalBodyReport pair =
      forceWith({{Vec3::Zero(), member_radius}, {Vec3(0.2e-3, 0, 0), member_radius}});
  EXPECT_EQ(pair.contacts, 1);
  EXPECT_EQ(single.last.force, pair.last.force);
  const ExternalBodyReport twin_members =
      forceWith({{Vec3::Zero(), member_radius}, {Vec3::Zero(), member_radius}});
  EXPECT_EQ(single.last.force, twin_members.last.force);
}

TEST(SoilBedExternal, AStateSetAtStepEndIsWhereTheStepLeavesTheBody) {
  SoilBed bed(SoilBedSettings{}, weightlessBox());
  bed.addSphere(Vec3(0.01, 0.01, 0.002), Vec3::Zero(), true); // far below the body
  ExternalBodyState state;
  state.position = Vec3(0.01, 0.01, 0.01);
  state.velocity = Vec3(0.3, -0.1, -0.5);
  state.angular_velocity = Vec3(20.0, 0.0, 5.0);
  const ExternalBodyId id = bed.addExternalBody(seedBody({{Vec3::Zero(), 1e-3}}), state);
  const double dt = bed.timeStep();
  // The state at the start of the step: the step moves the body on with its velocity.
  bed.setExternalBodyState(id, state);
  bed.step();
  const Vec3 moved_on = state.position + dt * state.velocity;
  EXPECT_EQ(bed.externalBodyState(id).position, moved_on);
  // The state at the end of the step: the step leaves it there, pose and velocity...
  bed.setExternalBodyStateAtStepEnd(id, state);
  bed.step();
  EXPECT_EQ(bed.externalBodyState(id).position, state.position);
  EXPECT_EQ(bed.externalBodyState(id).orientation.coeffs(), state.orientation.coeffs());
  EXPECT_EQ(bed.externalBodyState(id).velocity, state.velocity);
  // ...for that one step; the next moves it on again.
  bed.step();
  EXPECT_EQ(bed.externalBodyState(id).position, moved_on);
}

// Restitution of a grain-sized body, stepped from outside as the twin steps a Bullet seed
// (symplectic Euler with the force of the bed's last step, then the new state handed to the
// bed), in a head-on impact on a fixed soil particle with an elastic, frictionless contact:
// e = 1, lambda = 0, no adhesion, so the law itself dissipates nothing. Placed at the end of
// each step, the body rebounds with its impact speed; handed over as the state at the start
// of the step, the force is read a step ahead and a dashpot k dt damps it (e of about 0.9 at
// this contact's omega dt ~ 0.08).
double restitutionDrivenFromOutside(bool at_step_end) {
  SoilBed bed(SoilBedSettings{}, weightlessBox());
  const Vec3 soil(0.01, 0.01, 0.01);
  const std::uint32_t grain = bed.addSphere(soil, Vec3::Zero(), true);
  ExternalBodyDescription body = seedBody({{Vec3::Zero(), kSoilRadius}});
  body.mass = bed.particleMass(grain);
  body.contact.restitution = 1.0;
  body.contact.plasticity_ratio = 0.0;
  body.contact.surface_energy = 0.0;
  body.contact.sliding_friction = 0.0;
  body.contact.rolling_friction = 0.0;
  const double impact_speed = 0.5; // m/s
  ExternalBodyState state;
  state.position = soil + Vec3(0, 0, 2.0 * kSoilRadius + 5e-6);
  state.velocity = Vec3(0, 0, -impact_speed);
  const ExternalBodyId id = bed.addExternalBody(body, state);
  const double dt = bed.timeStep();
  bool touched = false;
  for (int step = 0; step < 200000; ++step) {
    const Vec3 force = bed.externalBodyReport(id).last.force;
    state.velocity += dt / body.mass * force;
    state.position += dt * state.velocity;
    if (at_step_end) {
      bed.setExternalBodyStateAtStepEnd(id, state);
    } else {
      bed.setExternalBodyState(id, state);
    }
    bed.step();
    const int contacts = bed.externalBodyReport(id).contacts;
    touched = touched || contacts > 0;
    if (touched && contacts == 0 && state.velocity.z() > 0.0) {
      return state.velocity.z() / impact_speed;
    }
  }
  ADD_FAILURE() << "the body never left the soil particle";
  return 0.0;
}

TEST(SoilBedExternal, BodySteppedFromOutsideReboundsElasticallyWhenPlacedAtStepEnd) {
  // Measured 1.000001: symplectic Euler's error at entry and exit of the contact.
  EXPECT_NEAR(restitutionDrivenFromOutside(true), 1.0, 1e-4);
  // The coupling the twin used before 21 Dec 2026: a step ahead, a dashpot of k dt (0.890).
  EXPECT_LT(restitutionDrivenFromOutside(false), 0.95);
}

TEST(SoilBedExternal, ActiveRegionIntegratesOnlyParticlesNearTheBody) {
  BedDomain domain = weightlessBox();
  SoilBed bed(SoilBedSettings{}, domain);
  // A loose 10 x 10 layer of spheres, every one moving slowly.
  for (int iy = 0; iy < 10; ++iy) {
    for (int ix = 0; ix < 10; ++ix) {
      bed.addSphere(Vec3(1e-3 + ix * 1.8e-3, 1e-3 + iy * 1.8e-3, 1e-3),
                    Vec3(0.01 * ((ix % 3) + 1), -0.01 * ((iy % 3) + 1), 0.0));
    }
  }
  const std::vector<ParticleState> before = bed.particles();
  ExternalBodyState state;
  state.position = Vec3(1e-3, 1e-3, 5e-3); // above the corner particle
  bed.addExternalBody(seedBody({{Vec3::Zero(), 3e-3}}), state);
  bed.setActiveRegion(2e-3);
  bed.steps(100);
  EXPECT_GT(bed.activeParticleCount(), 0u);
  EXPECT_LT(bed.activeParticleCount(), 10u);
  int moved = 0;
  for (const ParticleState& particle : bed.particles()) {
    const ParticleState& start = before[particle.id];
    const double gap = (particle.position - state.position).norm() - 3e-3;
    if (gap > 2e-3 + 2.0 * (2 * kSoilRadius + bed.settings().verlet_skin)) {
      EXPECT_EQ(particle.position, start.position) << "particle " << particle.id;
      EXPECT_EQ(particle.velocity, Vec3::Zero()) << "a particle outside is held still";
    }
    moved += particle.position != start.position ? 1 : 0;
  }
  EXPECT_EQ(static_cast<std::size_t>(moved), bed.activeParticleCount());
  bed.setActiveRegion(0.0);
  bed.step();
  EXPECT_EQ(bed.activeParticleCount(), 100u);
}

// integratedSpheres() (the twin's ParaView snapshots) lists exactly the bodies the bed
// integrated, each sphere at its centre with its rigid-body velocity v + omega x arm.
TEST(SoilBedExternal, IntegratedSpheresAreTheMovingOnesWithRigidBodyVelocities) {
  SoilBed bed(SoilBedSettings{}, weightlessBox());
  for (int ix = 0; ix < 8; ++ix)
    bed.addSphere(Vec3(1e-3 + ix * 1.8e-3, 1e-3, 1e-3), Vec3(0.01, 0.0, 0.0));
  const Quaternion turned(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  const std::uint32_t clump_id = bed.addClump(Vec3(2e-3, 1e-3, 3e-3), turned);
  bed.setParticleVelocity(clump_id, Vec3(0.0, 0.02, 0.0), Vec3(0.0, 0.0, 40.0));
  ExternalBodyState state;
  state.position = Vec3(1e-3, 1e-3, 6e-3);
  bed.addExternalBody(seedBody({{Vec3::Zero(), 2e-3}}), state);
  // The first sphere's surface is 3 mm from the body's, the second's 3.3 mm.
  bed.setActiveRegion(3.2e-3);
  bed.step();
  const std::vector<IntegratedSphere> spheres = bed.integratedSpheres();
  std::size_t clump_spheres = 0;
  std::vector<std::uint32_t> bodies;
  for (const IntegratedSphere& sphere : spheres) {
    if (bodies.empty() || bodies.back() != sphere.particle_id)
      bodies.push_back(sphere.particle_id);
    const ParticleState particle = bed.particle(sphere.particle_id);
    EXPECT_FALSE(particle.fixed);
    const Vec3 arm = sphere.position - particle.position;
    EXPECT_LT(arm.norm(), kSoilRadius) << "a member sphere lies within a radius of the centre";
    EXPECT_NEAR((sphere.velocity - particle.velocity - particle.angular_velocity.cross(arm)).norm(),
                0.0, 1e-12);
    EXPECT_DOUBLE_EQ(sphere.radius, kSoilRadius);
    clump_spheres += sphere.particle_id == clump_id ? 1 : 0;
  }
  EXPECT_EQ(bodies.size(), bed.activeParticleCount());
  EXPECT_EQ(bed.activeParticleCount(), 2u) << "the first sphere and the clump; the rest is held";
  EXPECT_EQ(clump_spheres, 3u) << "the clump under the body is integrated, all three spheres";
  EXPECT_EQ(spheres.size(), bed.activeSphereCount());
  EXPECT_EQ(bed.activeSphereCount(), 4u) << "the first sphere and the clump's three";
}

// A clump at the edge of the active region (its near sphere inside, its far sphere a member
// span further out) runs into a free soil sphere two neighbour ranges from the near sphere.
// That sphere must be in play (held as boundary) so the two touch whenever they overlap; found as a
// 0.2 mm overlap in the twin with an 8 mm tray patch, where the shell ignored the span.
TEST(SoilBedExternal, ClumpAtTheEdgeOfTheActiveRegionTouchesTheSoilBeyondIt) {
  SoilBedOptions options;
  options.record_contact_forces = true; // the test reads the pair's normal force
  SoilBed bed(SoilBedSettings{}, weightlessBox(), options);
  const ClumpShape clump = makeThreeSphereClump(kSoilRadius);
  // Identity orientation: the members lie in the x y plane; near = smallest x, far = largest.
  int near = 0;
  int far = 0;
  for (int member = 1; member < 3; ++member) {
    near = clump.member_offsets[member].x() < clump.member_offsets[near].x() ? member : near;
    far = clump.member_offsets[member].x() > clump.member_offsets[far].x() ? member : far;
  }
  const double seed_radius = 2e-3;
  const double active_distance = 1e-3;
  const Vec3 seed_centre(5e-3, 10e-3, 10e-3);
  // The near sphere 0.2 mm inside the region, moving outwards (it stays integrated while
  // it comes to the soil sphere and is stopped).
  const Vec3 clump_centre = seed_centre + Vec3(seed_radius + active_distance - 0.2e-3, 0, 0) -
                            clump.member_offsets[near].x() * Vec3::UnitX();
  const Vec3 far_centre = clump_centre + clump.member_offsets[far];
  const double approach_speed = 0.5;  // m/s, the clump along +x
  const double initial_gap = 0.05e-3; // < skin: listed at once when in play
  const Vec3 soil_centre = far_centre + Vec3(2.0 * kSoilRadius + initial_gap, 0, 0);
  const std::uint32_t clump_id =
      bed.addClump(clump_centre, Quaternion::Identity(), Vec3(approach_speed, 0, 0));
  const std::uint32_t soil_id = bed.addSphere(soil_centre);
  ExternalBodyState seed;
  seed.position = seed_centre;
  bed.addExternalBody(seedBody({{Vec3::Zero(), seed_radius}}), seed);
  bed.setActiveRegion(active_distance);
  // The soil sphere's centre is farther than one neighbour range (2 r + skin) from the near
  // sphere's gap to the seed plus the active distance: only the span brings it in play.
  const double soil_gap = (soil_centre - seed_centre).norm() - seed_radius;
  ASSERT_GT(soil_gap, active_distance + 2.0 * kSoilRadius + bed.settings().verlet_skin);
  const int step_count = 300;
  const double limit = 2.0 * kSoilRadius * (1.0 - bed.settings().max_overlap_fraction);
  // Every step at which the far sphere and the soil sphere overlap must have their contact.
  const std::uint32_t far_sphere_id = clump_id * 4u + static_cast<std::uint32_t>(far);
  const std::uint32_t soil_sphere_id = soil_id * 4u;
  int touching_steps = 0;
  int steps_with_contact = 0;
  double closest = std::numeric_limits<double>::max();
  for (int step = 0; step < step_count; ++step) {
    bed.step();
    const ParticleState state = bed.particle(clump_id);
    const Vec3 far_now = state.position + state.orientation * clump.member_offsets[far];
    const double distance = (far_now - bed.particle(soil_id).position).norm();
    closest = std::min(closest, distance);
    if (distance >= 2.0 * kSoilRadius) {
      continue;
    }
    ++touching_steps;
    for (const BedContact& contact : bed.contacts()) {
      const bool this_pair =
          (contact.sphere_i == far_sphere_id && contact.sphere_j == soil_sphere_id) ||
          (contact.sphere_j == far_sphere_id && contact.sphere_i == soil_sphere_id);
      steps_with_contact += this_pair && contact.normal_force != 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(touching_steps, 0) << "the clump reached the soil sphere";
  EXPECT_EQ(steps_with_contact, touching_steps)
      << "the overlapping spheres had no contact: the soil sphere was left out of play";
  EXPECT_GT(closest, limit) << "the clump's far sphere went into the soil sphere";
}

// The active region's index lists split over threads like the whole bed: the same state bit
// for bit with 1 and 2 threads (every loop given a second thread, however short).
TEST(SoilBedExternal, ActiveRegionGivesTheSameStateWithOneAndTwoThreads) {
  const auto run = [](int threads) {
    SoilBedOptions options;
    options.threads = threads;
    options.min_work_per_thread = 1;
    BedDomain domain = weightlessBox();
    domain.gravity = Vec3(0, 0, -9.81);
    SoilBed bed(SoilBedSettings{}, domain, options);
    for (int k = 0; k < 200; ++k) {
      const Vec3 position(1e-3 + (k % 10) * 1.8e-3, 1e-3 + ((k / 10) % 10) * 1.8e-3,
                          0.6e-3 + (k / 100) * 1.8e-3);
      if (k % 2 == 0) {
        bed.addClump(position, Quaternion(Eigen::AngleAxisd(0.3 * k, Vec3::UnitY())));
      } else {
        bed.addSphere(position);
      }
    }
    ExternalBodyState seed;
    seed.position = Vec3(9e-3, 9e-3, 5.5e-3);
    seed.velocity = Vec3(0.05, 0.02, -0.3);
    bed.addExternalBody(seedBody({{Vec3(-1e-3, 0, 0), 2e-3}, {Vec3(1e-3, 0, 0), 2e-3}}), seed);
    bed.setActiveRegion(2e-3);
    bed.steps(600);
    return std::make_pair(bed.stateHash(), bed.activeParticleCount());
  };
  const auto one = run(1);
  const auto two = run(2);
  EXPECT_GT(one.second, 10u) << "the region holds moving soil";
  EXPECT_EQ(one.first, two.first);
  EXPECT_EQ(one.second, two.second);
}

std::string healthMessage(SoilBed& bed, int steps) {
  try {
    bed.steps(steps);
  } catch (const SoilBedHealthError& error) {
    return error.what();
  }
  return "";
}

// The bed lists the soil spheres a body can reach once and keeps the list while the body's
// members move less than half the skin (soil_bed_impl.h, ExternalReach). A body that glides,
// turns, dips and now and then jumps over a layer of held soil spheres must at every step
// touch exactly the spheres that one of its members overlaps, counted here by brute force.
TEST(SoilBedExternal, ABodyMovingOverTheSoilTouchesExactlyTheParticlesItOverlaps) {
  SoilBed bed(SoilBedSettings{}, weightlessBox());
  std::vector<Vec3> soil;
  constexpr double kSpacing = 1.1e-3; // m, a 0.1 mm gap between neighbours
  for (int i = 0; i < 17; ++i) {
    for (int j = 0; j < 17; ++j) {
      soil.emplace_back(1e-3 + kSpacing * i, 1e-3 + kSpacing * j, 1e-3);
      bed.addSphere(soil.back(), Vec3::Zero(), true);
    }
  }
  // Three members whose lowest points lie at one height, 2.5 mm below the body's centre.
  const std::vector<ExternalSphere> members = {{Vec3(-2.5e-3, 0, -0.5e-3), 2e-3},
                                               {Vec3::Zero(), 2.5e-3},
                                               {Vec3(2.5e-3, 0.4e-3, -0.5e-3), 2e-3}};
  const double soil_top = 1e-3 + kSoilRadius;
  const auto poseAt = [&](int step) {
    ExternalBodyState state;
    // Gliding 0.03 mm and turning 0.004 rad per step (a member moves up to 0.04 mm, so the
    // reach holds for two to three steps), dipping 0.02-0.08 mm into the layer, and jumping
    // 0.25 mm (beyond half the 0.2 mm skin) every 40 steps.
    const double depth = 0.05e-3 + 0.03e-3 * std::sin(0.05 * step);
    const double jumps = 0.25e-3 * (step / 40);
    state.position =
        Vec3(6e-3 + 0.03e-3 * step + jumps, 7e-3 + 0.011e-3 * step, soil_top + 2.5e-3 - depth);
    state.orientation = Quaternion(Eigen::AngleAxisd(0.004 * step, Vec3::UnitZ()));
    return state;
  };
  const ExternalBodyId id = bed.addExternalBody(seedBody(members), poseAt(0));
  int changes = 0;
  int previous_count = -1;
  for (int step = 0; step < 250; ++step) {
    const ExternalBodyState state = poseAt(step);
    bed.setExternalBodyStateAtStepEnd(id, state);
    bed.step();
    int overlapped = 0;
    for (const Vec3& centre : soil) {
      bool touches = false;
      for (const ExternalSphere& member : members) {
        const Vec3 member_centre = state.position + state.orientation * member.centre;
        touches = touches || (member_centre - centre).norm() < member.radius + kSoilRadius;
      }
      overlapped += touches ? 1 : 0;
    }
    ASSERT_EQ(bed.externalBodyReport(id).contacts, overlapped) << "step " << step;
    changes += previous_count >= 0 && overlapped != previous_count ? 1 : 0;
    previous_count = overlapped;
  }
  // The path must really bring spheres in and out of reach.
  EXPECT_GT(changes, 30);
}

TEST(SoilBedExternal, DeepInitialOverlapStopsTheRunNamingParticleStepCauseAndRemedy) {
  SoilBed bed(SoilBedSettings{}, weightlessBox());
  bed.addSphere(Vec3(0.01, 0.01, 0.01));
  bed.addSphere(Vec3(0.01 + 0.6e-3, 0.01, 0.01)); // overlap 0.4 mm = 80 % of the radius
  const std::string message = healthMessage(bed, 1);
  EXPECT_NE(message.find("soil particle 0"), std::string::npos) << message;
  EXPECT_NE(message.find("step 0"), std::string::npos) << message;
  EXPECT_NE(message.find("overlap"), std::string::npos) << message;
  EXPECT_NE(message.find("time step"), std::string::npos) << message;
  EXPECT_NE(message.find("overlapping"), std::string::npos) << message;
}

TEST(SoilBedExternal, RunawaySpeedStopsTheRun) {
  SoilBed bed(SoilBedSettings{}, weightlessBox());
  bed.addSphere(Vec3(0.01, 0.01, 0.01));
  const std::uint32_t fast = bed.addSphere(Vec3(0.015, 0.01, 0.01));
  bed.steps(10);
  bed.setParticleVelocity(fast, Vec3(200.0, 0, 0), Vec3::Zero()); // 1 mm per 5 us step
  const std::string message = healthMessage(bed, 5);
  EXPECT_NE(message.find("soil particle 1 moved"), std::string::npos) << message;
  EXPECT_NE(message.find("more than half its radius"), std::string::npos) << message;
  EXPECT_NE(message.find("step 10"), std::string::npos) << message;
}

TEST(SoilBedExternal, NotANumberStopsTheRun) {
  SoilBed bed(SoilBedSettings{}, weightlessBox());
  const std::uint32_t id = bed.addSphere(Vec3(0.01, 0.01, 0.01));
  bed.setParticleVelocity(id, Vec3(std::nan(""), 0, 0), Vec3::Zero());
  const std::string message = healthMessage(bed, 2);
  EXPECT_NE(message.find("not a number"), std::string::npos) << message;
  EXPECT_NE(message.find("soil particle 0"), std::string::npos) << message;
}

} // namespace
} // namespace seedtwin::soil
