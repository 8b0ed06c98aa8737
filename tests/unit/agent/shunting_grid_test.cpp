// The BINN shunting grid, eq. (5)-(8): weights, bounds, the step rule, the
// equilibrium, global spread of positive and locality of negative activity.
#include "shoal/agent/shunting_grid.hpp"

#include <cfloat>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "binn_reference.hpp"

namespace shoal::agent {
namespace {

using test::max_activity;
using test::min_activity;
using test::reference_derivative;
using test::reference_equilibrium_residual;
using test::reference_inputs;

constexpr double kE = 70.0;  // paper: external input magnitude

/// The paper's parameters: A=15, B=D=1, mu=1, sigma=-0.5, L_n=1, r0=sqrt(2).
ShuntingParams paper_params() { return ShuntingParams{}; }

/// Fills a grid's inputs at random with +E (targets/threats), -E (obstacles) or 0.
void random_inputs(ShuntingGrid& g, std::mt19937_64& rng, double p_source, double p_obstacle) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int ix = 0; ix < g.width(); ++ix)
    for (int iy = 0; iy < g.height(); ++iy) {
      const double r = u(rng);
      g.set_input(ix, iy, r < p_source ? kE : (r < p_source + p_obstacle ? -kE : 0.0));
    }
}

void random_activity(ShuntingGrid& g, std::mt19937_64& rng) {
  const auto& p = g.params();
  std::uniform_real_distribution<double> u(-p.D, p.B);
  for (int ix = 0; ix < g.width(); ++ix)
    for (int iy = 0; iy < g.height(); ++iy) g.set_activity(ix, iy, u(rng));
}

TEST(LateralWeight, GivenPaperParams_WhenGridIsBuilt_ThenWeightsAreMuOverDistanceToThe8Neighbours) {
  // given the paper's mu = 1, L_n = 1, r0 = sqrt(2)
  const ShuntingGrid g(5, 5, paper_params());
  // then eq. (7): orthogonal neighbours at 1, diagonal ones at sqrt(2), both inside r0
  EXPECT_DOUBLE_EQ(g.weight_orthogonal(), 1.0);
  EXPECT_DOUBLE_EQ(g.weight_diagonal(), 1.0 / std::sqrt(2.0));
}

TEST(LateralWeight, GivenDistances_WhenWeighted_ThenZeroAtSelfAndBeyondR0) {
  const double r0 = std::sqrt(2.0);
  EXPECT_EQ(lateral_weight(0.0, 1.0, r0), 0.0);          // no self connection
  EXPECT_DOUBLE_EQ(lateral_weight(1.0, 2.0, r0), 2.0);   // mu / |kl|
  EXPECT_DOUBLE_EQ(lateral_weight(r0, 1.0, r0), 1.0 / r0);
  EXPECT_EQ(lateral_weight(2.0, 1.0, r0), 0.0);          // |kl| > r0
  EXPECT_EQ(lateral_weight(1.5, 1.0, r0), 0.0);
}

TEST(LateralWeight, GivenR0BelowTheDiagonal_WhenGridIsBuilt_ThenOnlyOrthogonalNeighboursConnect) {
  ShuntingParams p = paper_params();
  p.r0 = 1.2;
  const ShuntingGrid g(3, 3, p);
  EXPECT_DOUBLE_EQ(g.weight_orthogonal(), 1.0);
  EXPECT_EQ(g.weight_diagonal(), 0.0);
}

