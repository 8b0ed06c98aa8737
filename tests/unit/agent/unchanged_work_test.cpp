// Work skipped because its inputs did not change: whatever was kept must be
// what computing afresh gives, and a change of any input must be seen.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "shoal/agent/neural_map.hpp"
#include "shoal/agent/safe_ground.hpp"
#include "shoal/agent/shunting_grid.hpp"

namespace shoal::agent {
namespace {

std::vector<Cell> fresh_cells(const NeuralMap& map, const Arena& arena, const std::vector<SensedThreat>& threats,
                              const SafeGroundParams& params) {
  SafeGround sg;
  sg.update(map, arena, threats, params);
  return sg.cells();
}

TEST(SafeGroundReuse, GivenOneSafeGroundUpdatedWithChangingInputs_WhenCompared_ThenEachUpdateEqualsAFreshOne) {
  const Arena arena{70.0, 70.0};
  const NeuralMap map = NeuralMap::covering(arena, ShuntingParams{});
  const std::vector<SensedThreat> one{{15.0, 15.0}}, moved{{15.5, 15.0}}, two{{15.0, 15.0}, {60.0, 10.0}};
  const SafeGroundParams wanted{35.0, 8.0, 0.9}, farther{40.0, 8.0, 0.9}, wider{35.0, 10.0, 0.9};
  struct Case {
    const std::vector<SensedThreat>* threats;
    SafeGroundParams params;
  };
  const std::vector<Case> sequence{{&one, wanted},   {&one, wanted}, {&moved, wanted}, {&one, wanted},
                                   {&two, wanted},   {&one, wanted}, {&one, farther},  {&one, wider},
                                   {&one, wanted},   {&two, wider},  {&two, wider}};
  SafeGround kept;
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    const Case& c = sequence[k];
    kept.update(map, arena, *c.threats, c.params);
    EXPECT_EQ(kept.cells(), fresh_cells(map, arena, *c.threats, c.params)) << "update " << k;
  }
  // the farther distance leaves fewer cells: the sequence did change the answer
  EXPECT_LT(fresh_cells(map, arena, one, farther).size(), fresh_cells(map, arena, one, wanted).size());
}

TEST(SafeGroundReuse, GivenAnotherArenaOrMap_WhenUpdated_ThenTheCellsAreThoseOfTheNewOne) {
  const Arena big{70.0, 70.0}, small{50.0, 50.0};
  const NeuralMap big_map = NeuralMap::covering(big, ShuntingParams{});
  const NeuralMap small_map = NeuralMap::covering(small, ShuntingParams{});
  const std::vector<SensedThreat> threats{{25.0, 25.0}};
  const SafeGroundParams params{35.0, 8.0, 0.9};
  SafeGround kept;
  kept.update(big_map, big, threats, params);
  kept.update(small_map, small, threats, params);
  EXPECT_EQ(kept.cells(), fresh_cells(small_map, small, threats, params));
  EXPECT_NE(kept.cells(), fresh_cells(big_map, big, threats, params));
}

// ---- ShuntingGrid: a large map computes only the cells that can change ----------

/// Every cell of every step, as one plain loop: the floating-point operations
/// of ShuntingGrid::step in the same order, nothing skipped.
class EveryCell {
 public:
  EveryCell(int w, int h, const ShuntingParams& p)
      : w_(w), h_(h), p_(p), x_((w + 2) * (h + 2), 0.0), next_(x_), in_(w * h, 0.0) {
    wo_ = lateral_weight(p.cell_size, p.mu, p.r0);
    wd_ = lateral_weight(p.cell_size * std::sqrt(2.0), p.mu, p.r0);
  }
  double& x(int ix, int iy) { return x_[(iy + 1) * (w_ + 2) + ix + 1]; }
  double& input(int ix, int iy) { return in_[iy * w_ + ix]; }
  void step(double dt) {
    const auto pos = [&](int ix, int iy) { return std::max(x(ix, iy), 0.0); };
    const auto neg = [&](int ix, int iy) { return std::max(p_.sigma - x(ix, iy), 0.0); };
    for (int iy = 0; iy < h_; ++iy) {
      for (int ix = 0; ix < w_; ++ix) {
        double se = wo_ * (((pos(ix - 1, iy) + pos(ix + 1, iy)) + pos(ix, iy - 1)) + pos(ix, iy + 1));
        double si = wo_ * (((neg(ix - 1, iy) + neg(ix + 1, iy)) + neg(ix, iy - 1)) + neg(ix, iy + 1));
        se = se + wd_ * (((pos(ix - 1, iy - 1) + pos(ix + 1, iy - 1)) + pos(ix - 1, iy + 1)) + pos(ix + 1, iy + 1));
        si = si + wd_ * (((neg(ix - 1, iy - 1) + neg(ix + 1, iy - 1)) + neg(ix - 1, iy + 1)) + neg(ix + 1, iy + 1));
        const double in = input(ix, iy);
        se = se + std::max(in, 0.0);
        si = si + std::max(-in, 0.0);
        const double v = (x(ix, iy) + dt * (se - si)) / (1.0 + dt * ((p_.A + se) + si));
        next_[(iy + 1) * (w_ + 2) + ix + 1] = std::abs(v) < ShuntingGrid::kFlushBelow ? 0.0 : v;
      }
    }
    std::swap(x_, next_);
  }

