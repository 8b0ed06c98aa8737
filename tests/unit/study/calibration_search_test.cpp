// The calibration optimiser: budget, start point, determinism, minimisation.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibration_search.hpp"

namespace shoal::study {
namespace {

double bowl(const std::vector<double>& x) {
  double f = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) f += (x[i] - 0.3 - 0.05 * static_cast<double>(i)) * (x[i] - 0.3 - 0.05 * static_cast<double>(i));
  return f;
}

struct Recorder {
  std::vector<std::vector<double>> asked;
  double operator()(const std::vector<double>& x) {
    asked.push_back(x);
    return bowl(x);
  }
};

class EveryAlgorithm : public ::testing::TestWithParam<SearchAlgorithm> {};

TEST_P(EveryAlgorithm, GivenABudgetWhenSearchingThenStartFirstAtMostTheBudgetAndTheSamePathTwice) {
  SearchOptions opt;
  opt.algorithm = GetParam();
  opt.budget = 60;
  opt.start = {0.9, 0.9, 0.9};
  Recorder a, b;
  const auto ra = run_search(3, opt, std::ref(a));
  const auto rb = run_search(3, opt, std::ref(b));
  ASSERT_FALSE(a.asked.empty());
  EXPECT_EQ(a.asked.front(), opt.start);
  EXPECT_LE(a.asked.size(), 60u);
  EXPECT_EQ(static_cast<std::size_t>(ra.evaluations), a.asked.size());
  EXPECT_EQ(a.asked, b.asked);  // deterministic: a resumed search asks the same questions
  EXPECT_EQ(ra.stop_reason, rb.stop_reason);
  for (const auto& x : a.asked) {
    for (double v : x) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
  }
  double best = 1e9;
  for (const auto& x : a.asked) best = std::min(best, bowl(x));
  EXPECT_LT(best, bowl(opt.start) / 10.0) << "the search did not improve on its start";
}

INSTANTIATE_TEST_SUITE_P(Calibration, EveryAlgorithm,
                         ::testing::Values(SearchAlgorithm::DirectL, SearchAlgorithm::Crs2, SearchAlgorithm::Sbplx),
                         [](const ::testing::TestParamInfo<SearchAlgorithm>& info) {
                           std::string name(to_string(info.param));
                           std::erase(name, '-');
                           return name;
                         });

TEST(CalibrationSearch, GivenDirectLAndAFullBudgetWhenSearchingThenItUsesTheWholeBudget) {
  SearchOptions opt;
  opt.budget = 25;
  Recorder r;
  const auto out = run_search(4, opt, std::ref(r));
  EXPECT_EQ(r.asked.size(), 25u);
  EXPECT_EQ(out.stop_reason, "budget reached");
  EXPECT_EQ(r.asked.front(), std::vector<double>(4, 0.5));  // no start given: the box centre
}

TEST(CalibrationSearch, GivenAnObjectiveThatThrowsWhenSearchingThenTheErrorComesOutAndTheSearchStops) {
  SearchOptions opt;
  opt.budget = 30;
  int calls = 0;
  auto failing = [&](const std::vector<double>&) -> double {
    if (++calls == 5) throw std::runtime_error("run failed");
    return 1.0;
  };
  EXPECT_THROW(run_search(2, opt, failing), std::runtime_error);
  EXPECT_EQ(calls, 5);
}

TEST(CalibrationSearch, GivenALatinHypercubeThenEveryCoordinateHitsEveryStratumOnce) {
  const auto pts = latin_hypercube(3, 8, 42);
  ASSERT_EQ(pts.size(), 8u);
  for (std::size_t d = 0; d < 3; ++d) {
    std::vector<int> hits(8, 0);
    for (const auto& p : pts) ++hits[static_cast<std::size_t>(std::floor(p[d] * 8))];
    for (int h : hits) EXPECT_EQ(h, 1);
  }
  EXPECT_EQ(latin_hypercube(3, 8, 42), pts);
  EXPECT_NE(latin_hypercube(3, 8, 43), pts);
}

TEST(CalibrationSearch, GivenAlgorithmNamesThenTheyRoundTripAndUnknownOnesAreRefused) {
  for (auto a : {SearchAlgorithm::DirectL, SearchAlgorithm::Crs2, SearchAlgorithm::Sbplx}) {
    EXPECT_EQ(search_algorithm_from_string(to_string(a)), a);
  }
  EXPECT_FALSE(search_algorithm_from_string("gradient"));
  EXPECT_THROW(run_search(0, {}, [](const std::vector<double>&) { return 0.0; }), std::invalid_argument);
}

}  // namespace
}  // namespace shoal::study