TEST(ShuntingGridConstruction, GivenBadShapesOrPositiveSigma_WhenBuilt_ThenItThrows) {
  ShuntingParams p = paper_params();
  EXPECT_THROW(ShuntingGrid(0, 5, p), std::invalid_argument);
  EXPECT_THROW(ShuntingGrid(5, -1, p), std::invalid_argument);
  p.sigma = 0.1;
  EXPECT_THROW(ShuntingGrid(5, 5, p), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Bounds: activity stays in [-D, B] for every dt, including huge ones.

class ShuntingBounds : public ::testing::TestWithParam<double> {};

TEST_P(ShuntingBounds, GivenPaperInputsAndRandomStart_WhenIntegrated_ThenActivityStaysWithinMinusDAndB) {
  const double dt = GetParam();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    // given a 30x30 grid with random +-E inputs and random activity in [-D, B]
    std::mt19937_64 rng(seed);
    ShuntingGrid g(30, 30, paper_params());
    random_inputs(g, rng, 0.05, 0.15);
    random_activity(g, rng);
    for (int k = 0; k < 300; ++k) {
      // when one step of length dt is taken
      g.step(dt);
      // then every neuron lies in [-D, B] and is a number
      ASSERT_GE(min_activity(g), -1.0) << "dt=" << dt << " seed=" << seed << " step=" << k;
      ASSERT_LE(max_activity(g), 1.0) << "dt=" << dt << " seed=" << seed << " step=" << k;
      ASSERT_TRUE(g.activity_array().isFinite().all()) << "dt=" << dt << " step=" << k;
    }
  }
}

TEST_P(ShuntingBounds, GivenAsymmetricBoundsAndStartAtTheBounds_WhenIntegrated_ThenActivityStaysWithinMinusDAndB) {
  const double dt = GetParam();
  // given B=2, D=0.5 (not the paper's, so a swapped B/D would show) and
  // activity starting exactly at the bounds
  ShuntingParams p = paper_params();
  p.B = 2.0;
  p.D = 0.5;
  p.sigma = -0.25;
  std::mt19937_64 rng(99);
  ShuntingGrid g(20, 20, p);
  random_inputs(g, rng, 0.1, 0.2);
  for (int ix = 0; ix < 20; ++ix)
    for (int iy = 0; iy < 20; ++iy) g.set_activity(ix, iy, (ix + iy) % 2 == 0 ? p.B : -p.D);
  for (int k = 0; k < 200; ++k) {
    g.step(dt);
    ASSERT_GE(min_activity(g), -p.D) << "dt=" << dt << " step=" << k;
    ASSERT_LE(max_activity(g), p.B) << "dt=" << dt << " step=" << k;
  }
}

INSTANTIATE_TEST_SUITE_P(ManyStepLengths, ShuntingBounds,
                         ::testing::Values(1e-4, 1e-3, 0.01, 0.0235, 0.1, 1.0, 10.0, 1e3, 1e6, 1e12),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return "dt_" + std::to_string(info.index);
                         });

// ---------------------------------------------------------------------------
// The step rule and eq. (6) itself, against the cell-by-cell reference.

TEST(ShuntingStep, GivenRandomState_WhenOneStepIsTaken_ThenItIsTheLinearlyImplicitUpdateOfEq6) {
  std::mt19937_64 rng(7);
  ShuntingParams p = paper_params();
  p.beta = 0.6;  // beta != 1 so a missing beta shows
  ShuntingGrid g(12, 9, p);  // not square, so a transposed stencil shows
  random_inputs(g, rng, 0.1, 0.2);
  random_activity(g, rng);
  const Eigen::ArrayXXd x0 = g.activity_array();
  const auto in = reference_inputs(g);
  const double dt = 0.037;
  // when
  g.step(dt);
  // then x1 = (x0 + dt (B S_e - D S_i)) / (1 + dt (A + S_e + S_i)) per cell
  for (int ix = 0; ix < 12; ++ix)
    for (int iy = 0; iy < 9; ++iy) {
      const double se = in.s_e(ix, iy), si = in.s_i(ix, iy);
      const double want = (x0(ix, iy) + dt * (p.B * se - p.D * si)) / (1.0 + dt * (p.A + se + si));
      EXPECT_NEAR(g.activity(ix, iy), want, 1e-14) << "cell " << ix << "," << iy;
    }
}

