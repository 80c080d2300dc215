// Claim: the cell-grid half Verlet list holds exactly the pairs an O(N^2) search finds (gap
// below the skin, different bodies, at least one moving sphere, minimum image across periodic
// boundaries), on random beds with and without periodic boundaries, and it does not depend on
// the thread count.

#include "soil/bed/neighbour_search.h"
#include "test_seed.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <random>

namespace seedtwin::soil {
namespace {

struct RandomBed {
  std::vector<Vec3> positions;
  std::vector<double> radii;
  std::vector<std::uint32_t> bodies;
  std::vector<SphereRole> roles;
  PeriodicImage image;

  NeighbourInput input(double skin) const {
    return NeighbourInput{positions, radii, bodies, roles, image, skin};
  }
};

// Spheres of radius 0.3-0.5 mm dense enough to touch often, grouped in threes (clumps) now
// and then, with every role present.
RandomBed makeRandomBed(std::uint64_t seed, int count, bool periodic) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomBed bed;
  bed.image = PeriodicImage{periodic, periodic, 0.008, 0.006};
  std::uint32_t body = 0;
  for (int k = 0; k < count; ++k) {
    // Positions slightly outside the periodic box on purpose: the bed wraps only at rebuilds.
    bed.positions.emplace_back(-0.0002 + 0.0084 * unit(random), -0.0002 + 0.0064 * unit(random),
                               0.004 * unit(random));
    bed.radii.push_back(0.0003 + 0.0002 * unit(random));
    if (k % 7 != 1 && k % 7 != 2) {
      ++body;
    }
    bed.bodies.push_back(body);
    const double role = unit(random);
    bed.roles.push_back(role < 0.1 ? SphereRole::Excluded
                                   : (role < 0.35 ? SphereRole::Boundary : SphereRole::Moving));
  }
  return bed;
}

void expectGridEqualsBruteForce(bool periodic, std::uint64_t default_seed) {
  const std::uint64_t seed = testing::testSeed(default_seed);
  for (int trial = 0; trial < 5; ++trial) {
    const RandomBed bed = makeRandomBed(seed + trial, 900, periodic);
    const double skin = 0.0002 * (trial + 1);
    const NeighbourInput input = bed.input(skin);
    CellGrid grid;
    grid.build(input, 2.0 * 0.0005 + skin);
    HalfNeighbourList list;
    buildHalfNeighbourList(input, grid, 1, list);
    const auto reference = bruteForceNeighbourPairs(input);
    ASSERT_GT(reference.size(), 500u) << "the random bed is too sparse to test anything";
    EXPECT_EQ(listedPairs(list), reference) << "seed " << seed + trial << ", skin " << skin;
    // The owner of each pair (what the force loop runs over) names the same pairs, and every
    // pair is listed under the larger of its indices (the force loop's cache order relies on
    // it, docs/soil.md), the partners of an owner ascending.
    ASSERT_EQ(list.owners.size(), list.partners.size());
    std::vector<std::pair<std::uint32_t, std::uint32_t>> by_owner;
    for (std::size_t pair = 0; pair < list.partners.size(); ++pair) {
      EXPECT_LT(list.partners[pair], list.owners[pair]) << "pair " << pair;
      if (pair > 0 && list.owners[pair - 1] == list.owners[pair]) {
        EXPECT_LT(list.partners[pair - 1], list.partners[pair]) << "pair " << pair;
      }
      by_owner.emplace_back(list.partners[pair], list.owners[pair]);
    }
    std::sort(by_owner.begin(), by_owner.end());
    EXPECT_EQ(by_owner, reference) << "seed " << seed + trial << ", skin " << skin;
  }
}

TEST(NeighbourSearch, HalfListEqualsBruteForceInAClosedBox) {
  expectGridEqualsBruteForce(false, 20240601);
}

TEST(NeighbourSearch, HalfListEqualsBruteForceWithPeriodicBoundaries) {
  expectGridEqualsBruteForce(true, 20240602);
}

TEST(NeighbourSearch, ListIsTheSameForOneAndTwoThreads) {
  const RandomBed bed = makeRandomBed(testing::testSeed(7), 2000, true);
  const NeighbourInput input = bed.input(0.0002);
  CellGrid grid;
  grid.build(input, 0.0012);
  HalfNeighbourList one;
  HalfNeighbourList two;
  buildHalfNeighbourList(input, grid, 1, one);
  buildHalfNeighbourList(input, grid, 2, two);
  EXPECT_EQ(one.offsets, two.offsets);
  EXPECT_EQ(one.partners, two.partners);
  EXPECT_EQ(one.owners, two.owners);
}

TEST(NeighbourSearch, PeriodicImageFindsPairsAcrossTheBoundary) {
  // Two spheres 0.9 mm apart through the x boundary of a 10 mm box, 9.1 mm apart inside it.
  RandomBed bed;
  bed.image = PeriodicImage{true, false, 0.010, 0.0};
  bed.positions = {Vec3(0.0004, 0.001, 0.001), Vec3(0.0095, 0.001, 0.001)};
  bed.radii = {0.0005, 0.0005};
  bed.bodies = {0, 1};
  bed.roles = {SphereRole::Moving, SphereRole::Moving};
  const NeighbourInput input = bed.input(0.0001);
  CellGrid grid;
  grid.build(input, 0.0011);
  HalfNeighbourList list;
  buildHalfNeighbourList(input, grid, 1, list);
  ASSERT_EQ(list.pairCount(), 1u);
  EXPECT_NEAR(bed.image.shortest(bed.positions[0] - bed.positions[1]).x(), 0.0009, 1e-15);
}

} // namespace
} // namespace seedtwin::soil
