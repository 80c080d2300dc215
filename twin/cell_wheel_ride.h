#pragma once
// A seed's ride in the geometric cell wheel (wheel.mode: geometric, machines/cell_wheel.h):
// when it is put into its cell, how it lies there, and when it counts as released.
//
// Put in: the seed of a planned release at t_r (the instant its cell passes the kinematic
// release angle phi_r) is put into that cell at t_r - (phi_r - phi_s) / omega, where
// phi_s = guard_end - spawn_lead, i.e. when the cell is spawn_lead before the guard's end. It
// lies with its width radial and its length along the wheel axis, turned about the radial
// axis by a yaw up to the largest that leaves 0.3 mm of room in the cell (at most 45 degrees,
// beyond which its length would lie more along the circle than across it), end for end or
// not, both drawn from the plan's random orientation (the only poses in which a soybean of
// 7.4 x 7.1 x 6.6 mm fits a 24-cell, 33.4 mm wheel); its outer side 0.1 mm inside the guard,
// at rest in the cell: velocity v_c + omega x r, spin omega. (A cell that would have been
// filled before t = 0 is filled at t = 0 where it is.)
//
// Released: the seed's state at the end of the first step of its last contact-free spell
// with the wheel and the guard; the spell is known to be the last once the seed's bounding
// sphere lies wholly outside the guard's outer radius, from where it cannot touch either
// again. Until then the seed stays in phase Cell (the twin's cell step, and no soil).
// Release time, position, velocity and spin are that state's. Units SI.

#include "machines/cell_wheel.h"
#include "twin/seed_body.h"

#include <optional>
#include <vector>

namespace seedtwin {

// What the twin keeps of a seed in its cell between steps.
struct CellRide {
  std::optional<machines::RigidBodyState> leaving; // state at the start of the current
  double leaving_time = 0.0;                       // contact-free spell, and its time (s)
};

struct CellRelease {
  double time = 0.0; // s
  machines::RigidBodyState state;
};

class CellWheelRide {
public:
  // One wheel per row line. Seeds of mean width `seed_width` set the radii.
  CellWheelRide(machines::RigidWorld& world, const machines::MeteringWheelSettings& wheel,
                const machines::WheelTrack& track, double seed_width,
                const machines::BulletMaterial& material);

  double entryTime(const machines::SeedRelease& release) const;
  // The seed lying in its cell at `time` (body L, W, T frame, for bulletSeed). Throws
  // std::invalid_argument naming the wheel key when the seed does not fit its cell.
  machines::RigidBodyState seat(const SeedBody& body, const machines::SeedRelease& release,
                                const Eigen::Quaterniond& planned_orientation, double time) const;
  // Poses every wheel for the end of the step that ends at `time`.
  void moveTo(machines::RigidWorld& world, double time) const;
  // After a step ending at `time`: the release once the seed is clear of wheel and guard.
  // Throws std::runtime_error when a seed is still in its cell a quarter turn past the
  // guard's end (it is stuck).
  std::optional<CellRelease> follow(const machines::RigidWorld& world, machines::BodyHandle seed,
                                    const SeedBody& body, int row, CellRide& ride,
                                    double time) const;

  const machines::CellWheel& wheel(int row) const { return wheels_.at(static_cast<size_t>(row)); }

private:
  machines::MeteringWheelSettings settings_;
  std::vector<machines::CellWheel> wheels_;
};

} // namespace seedtwin
