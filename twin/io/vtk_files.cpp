#include "twin/io/vtk_files.h"

#include <cassert>
#include <fmt/format.h>
#include <iterator>

namespace seedtwin::io {

namespace {

void appendDataArray(std::string& xml, const std::string& type, const std::string& name,
                     int components, const std::string& values) {
  fmt::format_to(std::back_inserter(xml), "        <DataArray type=\"{}\"", type);
  if (!name.empty())
    fmt::format_to(std::back_inserter(xml), " Name=\"{}\"", name);
  if (components > 1)
    fmt::format_to(std::back_inserter(xml), " NumberOfComponents=\"{}\"", components);
  fmt::format_to(std::back_inserter(xml), " format=\"ascii\">\n{}        </DataArray>\n", values);
}

std::string vectorValues(const std::vector<Eigen::Vector3d>& vectors) {
  std::string values;
  for (const Eigen::Vector3d& v : vectors)
    fmt::format_to(std::back_inserter(values), "{:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
  return values;
}

template <typename T>
std::string scalarValues(const std::vector<T>& scalars, const char* pattern) {
  std::string values;
  for (const T& value : scalars)
    fmt::format_to(std::back_inserter(values), fmt::runtime(pattern), value);
  return values;
}

} // namespace

std::string polyDataXml(const SpherePoints& spheres) {
  const std::size_t count = spheres.positions.size();
  assert(spheres.radii.size() == count && spheres.velocities.size() == count &&
         spheres.owners.size() == count);
  std::vector<int> connectivity(count);
  std::vector<int> offsets(count);
  for (std::size_t i = 0; i < count; ++i) {
    connectivity[i] = static_cast<int>(i);
    offsets[i] = static_cast<int>(i + 1);
  }
  std::string xml = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                    "  <PolyData>\n";
  fmt::format_to(std::back_inserter(xml),
                 "    <Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" "
                 "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
                 "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n",
                 count);
  appendDataArray(xml, "Float64", "radius", 1, scalarValues(spheres.radii, "{:.17g}\n"));
  appendDataArray(xml, "Float64", "velocity", 3, vectorValues(spheres.velocities));
  appendDataArray(xml, "Int32", spheres.owner_name, 1, scalarValues(spheres.owners, "{}\n"));
  xml += "      </PointData>\n      <Points>\n";
  appendDataArray(xml, "Float64", "", 3, vectorValues(spheres.positions));
  xml += "      </Points>\n      <Verts>\n";
  appendDataArray(xml, "Int32", "connectivity", 1, scalarValues(connectivity, "{}\n"));
  appendDataArray(xml, "Int32", "offsets", 1, scalarValues(offsets, "{}\n"));
  xml += "      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return xml;
}

std::string collectionXml(const std::vector<CollectionEntry>& entries) {
  std::string xml = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
  for (const CollectionEntry& entry : entries)
    fmt::format_to(std::back_inserter(xml),
                   "    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                   entry.time, entry.file);
  xml += "  </Collection>\n</VTKFile>\n";
  return xml;
}

VtkSeries::VtkSeries(OutputSet& output, std::string folder, std::string stem)
    : output_(output), folder_(std::move(folder)), stem_(std::move(stem)) {}

void VtkSeries::add(double time, const SpherePoints& spheres) {
  const std::string file = fmt::format("{}_{:06d}.vtp", stem_, entries_.size());
  output_.stageText(folder_ + "/" + file, polyDataXml(spheres));
  entries_.push_back({time, file});
}

void VtkSeries::finish() {
  output_.stageText(folder_ + "/" + stem_ + ".pvd", collectionXml(entries_));
}

} // namespace seedtwin::io
