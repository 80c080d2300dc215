#include "machines/soil_tray.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace seedtwin::machines {

Eigen::Vector3d trayGravity(const SoilTraySettings& tray, const EffectsSettings& effects,
                            double gravity) {
  double across = tray.inclination_across;
  if (effects.tray_cross_slope.enabled)
    across += effects.tray_cross_slope.angle;
  const Eigen::Matrix3d tray_to_world =
      (Eigen::AngleAxisd(tray.inclination_along, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(across, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return tray_to_world.transpose() * Eigen::Vector3d(0.0, 0.0, -gravity);
}

RandomSurface::RandomSurface(double amplitude, double correlation_length, std::uint64_t seed,
                             int modes) {
  Field field{.amplitude = amplitude, .modes = {}};
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> wave_number(0.0, std::sqrt(2.0) / correlation_length);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  field.modes.reserve(static_cast<size_t>(modes));
  for (int mode = 0; mode < modes; ++mode) {
    const double k_x = wave_number(engine);
    const double k_y = wave_number(engine);
    field.modes.emplace_back(k_x, k_y, phase(engine));
  }
  if (!field.modes.empty())
    fields_.push_back(std::move(field));
}

RandomSurface& RandomSurface::add(const RandomSurface& other) {
  fields_.insert(fields_.end(), other.fields_.begin(), other.fields_.end());
  return *this;
}

double RandomSurface::height(double x, double y) const {
  double height = 0.0;
  for (const Field& field : fields_) {
    double sum = 0.0;
    for (const Eigen::Vector3d& mode : field.modes)
      sum += std::cos(mode.x() * x + mode.y() * y + mode.z());
    height += field.amplitude * std::sqrt(2.0 / static_cast<double>(field.modes.size())) * sum;
  }
  return height;
}

double RandomSurface::amplitude() const {
  if (fields_.size() == 1)
    return fields_.front().amplitude;
  double variance = 0.0;
  for (const Field& field : fields_)
    variance += field.amplitude * field.amplitude;
  return std::sqrt(variance);
}

SoilTray::SoilTray(const soil::SoilBedSettings& soil, std::vector<SoilPatch> pours,
                   Eigen::Vector3d gravity, RandomSurface surface)
    : soil_(soil), pours_(std::move(pours)), gravity_(std::move(gravity)),
      surface_(std::move(surface)) {
  if (pours_.empty())
    throw std::invalid_argument("SoilTray needs at least one settled patch");
  for (const SoilPatch& patch : pours_)
    if (patch.length != pours_.front().length || patch.width != pours_.front().width)
      throw std::invalid_argument("SoilTray: the pours of one tray must share the patch size");
}

double SoilTray::referenceHeight(std::size_t pour) const {
  return pours_.at(pour).surface_height - reliefCarveDepth(surface_.amplitude());
}

SoilWindow SoilTray::makeWindow(const Eigen::Vector2d& centre, int tiles,
                                const soil::SoilBedOptions& options, std::size_t pour) const {
  const SoilPatch& patch = pours_.at(pour);
  SoilWindow window;
  const double size_x = tiles * patch.length;
  const double size_y = tiles * patch.width;
  // The window's lower corner on the tile lattice, so every window shows the same tiling.
  const double corner_x = std::round((centre.x() - 0.5 * size_x) / patch.length) * patch.length;
  const double corner_y = std::round((centre.y() - 0.5 * size_y) / patch.width) * patch.width;
  window.offset = Eigen::Vector3d(-corner_x, -corner_y, referenceHeight(pour));
  window.centre = Eigen::Vector2d(corner_x + 0.5 * size_x, corner_y + 0.5 * size_y);
  window.half_size = 0.5 * std::min(size_x, size_y);

  soil::BedDomain domain;
  domain.length = size_x;
  domain.width = size_y;
  domain.periodic_x = true;
  domain.periodic_y = true;
  domain.gravity = gravity_;
  window.bed = std::make_unique<soil::SoilBed>(soil_, domain, options);

  const double carve_base = patch.surface_height - reliefCarveDepth(surface_.amplitude());
  for (int tile_x = 0; tile_x < tiles; ++tile_x) {
    for (int tile_y = 0; tile_y < tiles; ++tile_y) {
      const Eigen::Vector3d shift(tile_x * patch.length, tile_y * patch.width, 0.0);
      for (const auto& particle : patch.snapshot.particles) {
        const Eigen::Vector3d position = particle.state.position + shift;
        if (surface_.amplitude() > 0.0) {
          const double tray_x = position.x() - window.offset.x();
          const double tray_y = position.y() - window.offset.y();
          if (position.z() + particle.radius > carve_base + surface_.height(tray_x, tray_y))
            continue;
        }
        if (particle.state.shape == soil::ParticleShape::Clump3)
          window.bed->addClump(position, particle.state.orientation, Eigen::Vector3d::Zero(),
                               particle.state.fixed);
        else
          window.bed->addSphereOfRadius(position, particle.radius, Eigen::Vector3d::Zero(),
                                        particle.state.fixed);
      }
    }
  }
  return window;
}

} // namespace seedtwin::machines
