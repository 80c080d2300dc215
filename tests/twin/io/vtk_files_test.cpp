// Claims (issue #5, ParaView snapshots):
// - the .vtp writer gives well-formed VTK XML PolyData with one vertex per sphere, whose
//   positions, radii, velocities and owners read back exactly (17 significant digits);
// - the .pvd collection lists its files with their times, in order;
// - snapshots are all-or-nothing with the rest of the output: nothing under its real name
//   before commit(), nothing left behind without it;
// - a strip run with output.vtk_interval takes one snapshot per interval of simulated time
//   (k x interval <= t_k < k x interval + one step), each showing every released seed's
//   member spheres with the velocity of free fall (v_z = v_z0 - g t before impact);
// - `seedtwin run --vtk-every-ms N` writes vtk/seeds.pvd, vtk/soil.pvd and the files they
//   list, and rejects N <= 0 with exit code 2.

#include "tests/twin/io/xml_reader.h"
#include "tests/twin/run_command.h"
#include "tests/twin/test_files.h"
#include "twin/io/vtk_files.h"
#include "twin/strip_experiment.h"
#include "twin/strip_twin.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>

namespace seedtwin {
namespace {

using testing::readText;
using testing::XmlElement;
using testing::XmlReader;

XmlElement readXml(const std::string& text) {
  return XmlReader(text).document();
}

io::SpherePoints threeSpheres() {
  io::SpherePoints spheres;
  spheres.owner_name = "seed_id";
  spheres.positions = {{0.1, -0.2, 0.3}, {1.0 / 3.0, 2.0e-7, -5.5e-3}, {0.25, 0.0, 1.0e-12}};
  spheres.radii = {3.5e-3, 1.0 / 7.0 * 1e-2, 5.0e-4};
  spheres.velocities = {{0.0, 0.0, -1.4}, {std::sqrt(2.0), -0.07, 0.0}, {1e-9, 2e-9, 3e-9}};
  spheres.owners = {0, 0, 17};
  return spheres;
}

std::vector<Eigen::Vector3d> asVectors(const std::vector<double>& flat) {
  std::vector<Eigen::Vector3d> vectors;
  for (size_t i = 0; i + 2 < flat.size(); i += 3)
    vectors.emplace_back(flat[i], flat[i + 1], flat[i + 2]);
  return vectors;
}

TEST(VtkPolyData, ReadsBackTheSpheresExactly) {
  const io::SpherePoints spheres = threeSpheres();
  const XmlElement root = readXml(io::polyDataXml(spheres));
  EXPECT_EQ(root.name, "VTKFile");
  EXPECT_EQ(root.attributes.at("type"), "PolyData");
  const XmlElement& piece = root.child("PolyData").child("Piece");
  EXPECT_EQ(piece.attributes.at("NumberOfPoints"), "3");
  EXPECT_EQ(piece.attributes.at("NumberOfVerts"), "3");
  const XmlElement& points = piece.child("Points").child("DataArray");
  EXPECT_EQ(points.attributes.at("NumberOfComponents"), "3");
  const auto positions = asVectors(points.values<double>());
  ASSERT_EQ(positions.size(), 3u);
  const XmlElement& data = piece.child("PointData");
  const auto radii = data.childWith("Name", "radius").values<double>();
  const auto velocities = asVectors(data.childWith("Name", "velocity").values<double>());
  const auto owners = data.childWith("Name", "seed_id").values<int>();
  ASSERT_EQ(radii.size(), 3u);
  ASSERT_EQ(velocities.size(), 3u);
  ASSERT_EQ(owners.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(positions[i], spheres.positions[i]) << "point " << i;
    EXPECT_EQ(radii[i], spheres.radii[i]) << "point " << i;
    EXPECT_EQ(velocities[i], spheres.velocities[i]) << "point " << i;
    EXPECT_EQ(owners[i], spheres.owners[i]) << "point " << i;
  }
  // Each point is a vertex cell of its own: connectivity 0 1 2, offsets 1 2 3.
  const XmlElement& verts = piece.child("Verts");
  EXPECT_EQ(verts.childWith("Name", "connectivity").values<int>(), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(verts.childWith("Name", "offsets").values<int>(), (std::vector<int>{1, 2, 3}));
}

TEST(VtkPolyData, NoSpheresIsAnEmptyPiece) {
  io::SpherePoints none;
  none.owner_name = "window_seed_id";
  const XmlElement piece = readXml(io::polyDataXml(none)).child("PolyData").child("Piece");
  EXPECT_EQ(piece.attributes.at("NumberOfPoints"), "0");
  EXPECT_TRUE(piece.child("PointData").childWith("Name", "window_seed_id").values<int>().empty());
}

TEST(VtkCollection, ListsFilesWithTheirTimesInOrder) {
  const XmlElement root =
      readXml(io::collectionXml({{0.0, "a_000000.vtp"}, {0.005, "a_000001.vtp"}}));
  EXPECT_EQ(root.attributes.at("type"), "Collection");
  const XmlElement& collection = root.child("Collection");
  ASSERT_EQ(collection.children.size(), 2u);
  EXPECT_EQ(collection.children[0].attributes.at("file"), "a_000000.vtp");
  EXPECT_EQ(std::stod(collection.children[1].attributes.at("timestep")), 0.005);
}

std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(folder);
  return folder;
}

TEST(VtkSeries, FilesAppearOnlyAtCommitAndTheIndexLast) {
  const std::filesystem::path folder = freshFolder("seedtwin-vtk-series-test");
  {
    io::OutputSet output(folder);
    io::VtkSeries series(output, "vtk", "seeds");
    series.add(0.0, threeSpheres());
    series.add(0.01, threeSpheres());
    series.finish();
    EXPECT_FALSE(std::filesystem::exists(folder / "vtk" / "seeds_000000.vtp"));
    EXPECT_FALSE(std::filesystem::exists(folder / "vtk" / "seeds.pvd"));
    output.commit();
  }
  const XmlElement index = readXml(readText(folder / "vtk" / "seeds.pvd"));
  ASSERT_EQ(index.child("Collection").children.size(), 2u);
  for (const XmlElement& entry : index.child("Collection").children)
    EXPECT_TRUE(std::filesystem::exists(folder / "vtk" / entry.attributes.at("file")));
  std::filesystem::remove_all(folder);
}

TEST(VtkSeries, AnAbandonedRunLeavesNoSnapshotBehind) {
  const std::filesystem::path folder = freshFolder("seedtwin-vtk-abandoned-test");
  {
    io::OutputSet output(folder);
    io::VtkSeries series(output, "vtk", "seeds");
    series.add(0.0, threeSpheres());
  } // no commit: the run failed
  EXPECT_FALSE(std::filesystem::exists(folder / "vtk"));
  std::filesystem::remove_all(folder);
}

// A bare-belt strip of a few seeds, snapshots every `interval`.
struct SnapshotRun {
  std::vector<TwinSnapshot> snapshots;
  StripRunResult result;
  double gravity = 9.81;
};

constexpr double kFlightStep = 1e-4; // s, run.flight_step_s's default

SnapshotRun bareBeltSnapshots(double interval_ms) {
  const StripExperiment experiment =
      loadStripExperiment("", {"belt.surface=bare_belt", "seeds.max_count=4",
                               "output.vtk_interval_ms=" + std::to_string(interval_ms)});
  SnapshotRun run;
  run.result =
      runStripTwin(experiment.layout.bound.settings, experiment.species(), {},
                   {.threads = 1, .seed = 3, .progress = {}},
                   [&run](const TwinSnapshot& snapshot) { run.snapshots.push_back(snapshot); });
  return run;
}

TEST(StripSnapshots, OneSnapshotPerIntervalOfSimulatedTime) {
  const double interval = 0.0237; // s, no multiple of the 1e-4 s flight step
  const SnapshotRun run = bareBeltSnapshots(interval * 1e3);
  const double end = run.result.statistics.simulated_time;
  ASSERT_GT(end, 10 * interval);
  EXPECT_EQ(run.snapshots.size(), static_cast<size_t>(std::floor(end / interval)) + 1);
  for (size_t k = 0; k < run.snapshots.size(); ++k) {
    EXPECT_GE(run.snapshots[k].time, k * interval) << "snapshot " << k;
    EXPECT_LT(run.snapshots[k].time, k * interval + 1.0001 * kFlightStep) << "snapshot " << k;
    EXPECT_TRUE(run.snapshots[k].soil.positions.empty()) << "the bare belt has no soil";
  }
}

TEST(StripSnapshots, ShowReleasedSeedsInFreeFall) {
  const SnapshotRun run = bareBeltSnapshots(5.0);
  const std::vector<SeedOutcome>& seeds = run.result.seeds;
  ASSERT_EQ(seeds.size(), 4u);
  int checked_in_flight = 0;
  for (const TwinSnapshot& snapshot : run.snapshots) {
    std::map<int, std::vector<size_t>> points_of_seed;
    for (size_t i = 0; i < snapshot.seeds.owners.size(); ++i)
      points_of_seed[snapshot.seeds.owners[i]].push_back(i);
    for (const SeedOutcome& seed : seeds) {
      // A seed enters Bullet at the first step starting at or after its release time.
      const bool shown = points_of_seed.count(seed.seed_id) == 1;
      if (snapshot.time <= seed.release_time) {
        EXPECT_FALSE(shown) << "seed " << seed.seed_id << " at t = " << snapshot.time;
      }
      if (snapshot.time < seed.release_time + kFlightStep * 1.01)
        continue;
      EXPECT_TRUE(shown) << "seed " << seed.seed_id << " at t = " << snapshot.time;
      if (snapshot.time >= seed.impact_time)
        continue;
      // In free flight the member spheres move with v_z0 - g t (their mean removes most of
      // the spin's omega x arm, a few mm/s).
      double mean_vz = 0.0;
      for (size_t i : points_of_seed[seed.seed_id])
        mean_vz += snapshot.seeds.velocities[i].z();
      mean_vz /= static_cast<double>(points_of_seed[seed.seed_id].size());
      const double expected =
          seed.release_velocity.z() - run.gravity * (snapshot.time - seed.release_time);
      EXPECT_NEAR(mean_vz, expected, 0.01) << "seed " << seed.seed_id << " at " << snapshot.time;
      ++checked_in_flight;
    }
  }
  EXPECT_GT(checked_in_flight, 20);
}

TEST(RunCommandVtk, WritesIndexedSnapshotsAndRejectsABadInterval) {
  const std::filesystem::path out = freshFolder("seedtwin-vtk-cli-test");
  const auto result = testing::runCommand(testing::seedtwinCommand(
      "-q run --set belt.surface=bare_belt --set seeds.max_count=1 --vtk-every-ms 20 --out " +
      out.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const std::string stem : {"seeds", "soil"}) {
    const XmlElement index = readXml(readText(out / "vtk" / (stem + ".pvd")));
    const auto& entries = index.child("Collection").children;
    ASSERT_GT(entries.size(), 5u) << stem;
    double previous = -1.0;
    for (const XmlElement& entry : entries) {
      const double time = std::stod(entry.attributes.at("timestep"));
      EXPECT_GT(time, previous) << stem;
      previous = time;
      const XmlElement piece =
          readXml(readText(out / "vtk" / entry.attributes.at("file"))).child("PolyData");
      EXPECT_EQ(piece.name, "PolyData");
    }
    // Every snapshot written is listed, and no temporary file is left.
    size_t files = 0;
    for (const auto& file : std::filesystem::directory_iterator(out / "vtk")) {
      const std::string name = file.path().filename().string();
      EXPECT_EQ(name.find(".partial"), std::string::npos) << name;
      files += name.rfind(stem + "_", 0) == 0 && file.path().extension() == ".vtp" ? 1 : 0;
    }
    EXPECT_EQ(files, entries.size()) << stem;
  }
  std::filesystem::remove_all(out);
  for (const std::string bad : {"0", "-5", "inf", "nan"}) {
    const auto rejected = testing::runCommand(testing::seedtwinCommand(
        "-q run --set belt.surface=bare_belt --vtk-every-ms " + bad + " --out " + out.string()));
    EXPECT_EQ(rejected.exit_code, 2) << bad;
    EXPECT_NE(rejected.err.find("--vtk-every-ms"), std::string::npos)
        << bad << ": " << rejected.err;
    EXPECT_FALSE(std::filesystem::exists(out / "seeds.csv")) << bad;
  }
}

} // namespace
} // namespace seedtwin
