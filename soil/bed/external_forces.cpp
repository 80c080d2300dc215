// The forces between SoilBed's soil and the external bodies (seeds) and their reach in the
// bed (docs/soil.md, "External bodies (seeds)").

#include "soil/bed/soil_bed_helpers.h"
#include "soil/bed/soil_bed_impl.h"

#include <algorithm>
#include <string>

namespace seedtwin::soil {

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

} // namespace seedtwin::soil