TEST(ShuntingStep, GivenSmallDt_WhenOneStepIsTaken_ThenTheChangeFollowsTheDerivativeOfEq6) {
  std::mt19937_64 rng(11);
  ShuntingGrid g(10, 10, paper_params());
  random_inputs(g, rng, 0.1, 0.2);
  random_activity(g, rng);
  const Eigen::ArrayXXd x0 = g.activity_array();
  const Eigen::ArrayXXd f = reference_derivative(g);
  const double dt = 1e-9;
  g.step(dt);
  const Eigen::ArrayXXd rate = (g.activity_array() - x0) / dt;
  // the update is the flow to first order: its error is ~ dt (A + S)|f| ~ 1e-9 * 85 * 170,
  // plus rounding ~ 1e-16 / dt
  EXPECT_LT((rate - f).abs().maxCoeff(), 1e-4);
  EXPECT_GT(f.abs().maxCoeff(), 1.0);  // the comparison is not trivially 0 = 0
}

// step() rectifies the input once and keeps it until the input changes, so a
// change between steps (set_input, clear_input, shift) must reach the next step.
// Paper parameters (B = D = beta = 1) and others take different code paths.
class ShuntingInputChange : public ::testing::TestWithParam<double> {};

TEST_P(ShuntingInputChange, GivenSteppedGrid_WhenTheInputChanges_ThenTheNextStepUsesTheNewInput) {
  std::mt19937_64 rng(19);
  ShuntingParams p = paper_params();
  p.beta = GetParam();
  ShuntingGrid g(11, 7, p);
  random_inputs(g, rng, 0.1, 0.2);
  random_activity(g, rng);
  g.integrate(0.02, 3);
  const double dt = 0.02;
  const auto expect_update_of_eq6 = [&](const char* after) {
    const Eigen::ArrayXXd x0 = g.activity_array();
    const auto in = reference_inputs(g);
    g.step(dt);
    for (int ix = 0; ix < g.width(); ++ix)
      for (int iy = 0; iy < g.height(); ++iy) {
        const double se = in.s_e(ix, iy), si = in.s_i(ix, iy);
        const double want = (x0(ix, iy) + dt * (p.B * se - p.D * si)) / (1.0 + dt * (p.A + se + si));
        ASSERT_NEAR(g.activity(ix, iy), want, 1e-14) << after << ", cell " << ix << "," << iy;
      }
  };
  // when / then
  g.set_input(5, 3, kE);
  g.set_input(0, 0, -kE);
  expect_update_of_eq6("set_input");
  g.clear_input();
  expect_update_of_eq6("clear_input");
  random_inputs(g, rng, 0.3, 0.3);
  expect_update_of_eq6("new inputs");
  g.shift(1, -1);
  expect_update_of_eq6("shift");
}

INSTANTIATE_TEST_SUITE_P(UnitAndOtherBeta, ShuntingInputChange, ::testing::Values(1.0, 0.6));

TEST(ShuntingStep, GivenIntegrate_WhenCalledWithN_ThenItEqualsNSingleSteps) {
  std::mt19937_64 rng(3);
  ShuntingGrid a(8, 8, paper_params());
  random_inputs(a, rng, 0.2, 0.2);
  ShuntingGrid b = a;
  a.integrate(0.05, 17);
  for (int k = 0; k < 17; ++k) b.step(0.05);
  EXPECT_TRUE((a.activity_array() == b.activity_array()).all());
}

// ---------------------------------------------------------------------------
// Equilibrium x = (B S_e - D S_i) / (A + S_e + S_i).

TEST(ShuntingEquilibrium, GivenSourcesAndObstacles_WhenSettled_ThenEveryNeuronSatisfiesTheEquilibriumFormulaTo1e9) {
  for (const double dt : {0.01, 0.5, 1e6}) {
    // given a 70x70 map with a few sources and many obstacles
    std::mt19937_64 rng(2024);
    ShuntingGrid g(70, 70, paper_params());
    random_inputs(g, rng, 0.002, 0.05);
    // when it is integrated until it stops changing
    const int steps = dt < 0.1 ? 20000 : 2000;
    g.integrate(dt, steps);
    // then the independent reference residual, and the grid's own, are < 1e-9
    EXPECT_LT(reference_equilibrium_residual(g), 1e-9) << "dt=" << dt;
    EXPECT_LT(g.equilibrium_residual(), 1e-9) << "dt=" << dt;
  }
}

