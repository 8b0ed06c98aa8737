// A BINN placed in the world: the shared lattice, robot-centred maps that
// recentre by whole cells, and how inputs are stamped.
#include "shoal/agent/neural_map.hpp"

#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>

namespace shoal::agent {
namespace {

TEST(NeuralMap, GivenA70x70Arena_WhenCovered_ThenTheMapHas70x70CellsAnchoredAtTheOrigin) {
  const NeuralMap m = NeuralMap::covering(Arena{70.0, 70.0}, ShuntingParams{});
  EXPECT_EQ(m.grid().width(), 70);
  EXPECT_EQ(m.grid().height(), 70);
  EXPECT_EQ(m.first_cell(), (Cell{0, 0}));
  EXPECT_EQ(m.position(Cell{0, 0}), Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(m.position(Cell{69, 3}), Eigen::Vector2d(69.5, 3.5));
}

TEST(NeuralMap, GivenANonIntegerArena_WhenCovered_ThenTheMapRoundsUpToCoverIt) {
  const NeuralMap m = NeuralMap::covering(Arena{10.2, 7.0}, ShuntingParams{});
  EXPECT_EQ(m.grid().width(), 11);
  EXPECT_EQ(m.grid().height(), 7);
}

TEST(NeuralMap, GivenWorldPositions_WhenLookedUp_ThenTheCellHoldsThemAndOffMapGivesNone) {
  const NeuralMap m = NeuralMap::covering(Arena{10.0, 10.0}, ShuntingParams{});
  EXPECT_EQ(m.cell_at(3.99, 0.0), (Cell{3, 0}));
  EXPECT_EQ(m.cell_at(4.0, 9.5), (Cell{4, 9}));
  EXPECT_FALSE(m.cell_at(-0.01, 5.0).has_value());
  EXPECT_FALSE(m.cell_at(5.0, 10.0).has_value());
}

TEST(NeuralMap, GivenALocalSize_WhenCentred_ThenTheRobotsCellIsTheMiddleOne) {
  const NeuralMap m = NeuralMap::centred(17, 30.2, 12.9, ShuntingParams{});
  EXPECT_EQ(m.grid().width(), 17);
  EXPECT_EQ(m.cell_at(30.2, 12.9), (Cell{8, 8}));
  EXPECT_EQ(m.position(Cell{8, 8}), Eigen::Vector2d(30.5, 12.5));
}

TEST(NeuralMap, GivenAnEvenOrTinyLocalSize_WhenCentred_ThenItThrows) {
  EXPECT_THROW(NeuralMap::centred(16, 1.0, 1.0, ShuntingParams{}), std::invalid_argument);
  EXPECT_THROW(NeuralMap::centred(1, 1.0, 1.0, ShuntingParams{}), std::invalid_argument);
}

TEST(NeuralMap, GivenActivityOnACentredMap_WhenTheRobotMovesAndTheMapRecentres_ThenEachNeuronKeepsItsWorldPlace) {
  NeuralMap m = NeuralMap::centred(9, 20.5, 20.5, ShuntingParams{});
  const auto c = m.cell_at(22.5, 19.5);
  ASSERT_TRUE(c.has_value());
  m.grid().set_activity(c->ix, c->iy, 0.7);
  // when the robot moves 1.2 m right and 2 m up
  m.recentre(21.7, 22.5);
  // then the robot is in the middle again and the neuron at (22.5, 19.5) kept its value
  EXPECT_EQ(m.cell_at(21.7, 22.5), (Cell{4, 4}));
  const auto moved = m.cell_at(22.5, 19.5);
  ASSERT_TRUE(moved.has_value());
  EXPECT_EQ(m.grid().activity(moved->ix, moved->iy), 0.7);
  EXPECT_EQ(m.position(*moved), Eigen::Vector2d(22.5, 19.5));
}

TEST(NeuralMap, GivenADisk_WhenStamped_ThenExactlyTheCellsItsOpenDiskMeetsGetTheInput) {
  NeuralMap m = NeuralMap::covering(Arena{10.0, 10.0}, ShuntingParams{});
  // a disk of radius 1 centred on the lattice point (5, 5) meets the four
  // cells that share that corner; the next cells out only touch its edge at
  // distance exactly 1, which is not meeting the open disk
  m.set_disk_input(5.0, 5.0, 1.0, -70.0);
  int stamped = 0;
  for (int ix = 0; ix < 10; ++ix)
    for (int iy = 0; iy < 10; ++iy)
      if (m.grid().input(ix, iy) != 0.0) ++stamped;
  EXPECT_EQ(stamped, 4);  // (4,4), (5,4), (4,5), (5,5): the cells at x,y in [4,6)
  EXPECT_EQ(m.grid().input(4, 4), -70.0);
  EXPECT_EQ(m.grid().input(5, 5), -70.0);
  EXPECT_EQ(m.grid().input(6, 5), 0.0);  // touches the disk at one point only
}

TEST(NeuralMap, GivenATinyDisk_WhenStamped_ThenTheCellHoldingItsCentreGetsTheInput) {
  NeuralMap m = NeuralMap::covering(Arena{10.0, 10.0}, ShuntingParams{});
  m.set_disk_input(3.5, 7.5, 0.1, -70.0);
  EXPECT_EQ(m.grid().input(3, 7), -70.0);
  EXPECT_EQ(m.grid().input(2, 7), 0.0);
}

TEST(NeuralMap, GivenACentredMapOverlappingTheWall_WhenOutsideIsStamped_ThenOnlyCellsOutsideTheArenaGetIt) {
  NeuralMap m = NeuralMap::centred(5, 0.5, 5.5, ShuntingParams{});  // cells -2..2 in x
  m.set_outside_input(Arena{10.0, 10.0}, -70.0);
  for (int ix = 0; ix < 5; ++ix)
    for (int iy = 0; iy < 5; ++iy) {
      const bool outside = m.position(Cell{ix, iy}).x() < 0.0;
      EXPECT_EQ(m.grid().input(ix, iy), outside ? -70.0 : 0.0) << ix << "," << iy;
    }
}

// Reference: the cells (1 m squares [ix, ix+1) x [iy, iy+1)) holding a point of
// the segment, found by sampling it far finer than a cell.
std::set<std::pair<int, int>> sampled_cells(double x0, double y0, double x1, double y1, int width, int height) {
  std::set<std::pair<int, int>> out;
  const int n = 200000;
  for (int k = 0; k <= n; ++k) {
    const double x = x0 + (x1 - x0) * k / n, y = y0 + (y1 - y0) * k / n;
    const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
    if (ix >= 0 && iy >= 0 && ix < width && iy < height) out.insert({ix, iy});
  }
  return out;
}

std::set<std::pair<int, int>> stamped_cells(const NeuralMap& m) {
  std::set<std::pair<int, int>> out;
  for (int ix = 0; ix < m.grid().width(); ++ix)
    for (int iy = 0; iy < m.grid().height(); ++iy)
      if (m.grid().input(ix, iy) != 0.0) out.insert({ix, iy});
  return out;
}

TEST(NeuralMap, GivenASegment_WhenStamped_ThenExactlyTheCellsWhoseSquareItMeetsGetTheInput) {
  // a diagonal through the interior: the cells it passes through (a 4-connected chain)
  NeuralMap m = NeuralMap::covering(Arena{10.0, 10.0}, ShuntingParams{});
  m.set_segment_input(1.3, 1.2, 4.7, 3.1, -70.0);
  EXPECT_EQ(stamped_cells(m), sampled_cells(1.3, 1.2, 4.7, 3.1, 10, 10));
  EXPECT_EQ(m.grid().input(1, 1), -70.0);
  EXPECT_EQ(m.grid().input(4, 3), -70.0);
}

TEST(NeuralMap, GivenSegmentsAlongCellLines_WhenStamped_ThenTheCellOnTheUpperSideHoldsThem) {
  // a box edge at x = 4 from y = 2 to y = 5: column 4 (squares are [4, 5)), rows 2 to 5
  // (the end y = 5 lies in row 5), as lattice_cell assigns the points
  NeuralMap m = NeuralMap::covering(Arena{10.0, 10.0}, ShuntingParams{});
  m.set_segment_input(4.0, 2.0, 4.0, 5.0, -70.0);
  std::set<std::pair<int, int>> want;
  for (int iy = 2; iy <= 5; ++iy) want.insert({4, iy});
  EXPECT_EQ(stamped_cells(m), want);
  // the closed outline of the box [2, 5] x [1, 3]: a ring with no gap, 4 x 3 cells round
  NeuralMap ring = NeuralMap::covering(Arena{10.0, 10.0}, ShuntingParams{});
  ring.set_segment_input(2, 1, 5, 1, -1.0);
  ring.set_segment_input(5, 1, 5, 3, -1.0);
  ring.set_segment_input(5, 3, 2, 3, -1.0);
  ring.set_segment_input(2, 3, 2, 1, -1.0);
  std::set<std::pair<int, int>> outline;
  for (int ix = 2; ix <= 5; ++ix)
    for (int iy = 1; iy <= 3; ++iy)
      if (ix == 2 || ix == 5 || iy == 1 || iy == 3) outline.insert({ix, iy});
  EXPECT_EQ(stamped_cells(ring), outline);
}

TEST(NeuralMap, GivenRandomSegmentsOnACentredMap_WhenStamped_ThenTheyMatchASampledReferenceAndStayOnTheMap) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 40; ++k) {
    NeuralMap m = NeuralMap::centred(9, 20.5, 20.5, ShuntingParams{});  // lattice cells 16..24
    const double x0 = 12.0 + 17.0 * u(rng), y0 = 12.0 + 17.0 * u(rng);
    const double x1 = 12.0 + 17.0 * u(rng), y1 = 12.0 + 17.0 * u(rng);
    m.set_segment_input(x0, y0, x1, y1, -1.0);
    std::set<std::pair<int, int>> want;
    for (const auto& [gx, gy] : sampled_cells(x0, y0, x1, y1, 70, 70)) {
      if (gx >= 16 && gx <= 24 && gy >= 16 && gy <= 24) want.insert({gx - 16, gy - 16});
    }
    ASSERT_EQ(stamped_cells(m), want) << x0 << "," << y0 << " " << x1 << "," << y1;
  }
  // nothing happens for a segment off the map or with a non-finite end
  NeuralMap m = NeuralMap::centred(9, 20.5, 20.5, ShuntingParams{});
  m.set_segment_input(50.0, 50.0, 60.0, 52.0, -1.0);
  m.set_segment_input(20.0, 20.0, NAN, 21.0, -1.0);
  m.set_segment_input(-1e300, 20.0, 1e300, 20.0, 0.0);
  EXPECT_TRUE(stamped_cells(m).empty());
}

}  // namespace
}  // namespace shoal::agent