 private:
  int w_, h_;
  ShuntingParams p_;
  double wo_ = 0.0, wd_ = 0.0;
  std::vector<double> x_, next_, in_;
};

int differing_cells(const ShuntingGrid& g, EveryCell& r) {
  int bad = 0;
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      const double a = g.activity(ix, iy), b = r.x(ix, iy);
      if (std::memcmp(&a, &b, sizeof a) != 0) ++bad;
    }
  }
  return bad;
}

TEST(ShuntingChangedCells, GivenALargeMapWithStaticAndMovingInputs_WhenIntegrated_ThenEveryCellIsBitIdenticalToComputingAll) {
  // 48 x 40 cells (more than kTrackChangesAbove): a static target and wall,
  // a body that moves by a cell every control step, one that comes and goes
  constexpr int w = 48, h = 40;
  static_assert(w * h > ShuntingGrid::kTrackChangesAbove);
  const ShuntingParams p;
  ShuntingGrid g(w, h, p);
  EveryCell r(w, h, p);
  const auto both = [&](int ix, int iy, double v) {
    g.set_input(ix, iy, v);
    r.input(ix, iy) = v;
  };
  for (int control = 0; control < 80; ++control) {
    g.clear_input();
    for (int ix = 0; ix < w; ++ix)
      for (int iy = 0; iy < h; ++iy) r.input(ix, iy) = 0.0;
    both(40, 30, 70.0);
    for (int iy = 5; iy < 25; ++iy) both(20, iy, -70.0);
    both(5 + control % 30, 10, -70.0);
    if (control % 7 < 3) both(30, 5, -70.0);
    const int steps = control == 0 ? 200 : 10;  // a long first settling, as the Escape map
    for (int k = 0; k < steps; ++k) {
      g.step(0.01);
      r.step(0.01);
    }
    ASSERT_EQ(differing_cells(g, r), 0) << "control step " << control;
  }
  // the activity did develop: the target's side is positive, the wall's ring negative
  EXPECT_GT(g.activity(44, 30), 0.0);
  EXPECT_LT(g.activity(21, 15), 0.0);
}

TEST(ShuntingChangedCells, GivenActivitySetOrAnotherDt_WhenIntegratedOn_ThenItStaysBitIdenticalToComputingAll) {
  constexpr int w = 40, h = 40;
  const ShuntingParams p;
  ShuntingGrid g(w, h, p);
  EveryCell r(w, h, p);
  g.set_input(10, 10, 70.0);
  r.input(10, 10) = 70.0;
  for (int k = 0; k < 400; ++k) {
    g.step(0.01);
    r.step(0.01);
  }
  // far from the input the activity is settled; set a cell there and go on
  g.set_activity(35, 35, 0.5);
  r.x(35, 35) = 0.5;
  for (int k = 0; k < 20; ++k) {
    g.step(0.01);
    r.step(0.01);
  }
  ASSERT_EQ(differing_cells(g, r), 0);
  // another step length changes every cell's result, settled or not
  for (int k = 0; k < 20; ++k) {
    g.step(0.02);
    r.step(0.02);
  }
  EXPECT_EQ(differing_cells(g, r), 0);
}

