#pragma once
// The piling test's loading box (paper section 2.3, Figure 2): an open-topped box standing
// on the soil tray, its +x side closed by an insert plate. Seeds are poured in and settle;
// then the plate is lifted at 1 m/s (the paper's simulation) and the seeds flow out on that
// side, forming a heap whose slope is the angle of repose.
//
// Geometry (tray frame, z up from the soil surface): the box's inner floor is the soil
// (z = 0) over x in [0, length], y in [-width/2, width/2]; its walls are static, the plate
// kinematic. The paper does not give the box's size or seed count; ours fill a box of
// 60 x 60 mm a few seed lengths deep. Units SI.

#include "machines/rigid_world.h"

#include <Eigen/Core>
#include <random>
#include <vector>

namespace seedtwin::machines {

struct LoadingBoxSettings {
  double length = 0.06;          // m, inner, along x (the plate closes the +x side)
  double width = 0.06;           // m, inner, across
  double height = 0.15;          // m, walls and plate
  double wall_thickness = 0.004; // m
  double lift_speed = 1.0;       // m/s, paper 2.3
  double settle_time = 0.6;      // s, seeds settle in the box before the plate is lifted
  double lift_height = 0.15;     // m, the plate stops this far up, clear of the heap
  int seed_count = 250;          // seeds poured in
  int replicates = 3;            // paper 2.3
  bool operator==(const LoadingBoxSettings&) const = default;
};

// The box in a rigid world: three static walls and the plate.
class LoadingBox {
public:
  LoadingBox(const LoadingBoxSettings& settings, RigidWorld& world,
             const BulletMaterial& wall_material);

  // Moves the plate for the step ending at `time`: at rest until settle_time, then up at
  // lift_speed until it is lift_height up.
  void step(double time);
  double plateLift(double time) const; // m above its closed position

private:
  LoadingBoxSettings settings_;
  RigidWorld& world_;
  KinematicHandle plate_ = -1;
  Eigen::Vector3d plate_closed_centre_ = Eigen::Vector3d::Zero();
};

// Where the poured seeds start: a lattice of cells `cell_size` apart filling the box from
// the floor up (taller than the box when needed: the seeds fall in), each jittered by up to
// a tenth of a cell so the heap does not start crystalline.
std::vector<Eigen::Vector3d> pourPositions(const LoadingBoxSettings& settings, double cell_size,
                                           std::mt19937_64& random);

} // namespace seedtwin::machines
