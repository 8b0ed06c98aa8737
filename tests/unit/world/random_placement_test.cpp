// Seeded random placement: portable generator, valid and reproducible layouts.
#include "shoal/world/random_placement.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scenario_builder.hpp"

namespace shoal::world {
namespace {

using test::ScenarioBuilder;

TEST(SplitMix64, GivenSeedZero_WhenDrawn_ThenItGivesThePublishedReferenceSequence) {
  // Vigna's splitmix64.c from state 0
  SplitMix64 r(0);
  EXPECT_EQ(r.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(r.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(r.next(), 0x06c45d188009454fULL);
}

TEST(SplitMix64, GivenAnySeed_WhenDrawingUniforms_ThenTheyLieInZeroOne) {
  SplitMix64 r(123);
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

class Placement : public ::testing::Test {
 protected:
  Scenario scenario_ = ScenarioBuilder().arena(40.0, 40.0).obstacle(20.0, 20.0, 3.0).obstacle(10.0, 30.0, 1.0).build();
  PlacementRequest request(std::uint64_t seed, std::size_t count = 25) const {
    PlacementRequest r;
    r.count = count;
    r.min = {2.0, 2.0};  // dense enough that a uniform layout is usually connected
    r.max = {22.0, 22.0};
    r.min_spacing = 1.0;
    r.connected = true;
    r.seed = seed;
    return r;
  }
};

TEST_F(Placement, GivenASeed_WhenPlacedTwice_ThenThePositionsAreIdentical) {
  const auto a = place_robots(request(7), scenario_);
  const auto b = place_robots(request(7), scenario_);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
  }
}

TEST_F(Placement, GivenDifferentSeeds_WhenPlaced_ThenThePositionsDiffer) {
  const auto a = place_robots(request(7), scenario_);
  const auto b = place_robots(request(8), scenario_);
  EXPECT_NE(a[0].x, b[0].x);
}

TEST_F(Placement, GivenManySeeds_WhenPlaced_ThenEveryLayoutIsInsideClearSpacedAndConnected) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const auto req = request(seed);
    const auto robots = place_robots(req, scenario_);
    ASSERT_EQ(robots.size(), req.count);
    std::vector<std::array<double, 2>> pts;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const auto& r = robots[i];
      EXPECT_EQ(r.id, i + 1);
      EXPECT_GE(r.x, req.min[0]);
      EXPECT_LE(r.x, req.max[0]);
      EXPECT_GE(r.y, req.min[1]);
      EXPECT_LE(r.y, req.max[1]);
      for (const auto& o : scenario_.obstacles)
        EXPECT_GE(std::hypot(r.x - o.x, r.y - o.y), o.radius + scenario_.robot_radius) << "seed " << seed;
      for (const auto& p : pts) EXPECT_GE(std::hypot(r.x - p[0], r.y - p[1]), req.min_spacing) << "seed " << seed;
      pts.push_back({r.x, r.y});
    }
    EXPECT_TRUE(sensing_graph_connected(pts, scenario_.sensing_range)) << "seed " << seed;
  }
}

TEST_F(Placement, GivenAnImpossibleRequest_WhenPlaced_ThenItThrows) {
  auto req = request(1, 500);
  req.min = {2.0, 2.0};
  req.max = {6.0, 6.0};  // 16 m^2 cannot hold 500 robots 1 m apart
  EXPECT_THROW(place_robots(req, scenario_), std::runtime_error);
}

TEST_F(Placement, GivenARegionFarTooSmall_WhenPlaced_ThenItGivesUpWithinTheWorkBudgetAndSaysHowManyFit) {
  // 2000 robots 1.5 m apart in 68 m x 68 m: about 1431 fit. Without a budget
  // 200 attempts took minutes; the message names the budget and the estimate.
  Scenario big = ScenarioBuilder().arena(70.0, 70.0).build();
  auto req = request(1, 2000);
  req.min = {1.0, 1.0};
  req.max = {69.0, 69.0};
  req.min_spacing = 1.5;
  try {
    place_robots(req, big);
    FAIL() << "an impossible placement succeeded";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("gave up after"), std::string::npos) << m;
    EXPECT_NE(m.find("about 1431 robots fit"), std::string::npos) << m;
  }
}

TEST(SensingGraph, GivenRandomPointClouds_WhenChecked_ThenTheGridAgreesWithEveryPairCompared) {
  SplitMix64 rng(42);
  for (int cloud = 0; cloud < 200; ++cloud) {
    const std::size_t n = 2 + cloud % 40;
    const double side = 5.0 + static_cast<double>(cloud % 9) * 6.0;
    std::vector<std::array<double, 2>> pts(n);
    for (auto& p : pts) p = {rng.uniform(-side, side), rng.uniform(-side, side)};
    // the reference: union of every pair within range, to a fixed point
    std::vector<int> group(n);
    for (std::size_t i = 0; i < n; ++i) group[i] = static_cast<int>(i);
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
          if (std::hypot(pts[i][0] - pts[j][0], pts[i][1] - pts[j][1]) <= 8.0 && group[j] > group[i]) {
            group[j] = group[i];
            changed = true;
          }
    }
    bool one = true;
    for (const int g : group) one = one && g == 0;
    EXPECT_EQ(sensing_graph_connected(pts, 8.0), one) << "cloud " << cloud;
  }
}

TEST(SensingGraph, GivenPointsInAChain_WhenOneLinkIsLongerThanTheRange_ThenTheGraphIsNotConnected) {
  EXPECT_TRUE(sensing_graph_connected({{0, 0}, {8, 0}, {16, 0}}, 8.0));
  EXPECT_FALSE(sensing_graph_connected({{0, 0}, {8, 0}, {16.01, 0}}, 8.0));
  EXPECT_TRUE(sensing_graph_connected({}, 8.0));
}

}  // namespace
}  // namespace shoal::world
