// The command neuron: eq. (11) max for attraction, eq. (14) min non-negative
// for repulsion, among the 8 neighbours; never an obstacle neuron.
#include "shoal/agent/command_neuron.hpp"

#include <random>

#include <gtest/gtest.h>

namespace shoal::agent {
namespace {

constexpr double kE = 70.0;

/// A grid whose activity is set by hand, for picking tests.
class HandSetGrid : public ::testing::Test {
 protected:
  HandSetGrid() : grid_(5, 5, ShuntingParams{}) {}
  void set(int ix, int iy, double x) { grid_.set_activity(ix, iy, x); }
  /// Every neighbour of the centre an obstacle neuron (negative input and activity).
  void wall_in() {
    for (int ix = 1; ix <= 3; ++ix)
      for (int iy = 1; iy <= 3; ++iy) {
        set(ix, iy, -0.3);
        if (ix != 2 || iy != 2) grid_.set_input(ix, iy, -70.0);
      }
  }
  ShuntingGrid grid_;
  const Cell centre_{2, 2};
};

TEST_F(HandSetGrid, GivenNeighbourActivities_WhenAttracting_ThenTheMaximumNeighbourIsChosen) {
  set(3, 2, 0.1);
  set(1, 3, 0.4);
  set(2, 1, 0.3);
  set(2, 2, 0.9);  // the current neuron itself is not a candidate
  EXPECT_EQ(attraction_command(grid_, centre_), (Cell{1, 3}));
}

TEST_F(HandSetGrid, GivenNeighbourActivities_WhenRepelling_ThenTheSmallestNonNegativeNeighbourIsChosen) {
  // all 8 neighbours: some negative (obstacles), the rest positive
  const double values[8] = {0.5, -0.8, 0.2, 0.7, -0.1, 0.05, 0.3, 0.6};
  const Cell cells[8] = {{3, 2}, {3, 3}, {2, 3}, {1, 3}, {1, 2}, {1, 1}, {2, 1}, {3, 1}};
  for (int k = 0; k < 8; ++k) set(cells[k].ix, cells[k].iy, values[k]);
  EXPECT_EQ(repulsion_command(grid_, centre_), (Cell{1, 1}));  // 0.05
}

TEST_F(HandSetGrid, GivenAZeroNeighbour_WhenRepelling_ThenZeroCountsAsNonNegative) {
  for (int ix = 1; ix <= 3; ++ix)
    for (int iy = 1; iy <= 3; ++iy) set(ix, iy, 0.3);
  set(2, 3, 0.0);
  set(1, 2, -0.2);
  EXPECT_EQ(repulsion_command(grid_, centre_), (Cell{2, 3}));
}

TEST_F(HandSetGrid, GivenEveryFreeNeighbourNegative_WhenRepelling_ThenTheLeastNegativeOneIsTheWayOut) {
  // inside the inhibited ring of an obstacle eq. (14) has no candidate
  for (int ix = 1; ix <= 3; ++ix)
    for (int iy = 1; iy <= 3; ++iy) set(ix, iy, -0.3);
  set(1, 3, -0.01);
  EXPECT_EQ(repulsion_command(grid_, centre_), (Cell{1, 3}));
}

TEST_F(HandSetGrid, GivenTheNeuronItCameFromIsTheLowest_WhenRepelling_ThenTheNextLowestIsChosen) {
  for (int ix = 1; ix <= 3; ++ix)
    for (int iy = 1; iy <= 3; ++iy) set(ix, iy, 0.5);
  set(2, 1, 0.1);  // where it came from: eq. (14) alone would send it back
  set(3, 2, 0.2);
  set(1, 2, -0.1);
  EXPECT_EQ(repulsion_command(grid_, centre_), (Cell{2, 1}));
  EXPECT_EQ(repulsion_command(grid_, centre_, Cell{2, 1}), (Cell{3, 2}));
}

TEST_F(HandSetGrid, GivenTheNeuronItCameFromIsTheOnlyCandidate_WhenRepelling_ThenItIsStillChosen) {
  wall_in();
  grid_.set_input(2, 1, 0.0);
  set(2, 1, 0.1);
  EXPECT_EQ(repulsion_command(grid_, centre_, Cell{2, 1}), (Cell{2, 1}));
}

TEST_F(HandSetGrid, GivenEveryNeighbourAnObstacle_WhenRepelling_ThenThereIsNoCommandNeuron) {
  wall_in();
  EXPECT_FALSE(repulsion_command(grid_, centre_).has_value());
  EXPECT_FALSE(attraction_command(grid_, centre_).has_value());
}

TEST_F(HandSetGrid, GivenTies_WhenPicking_ThenTheFirstInTheFixedOrderWins) {
  // all zero: the fixed order starts East
  EXPECT_EQ(attraction_command(grid_, centre_), (Cell{3, 2}));
  EXPECT_EQ(repulsion_command(grid_, centre_), (Cell{3, 2}));
}

TEST_F(HandSetGrid, GivenACornerCell_WhenPicking_ThenOnlyNeighboursOnTheMapAreCandidates) {
  set(1, 1, 0.5);
  EXPECT_EQ(attraction_command(grid_, Cell{0, 0}), (Cell{1, 1}));
  const auto r = repulsion_command(grid_, Cell{0, 0});
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(grid_.contains(r->ix, r->iy));
}

TEST_F(HandSetGrid, GivenNegativeNeighbours_WhenSummingTheObstacleTerm_ThenItIsTheSumOfTheirMagnitudes) {
  set(3, 2, -0.25);
  set(1, 1, -0.5);
  set(2, 3, 0.75);  // positive: not counted
  EXPECT_DOUBLE_EQ(neighbour_negative_activity(grid_, centre_), 0.75);
}

// The property: on settled landscapes with random obstacles, no command
// neuron is ever an obstacle neuron (input -E), wherever the robot stands.
TEST(CommandNeuronProperty, GivenRandomSettledLandscapes_WhenAnyFreeCellPicks_ThenTheCommandIsNeverAnObstacle) {
  int picks = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ShuntingGrid g(25, 25, ShuntingParams{});
    for (int ix = 0; ix < 25; ++ix)
      for (int iy = 0; iy < 25; ++iy) {
        const double r = u(rng);
        g.set_input(ix, iy, r < 0.03 ? kE : (r < 0.33 ? -kE : 0.0));
      }
    // partly settled and settled landscapes both
    for (const int steps : {10, 1000}) {
      g.integrate(0.01, steps);
      for (int ix = 0; ix < 25; ++ix)
        for (int iy = 0; iy < 25; ++iy) {
          if (g.input(ix, iy) < 0.0) continue;  // robots stand on free cells
          bool free_neighbour = false;
          for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
              if ((dx || dy) && g.contains(ix + dx, iy + dy) && g.input(ix + dx, iy + dy) >= 0.0) free_neighbour = true;
          if (!free_neighbour) continue;  // boxed in: see the next test
          for (const auto& pick : {attraction_command(g, Cell{ix, iy}), repulsion_command(g, Cell{ix, iy})}) {
            if (!pick) continue;
            ++picks;
            ASSERT_GE(g.input(pick->ix, pick->iy), 0.0)
                << "seed " << seed << " steps " << steps << " at " << ix << "," << iy << " picked obstacle "
                << pick->ix << "," << pick->iy;
          }
        }
    }
  }
  EXPECT_GT(picks, 10000);
}

TEST(CommandNeuronProperty, GivenEveryNeighbourIsAnObstacle_WhenAttracting_ThenNoObstacleNeuronIsChosen) {
  // a robot boxed in by obstacle neurons on all 8 sides (a passage narrower
  // than a cell): eq. (11) alone would pick the least negative obstacle
  ShuntingGrid g(5, 5, ShuntingParams{});
  for (int ix = 1; ix <= 3; ++ix)
    for (int iy = 1; iy <= 3; ++iy)
      if (ix != 2 || iy != 2) g.set_input(ix, iy, -kE);
  g.set_input(0, 0, kE);
  g.integrate(0.01, 500);
  const auto pick = attraction_command(g, Cell{2, 2});
  if (pick) {
    EXPECT_GE(g.input(pick->ix, pick->iy), 0.0) << "attraction chose obstacle neuron " << pick->ix << "," << pick->iy;
  }
  EXPECT_FALSE(repulsion_command(g, Cell{2, 2}).has_value());
}

}  // namespace
}  // namespace shoal::agent