TEST(ShuntingEquilibrium, GivenOneIsolatedSource_WhenSettled_ThenItsActivityIsNearEOverAPlusE) {
  // a lone source with no lateral help would settle at B E / (A + E) = 70/85;
  // its neighbours feed it a little positive activity back, so it is a bit above
  ShuntingGrid g(21, 21, paper_params());
  g.set_input(10, 10, kE);
  g.integrate(1e3, 500);
  const double lone = kE / (15.0 + kE);
  EXPECT_GT(g.activity(10, 10), lone);
  EXPECT_LT(g.activity(10, 10), lone + 0.01);
}

// ---------------------------------------------------------------------------
// Positive activity spreads over the whole grid; negative stays local (sigma).

TEST(ShuntingSpread, GivenOneSourceAtACornerOf70x70_WhenSettled_ThenTheFarCornerIsPositiveFiniteAndNotDenormal) {
  // given the paper's 70x70 map with one source at (0, 0)
  ShuntingGrid g(70, 70, paper_params());
  g.set_input(0, 0, kE);
  // when settled (huge dt: each step is a Jacobi sweep of the equilibrium)
  g.integrate(1e3, 3000);
  ASSERT_LT(reference_equilibrium_residual(g), 1e-12);
  // then every neuron, the far corner included, is positive and finite
  const double far = g.activity(69, 69);
  EXPECT_GT(far, 0.0);
  EXPECT_TRUE(std::isfinite(far));
  EXPECT_LT(far, static_cast<double>(FLT_MIN)) << "the far corner would underflow in float";
  for (int ix = 0; ix < 70; ++ix)
    for (int iy = 0; iy < 70; ++iy) {
      const double x = g.activity(ix, iy);
      ASSERT_GT(x, 0.0) << ix << "," << iy;
      // and none of it is in the denormal range
      ASSERT_GE(std::abs(x), ShuntingGrid::kFlushBelow) << ix << "," << iy;
      ASSERT_NE(std::fpclassify(x), FP_SUBNORMAL) << ix << "," << iy;
    }
  // and activity falls monotonically away from the source along the diagonal
  for (int k = 1; k < 70; ++k) ASSERT_LT(g.activity(k, k), g.activity(k - 1, k - 1)) << k;
}

TEST(ShuntingSpread, GivenOneObstacle_WhenSettled_ThenNegativeActivityReachesOnlyItsImmediateRing) {
  // given one obstacle (I = -E) in the middle of a 21x21 map, no sources
  ShuntingGrid g(21, 21, paper_params());
  g.set_input(10, 10, -kE);
  // when settled
  g.integrate(1e3, 500);
  // then the obstacle neuron is strongly negative (below sigma, so it inhibits)
  EXPECT_LT(g.activity(10, 10), -0.5);
  EXPECT_NEAR(g.activity(10, 10), -kE / (15.0 + kE), 1e-12);
  for (int ix = 0; ix < 21; ++ix)
    for (int iy = 0; iy < 21; ++iy) {
      const int ring = std::max(std::abs(ix - 10), std::abs(iy - 10));
      const double x = g.activity(ix, iy);
      if (ring == 1) {
        // its ring is negative but above sigma, so it passes nothing on
        EXPECT_LT(x, 0.0) << ix << "," << iy;
        EXPECT_GT(x, -0.5) << ix << "," << iy;
      } else if (ring >= 2) {
        EXPECT_EQ(x, 0.0) << ix << "," << iy;
      }
    }
}

TEST(ShuntingSpread, GivenSigmaZero_WhenOneObstacleSettles_ThenNegativeActivityGoesBeyondTheRing) {
  // contrast: with sigma = 0 every negative neuron inhibits its neighbours,
  // so the threshold sigma = -0.5 is what keeps the previous test local
  ShuntingParams p = paper_params();
  p.sigma = 0.0;
  ShuntingGrid g(21, 21, p);
  g.set_input(10, 10, -kE);
  g.integrate(1e3, 500);
  EXPECT_LT(g.activity(12, 10), 0.0);
  EXPECT_LT(g.activity(10, 13), 0.0);
}

