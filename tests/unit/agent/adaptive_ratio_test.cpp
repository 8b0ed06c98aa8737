// The self-adaptive ratio (eq. 25, Algorithm 1) and the speed map (eq. 26).
#include "shoal/agent/adaptive_ratio.hpp"
#include "shoal/agent/speed_law.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace shoal::agent {
namespace {

constexpr double kRd = 3.0;
constexpr double kU = 0.02;

double next(RatioRule rule, double alpha, double avr, double neg) {
  return next_alpha_attraction(rule, alpha, RatioInputs{avr, neg}, kRd, kU, 0.3);
}

TEST(AdaptiveRatio, GivenNeighboursFartherThanRd_WhenAdapting_ThenAlphaARisesByU) {
  EXPECT_DOUBLE_EQ(next(RatioRule::Neurodynamic, 0.5, 3.5, 0.0), 0.52);
}

TEST(AdaptiveRatio, GivenNeighboursCloserThanRd_WhenAdapting_ThenAlphaAFallsByU) {
  EXPECT_DOUBLE_EQ(next(RatioRule::Neurodynamic, 0.5, 2.0, 0.0), 0.48);
}

TEST(AdaptiveRatio, GivenAverageExactlyRd_WhenAdapting_ThenAlphaAFalls) {
  // eq. (25): +U only when Avr + sum[x]- > R_d strictly
  EXPECT_DOUBLE_EQ(next(RatioRule::Neurodynamic, 0.5, kRd, 0.0), 0.48);
}

TEST(AdaptiveRatio, GivenCloseNeighboursButNegativeActivityNearby_WhenAdapting_ThenTheObstacleTermRaisesAlphaA) {
  // near an obstacle, attraction wins so the swarm stays connected
  EXPECT_DOUBLE_EQ(next(RatioRule::Neurodynamic, 0.5, 2.0, 1.5), 0.52);
}

TEST(AdaptiveRatio, GivenTheDistanceOnlyRule_WhenNegativeActivityIsPresent_ThenItIsIgnored) {
  EXPECT_DOUBLE_EQ(next(RatioRule::DistanceOnly, 0.5, 2.0, 1.5), 0.48);
  EXPECT_DOUBLE_EQ(next(RatioRule::DistanceOnly, 0.5, 3.1, 0.0), 0.52);
}

TEST(AdaptiveRatio, GivenTheFixedRule_WhenAdapting_ThenAlphaAIsTheFixedValue) {
  EXPECT_DOUBLE_EQ(next(RatioRule::Fixed, 0.9, 10.0, 5.0), 0.3);
}

TEST(AdaptiveRatio, GivenRepeatedStrides_WhenAdapting_ThenAlphaASaturatesAtExactlyZeroAndOne) {
  double a = 0.5;
  for (int k = 0; k < 100; ++k) a = next(RatioRule::Neurodynamic, a, 9.0, 0.0);
  EXPECT_EQ(a, 1.0);
  for (int k = 0; k < 100; ++k) a = next(RatioRule::Neurodynamic, a, 0.0, 0.0);
  EXPECT_EQ(a, 0.0);
}

TEST(AdaptiveRatio, GivenLongRandomInputSequences_WhenAdapting_ThenAlphaAAndAlphaRStayInZeroOneAndSumToOne) {
  for (const RatioRule rule : {RatioRule::Neurodynamic, RatioRule::DistanceOnly}) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> avr(0.0, 8.0), neg(0.0, 3.0), stride(0.0, 0.3);
    double a = 0.5;
    for (int k = 0; k < 100000; ++k) {
      a = next_alpha_attraction(rule, a, RatioInputs{avr(rng), neg(rng) * (k % 3 == 0)}, kRd, stride(rng), 0.5);
      const double alpha_R = 1.0 - a;
      ASSERT_GE(a, 0.0);
      ASSERT_LE(a, 1.0);
      ASSERT_GE(alpha_R, 0.0);
      ASSERT_LE(alpha_R, 1.0);
      ASSERT_EQ(a + alpha_R, 1.0);
    }
  }
}

TEST(SpeedFromForce, GivenZeroForce_WhenMapped_ThenSpeedIsZero) { EXPECT_EQ(speed_from_force(0.0, 1.4), 0.0); }

TEST(SpeedFromForce, GivenUnitForce_WhenMapped_ThenSpeedIsHalfOfVmax) {
  EXPECT_DOUBLE_EQ(speed_from_force(1.0, 1.4), 0.7);  // atan(1) * 2/pi = 1/2
}

TEST(SpeedFromForce, GivenAnyForceAControllerCanProduce_WhenMapped_ThenSpeedIsInZeroVmaxAndNonDecreasing) {
  // a controller's |F| is at most (C_A + C_R) times the number of neighbours;
  // 1e6 is far beyond it
  for (const double vmax : {0.3, 1.4, 2.0, 7.7}) {
    double prev = 0.0;
    for (double f = 0.0; f <= 1e6; f = f * 1.01 + 1e-3) {
      const double v = speed_from_force(f, vmax);
      ASSERT_GE(v, 0.0) << f;
      ASSERT_LT(v, vmax) << f;
      ASSERT_GE(v, prev) << f;
      prev = v;
    }
  }
}

TEST(SpeedFromForce, GivenAnAstronomicalForce_WhenMapped_ThenSpeedNeverExceedsVmax) {
  // atan(|F|) * 2/pi rounds to within an ulp of 1 here, so for most V_max the
  // product is V_max itself: v < V_max cannot hold in double, v <= V_max does
  for (const double vmax : {0.3, 1.4, 2.0, 7.7})
    for (const double f : {1e16, 1e100, 1e308}) EXPECT_LE(speed_from_force(f, vmax), vmax) << f;
}

}  // namespace
}  // namespace shoal::agent
