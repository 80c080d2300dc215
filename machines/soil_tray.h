#pragma once
// The soil tray: a bed of 1 mm soil in the tray frame (docs/architecture.md), built as a
// tiling of one settled periodic patch. Only windows of a few tiles around seeds are ever
// materialised as DEM beds, so the cost of a run grows with the number of seeds, not with
// the tray's area.
//
// Inclination. Tilting the tray (tray.inclination_*, effect tray_cross_slope) is done by
// rotating gravity into the tray frame, g_tray = R^T g, with R = R_y(along) R_x(across):
// the leading edge up (along > 0) sends seeds towards +x, the +y side up towards -y.
//
// Surface relief (tray.relief, the tilled soil, plus the soil_roughness effect on top of it;
// twin/strip_twin.cpp). A Gaussian random surface h(x, y) with RMS
// `amplitude` and covariance A^2 exp(-r^2 / l^2), as a sum of M random Fourier modes
// (h = A sqrt(2/M) sum cos(k_m . r + phi_m), k_m ~ N(0, 2/l^2) per component): one
// realisation for the whole tray, drawn from the run's seed. The window is carved: soil whose
// top lies above (surface - 2 A + h) is removed, so relief never needs particles that are
// not there; the mean surface is then 2 A lower, and the tray's z = 0 follows it.
// Units SI.

#include "machines/effects_settings.h"
#include "machines/gravity.h"
#include "machines/seedbed_belt_settings.h"
#include "soil/bed/soil_bed.h"

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

namespace seedtwin::machines {

Eigen::Vector3d trayGravity(const SoilTraySettings& tray, const EffectsSettings& effects,
                            double gravity = kStandardGravity);

// How far below the patch's surface the relief is carved from (m): 2 RMS amplitudes, so
// only the Gaussian relief's highest peaks (above 2 A, about 2 % of the surface) find no
// soil to show them and are clipped flat at the patch's surface. A rough bed must be poured this
// much deeper to keep tray.depth of soil under the mean surface (twin/strip_twin.cpp).
inline double reliefCarveDepth(double amplitude) {
  return 2.0 * amplitude;
}

class RandomSurface {
public:
  RandomSurface() = default; // flat
  RandomSurface(double amplitude, double correlation_length, std::uint64_t seed, int modes = 64);
  // Adds an independent relief: the heights add, so the RMS amplitudes add in quadrature.
  // Adding to a flat surface gives `other` exactly.
  RandomSurface& add(const RandomSurface& other);
  double height(double x, double y) const; // m
  double amplitude() const;                // m, RMS

private:
  struct Field {
    double amplitude = 0.0;
    std::vector<Eigen::Vector3d> modes; // (k_x, k_y, phase)
  };
  std::vector<Field> fields_;
};

// A settled periodic patch of soil: the tile of the tray.
struct SoilPatch {
  soil::SoilBed::Snapshot snapshot;
  double length = 0.0;         // m, period along x
  double width = 0.0;          // m, period along y
  double surface_height = 0.0; // m, bed z of the nominal soil surface
};

// A materialised piece of the tray: a periodic bed of whole tiles, and where it sits.
// A point p in bed coordinates is at p - offset in the tray frame.
struct SoilWindow {
  std::unique_ptr<soil::SoilBed> bed;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(); // tray frame, m
  double half_size = 0.0;                           // m, half the window's side
};

class SoilTray {
public:
  // `pours`: one or more settled patches of the same soil and size, each another arrangement
  // of grains (another random pour). A window tiles one of them.
  SoilTray(const soil::SoilBedSettings& soil, std::vector<SoilPatch> pours, Eigen::Vector3d gravity,
           RandomSurface surface);

  // A window of `tiles` x `tiles` copies of pour `pour` around the tile lattice point nearest
  // `centre` (tray frame x, y), with the tray's gravity and relief. The window starts from
  // the settled patch: contact histories are not carried over (at the patch's last state
  // every contact sits at its largest overlap, where the EEPA virgin and unloading branches
  // give the same force, so the bed does not jump).
  SoilWindow makeWindow(const Eigen::Vector2d& centre, int tiles,
                        const soil::SoilBedOptions& options, std::size_t pour = 0) const;

  std::size_t pourCount() const { return pours_.size(); }
  const Eigen::Vector3d& gravity() const { return gravity_; }
  // Bed z of the tray's z = 0 in every window of pour `pour` (its nominal surface, lowered by
  // carving).
  double referenceHeight(std::size_t pour = 0) const;

private:
  soil::SoilBedSettings soil_;
  std::vector<SoilPatch> pours_;
  Eigen::Vector3d gravity_;
  RandomSurface surface_;
};

} // namespace seedtwin::machines
