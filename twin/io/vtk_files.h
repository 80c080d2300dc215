#pragma once
// ParaView snapshots without a VTK library: spheres as the points of a VTK XML PolyData file
// (.vtp, ASCII) with a `radius` array, so ParaView's Glyph filter (sphere glyph, scale by
// `radius`, scale factor 2) draws them at their size, and a `.pvd` collection that lists the
// files with their simulated times, so ParaView plays them as one time series.
// File formats: "VTK File Formats", VTK User's Guide 11th ed., section "XML File Formats"
// (PolyData with Verts; Collection with DataSet timestep/file). Units SI.

#include "twin/io/output_set.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace seedtwin::io {

// Spheres as points: one entry per sphere in every array.
struct SpherePoints {
  std::string owner_name = "owner";        // name of the owner array (seed_id, window)
  std::vector<Eigen::Vector3d> positions;  // m
  std::vector<double> radii;               // m
  std::vector<Eigen::Vector3d> velocities; // m/s
  std::vector<int> owners;                 // which body or window a sphere belongs to
};

// One VTK XML PolyData document: every sphere a vertex, with point arrays radius, velocity
// and the owner array. Numbers are written with 17 significant digits (exact round trip).
std::string polyDataXml(const SpherePoints& spheres);

struct CollectionEntry {
  double time = 0.0; // s
  std::string file;  // relative to the .pvd
};

// A VTK XML Collection (.pvd) listing `entries` in order.
std::string collectionXml(const std::vector<CollectionEntry>& entries);

// A series of snapshots of one kind of sphere (`stem`, e.g. "seeds") staged all-or-nothing
// into an output set: <folder>/<stem>_NNNNNN.vtp per snapshot, and <folder>/<stem>.pvd
// staged by finish(), last, so commit() moves it into place after the files it lists.
class VtkSeries {
public:
  VtkSeries(OutputSet& output, std::string folder, std::string stem);
  void add(double time, const SpherePoints& spheres);
  void finish();
  std::size_t size() const { return entries_.size(); }

private:
  OutputSet& output_;
  std::string folder_;
  std::string stem_;
  std::vector<CollectionEntry> entries_;
};

} // namespace seedtwin::io
