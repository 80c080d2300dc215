#pragma once
// The bed's state as per-property arrays (hot data apart from cold metadata). Bodies are the
// rigid particles (a single sphere or a 3-sphere clump); spheres are what touches. Array slots
// change when particles are reordered along the space-filling curve; ids never do.
// Internal to soil/bed/.

#include "soil/bed/neighbour_search.h"
#include "soil/bed/soil_bed.h"

#include <cstdint>
#include <vector>

namespace seedtwin::soil {

// A sphere's stable id: its body's id times 4 plus its member index (0..2).
inline std::uint32_t sphereIdOf(std::uint32_t body_id, int member) {
  return body_id * 4u + static_cast<std::uint32_t>(member);
}
inline std::uint32_t bodyIdOfSphere(std::uint32_t sphere_id) {
  return sphere_id / 4u;
}

struct BodyArrays {
  // hot: read or written every step
  std::vector<Vec3> position;         // centre of mass, m
  std::vector<Vec3> velocity;         // m/s
  std::vector<Vec3> angular_velocity; // world frame, rad/s
  std::vector<Quaternion> orientation;
  std::vector<Eigen::Matrix3d> rotation; // orientation as a matrix, kept with it (clumps use it)
  std::vector<Vec3> force;               // N
  std::vector<Vec3> torque;              // about the centre of mass, N m
  std::vector<double> mass;              // kg
  std::vector<Vec3> principal_inertia;   // body frame, kg m^2
  std::vector<std::uint8_t> integrated;  // 1 while the body is integrated this step
  std::vector<std::uint32_t> first_sphere;
  std::vector<std::uint8_t> sphere_count;
  // cold
  std::vector<std::uint32_t> id;
  std::vector<ParticleShape> shape;
  std::vector<double> sphere_radius; // m
  std::vector<std::uint8_t> user_fixed;

  std::size_t size() const { return position.size(); }
};

struct SphereArrays {
  std::vector<Vec3> position;      // centre, m
  std::vector<Vec3> arm;           // centre minus its body's centre of mass, m
  std::vector<double> radius;      // m
  std::vector<std::uint32_t> body; // body slot
  std::vector<SphereRole> role;
  std::vector<Vec3> reference;   // centre when the neighbour list was built, m
  std::vector<std::uint32_t> id; // stable sphere id

  std::size_t size() const { return position.size(); }
};

// A contact history keyed by the stable ids of its two spheres (lo < hi), as seen from lo.
struct KeyedHistory {
  std::uint64_t key = 0;
  ContactHistory history;
};

inline std::uint64_t pairKey(std::uint32_t lo, std::uint32_t hi) {
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

// The history as seen from the other sphere: force and torque springs change sign. Written as
// 0 - x so that a zero spring stays +0.0 (a law that never writes a spring, such as
// Hertz-Mindlin without rolling resistance, keeps the one stored, and the state hash is of
// bits).
inline ContactHistory mirrored(ContactHistory history) {
  history.tangential_spring = Vec3::Zero() - history.tangential_spring;
  history.rolling_spring = Vec3::Zero() - history.rolling_spring;
  return history;
}

} // namespace seedtwin::soil