// ---- ShuntingParams::single_precision (binn.float_local_maps) ---------------------

/// A 17 x 17 local map's control steps: the robot's followed robot (+E) and
/// bodies (-E) move a cell every control step; @return the map afterwards.
ShuntingGrid local_map_run(bool single, int controls) {
  ShuntingParams p;
  p.single_precision = single;
  ShuntingGrid g(17, 17, p);
  for (int k = 0; k < controls; ++k) {
    g.clear_input();
    g.set_input(3 + k % 10, 12, 70.0);
    g.set_input(10, 4 + k % 8, -70.0);
    g.set_input(11, 4 + k % 8, -70.0);
    for (int ix = 0; ix < 17; ++ix) g.set_input(ix, 0, -70.0);  // a wall
    g.integrate(0.01, 10);
  }
  return g;
}

TEST(ShuntingFloat, GivenA17x17LocalMap_WhenIntegratedInFloat_ThenItAgreesWithDoubleTo1e5Relative) {
  const ShuntingGrid d = local_map_run(false, 60), f = local_map_run(true, 60);
  double worst = 0.0, smallest = 1.0;
  for (int iy = 0; iy < 17; ++iy) {
    for (int ix = 0; ix < 17; ++ix) {
      const double a = d.activity(ix, iy), b = f.activity(ix, iy);
      ASSERT_NE(a, 0.0) << ix << "," << iy;  // every cell has activity: none flushed in float
      smallest = std::min(smallest, std::abs(a));
      worst = std::max(worst, std::abs(a - b) / std::abs(a));
    }
  }
  // float carries 24 bits (6e-8); 600 steps of rounding stay within 1e-5 of double everywhere,
  // down to the faintest cell of the map
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(worst, 0.0);        // it is float: not the double result
  EXPECT_LT(smallest, 1e-10);   // the map spans many orders of magnitude, and float held them
}

TEST(ShuntingFloat, GivenTheSameMapIntegratedByStepsOrAllAtOnce_ThenTheResultsAreBitIdentical) {
  ShuntingParams p;
  p.single_precision = true;
  ShuntingGrid a(17, 17, p), b(17, 17, p);
  for (auto* g : {&a, &b}) {
    g->set_input(4, 4, 70.0);
    g->set_input(12, 9, -70.0);
  }
  a.integrate(0.01, 50);
  for (int k = 0; k < 50; ++k) b.step(0.01);
  for (int iy = 0; iy < 17; ++iy)
    for (int ix = 0; ix < 17; ++ix) EXPECT_EQ(a.activity(ix, iy), b.activity(ix, iy)) << ix << "," << iy;
}

TEST(ShuntingFloat, GivenTheArenaMap_WhenSinglePrecisionIsAsked_ThenItStaysDoubleAndReachesAcrossIt) {
  // 70 x 70: the activity falls to about 1e-71 across it, beyond float's range
  ShuntingParams p;
  p.single_precision = true;
  ShuntingGrid f(70, 70, p), d(70, 70, ShuntingParams{});
  f.set_input(0, 0, 70.0);
  d.set_input(0, 0, 70.0);
  f.integrate(0.01, 3000);
  d.integrate(0.01, 3000);
  EXPECT_GT(f.activity(69, 69), 0.0);
  EXPECT_LT(f.activity(69, 69), 1e-38);  // below float's smallest normal: double held it
  EXPECT_EQ(f.activity(69, 69), d.activity(69, 69));
}

}  // namespace
}  // namespace shoal::agent