TEST(ShuntingSpread, GivenASourceBehindAWallWithAGap_WhenSettled_ThenPositiveActivityReachesTheOtherSideThroughIt) {
  // a wall at ix = 10 with a three-cell gap at iy = 0..2; the source is on the left
  ShuntingGrid g(21, 21, paper_params());
  for (int iy = 3; iy < 21; ++iy) g.set_input(10, iy, -kE);
  g.set_input(2, 10, kE);
  g.integrate(1e3, 2000);
  EXPECT_GT(g.activity(18, 10), 0.0);
  for (int iy = 3; iy < 21; ++iy) EXPECT_LT(g.activity(10, iy), 0.0) << iy;
}

TEST(ShuntingSpread, GivenAWallWithAOneCellGap_WhenSettled_ThenTheInhibitedRingClosesTheGap) {
  // a property of eq. (6), not of the code: the gap cell and its neighbours
  // sit in the negative ring of the wall, and [x]+ = 0 passes no excitation,
  // so a passage one cell wide is closed to positive activity
  ShuntingGrid g(21, 21, paper_params());
  for (int iy = 1; iy < 21; ++iy) g.set_input(10, iy, -kE);
  g.set_input(2, 10, kE);
  g.integrate(1e3, 2000);
  EXPECT_LT(g.activity(10, 0), 0.0);
  EXPECT_EQ(g.activity(18, 10), 0.0);
}

TEST(ShuntingFlush, GivenActivityDecayingWithoutInput_WhenIntegratedLong_ThenItNeverTurnsDenormalAndEndsAtZero) {
  ShuntingGrid g(6, 6, paper_params());
  for (int ix = 0; ix < 6; ++ix)
    for (int iy = 0; iy < 6; ++iy) g.set_activity(ix, iy, (ix + iy) % 2 ? 1.0 : -1.0);
  for (int k = 0; k < 4000; ++k) {
    g.step(0.05);
    const Eigen::ArrayXXd a = g.activity_array();
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      ASSERT_NE(std::fpclassify(a(i)), FP_SUBNORMAL) << "step " << k;
      ASSERT_TRUE(a(i) == 0.0 || std::abs(a(i)) >= ShuntingGrid::kFlushBelow) << "step " << k;
    }
  }
  EXPECT_TRUE((g.activity_array() == 0.0).all());
}

// ---------------------------------------------------------------------------
// Recentring support.

TEST(ShuntingShift, GivenActivity_WhenShiftedByDxDy_ThenEachValueMovesAndNewCellsAreZeroAndInputsCleared) {
  ShuntingGrid g(5, 4, paper_params());
  for (int ix = 0; ix < 5; ++ix)
    for (int iy = 0; iy < 4; ++iy) g.set_activity(ix, iy, 0.01 * (10 * ix + iy + 1));
  g.set_input(1, 1, kE);
  g.shift(2, -1);  // the value at (ix, iy) moves to (ix - 2, iy + 1)
  for (int ix = 0; ix < 5; ++ix)
    for (int iy = 0; iy < 4; ++iy) {
      const int sx = ix + 2, sy = iy - 1;
      const double want = (sx >= 0 && sx < 5 && sy >= 0 && sy < 4) ? 0.01 * (10 * sx + sy + 1) : 0.0;
      EXPECT_DOUBLE_EQ(g.activity(ix, iy), want) << ix << "," << iy;
      EXPECT_EQ(g.input(ix, iy), 0.0);
    }
}

TEST(ShuntingShift, GivenAShiftLargerThanTheGrid_WhenShifted_ThenEverythingIsZero) {
  ShuntingGrid g(3, 3, paper_params());
  g.set_activity(1, 1, 0.5);
  g.shift(-7, 0);
  EXPECT_TRUE((g.activity_array() == 0.0).all());
}

}  // namespace
}  // namespace shoal::agent
