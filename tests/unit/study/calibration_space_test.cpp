// The calibration space: box <-> parameters, integer rounding, bounds.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "calibrate_command.hpp"
#include "calibration_space.hpp"
#include "shoal/agent/params_io.hpp"
#include "shoal/world/random_placement.hpp"

namespace shoal::study {
namespace {

const Dimension& dim(const std::string& key) {
  for (const auto& d : calibration_space()) {
    if (d.key == key) return d;
  }
  throw std::out_of_range(key);
}

std::size_t index_of(const std::string& key) {
  const auto& s = calibration_space();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i].key == key) return i;
  }
  throw std::out_of_range(key);
}

TEST(CalibrationSpace, GivenTheDocumentedRangesWhenListedThenEveryOpenParameterIsThere) {
  EXPECT_EQ(calibration_space().size(), 9u);
  EXPECT_DOUBLE_EQ(dim("binn.beta").lo, 0.0);
  EXPECT_DOUBLE_EQ(dim("binn.beta").hi, 1.0);
  EXPECT_DOUBLE_EQ(dim("adaptive.stride").lo, 0.01);
  EXPECT_DOUBLE_EQ(dim("adaptive.stride").hi, 0.5);
  EXPECT_DOUBLE_EQ(dim("forces.safe_distance").lo, 15.0);
  EXPECT_DOUBLE_EQ(dim("forces.safe_distance").hi, 60.0);
  EXPECT_EQ(dim("binn.iterations").scale, Scale::Integer);
  EXPECT_DOUBLE_EQ(dim("binn.iterations").hi, 50.0);
  EXPECT_EQ(dim("adaptive.average_over").scale, Scale::Integer);
  EXPECT_DOUBLE_EQ(dim("adaptive.average_over").lo, 0.0);
  EXPECT_DOUBLE_EQ(dim("forces.robot_obstacle_distance").hi, 2.0);
}

TEST(CalibrationSpace, GivenTheBoxCornersWhenDecodedThenTheRangeEndsExactly) {
  const auto& s = calibration_space();
  const Setting lo = decode(s, std::vector<double>(s.size(), 0.0));
  const Setting hi = decode(s, std::vector<double>(s.size(), 1.0));
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_DOUBLE_EQ(lo[i], s[i].lo) << s[i].key;
    EXPECT_DOUBLE_EQ(hi[i], s[i].hi) << s[i].key;
  }
}

TEST(CalibrationSpace, GivenPointsOutsideTheBoxWhenDecodedThenClampedToTheRange) {
  const auto& s = calibration_space();
  std::vector<double> below(s.size(), -0.5), above(s.size(), 1.5), nan(s.size(), std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(decode(s, below), decode(s, std::vector<double>(s.size(), 0.0)));
  EXPECT_EQ(decode(s, above), decode(s, std::vector<double>(s.size(), 1.0)));
  EXPECT_EQ(decode(s, nan), decode(s, std::vector<double>(s.size(), 0.0)));
  EXPECT_THROW(decode(s, {0.5}), std::invalid_argument);
  EXPECT_THROW(encode(s, {1.0}), std::invalid_argument);
}

TEST(CalibrationSpace, GivenAnIntegerDimensionWhenDecodedThenEveryIntegerHasAnEqualCell) {
  const Dimension& d = dim("binn.iterations");  // 1..50: 50 cells of width 1/50
  const std::vector<Dimension> one{d};
  std::set<double> seen;
  for (int k = 0; k < 50; ++k) {
    const double centre = (k + 0.5) / 50.0;
    EXPECT_DOUBLE_EQ(decode(one, {centre})[0], 1.0 + k);
    EXPECT_DOUBLE_EQ(decode(one, {k / 50.0 + 1e-9})[0], 1.0 + k);  // the cell's lower edge belongs to it
    seen.insert(decode(one, {centre})[0]);
  }
  EXPECT_EQ(seen.size(), 50u);
  EXPECT_DOUBLE_EQ(decode(one, {0.999999})[0], 50.0);
  // a value between integers is rounded to the nearest when encoded
  EXPECT_DOUBLE_EQ(decode(one, encode(one, {11.6}))[0], 12.0);
  EXPECT_DOUBLE_EQ(decode(one, encode(one, {11.4}))[0], 11.0);
  const std::vector<Dimension> avr{dim("adaptive.average_over")};
  EXPECT_DOUBLE_EQ(decode(avr, {0.0})[0], 0.0);  // 0: every robot within R_s
  EXPECT_DOUBLE_EQ(decode(avr, {1.0})[0], 6.0);
  EXPECT_EQ(format_value(avr[0], 3.0), "3");
}

TEST(CalibrationSpace, GivenALogDimensionWhenDecodedAtTheMiddleThenTheGeometricMean) {
  const std::vector<Dimension> stride{dim("adaptive.stride")};
  EXPECT_NEAR(decode(stride, {0.5})[0], std::sqrt(0.01 * 0.5), 1e-4);
  const std::vector<Dimension> beta{dim("binn.beta")};
  EXPECT_DOUBLE_EQ(decode(beta, {0.25})[0], 0.25);
}

TEST(CalibrationSpace, GivenRandomBoxPointsWhenDecodedThenValuesAreInRangeRoundedAndStableUnderEncode) {
  const auto& s = calibration_space();
  world::SplitMix64 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<double> u;
    for (std::size_t i = 0; i < s.size(); ++i) u.push_back(rng.uniform());
    const Setting v = decode(s, u);
    for (std::size_t i = 0; i < s.size(); ++i) {
      EXPECT_GE(v[i], s[i].lo) << s[i].key;
      EXPECT_LE(v[i], s[i].hi) << s[i].key;
      if (s[i].scale == Scale::Integer) {
        EXPECT_EQ(v[i], std::round(v[i])) << s[i].key;
      }
      // the value as logged is the value run: its text parses back to it
      EXPECT_EQ(std::stod(format_value(s[i], v[i])), v[i]) << s[i].key;
    }
    EXPECT_EQ(decode(s, encode(s, v)), v);  // box -> parameters -> box -> the same parameters
  }
}

TEST(CalibrationSpace, GivenThePaperAsWrittenBaseWhenEncodedThenItDecodesToItsOwnValues) {
  const auto base = agent::apply_overrides(agent::AgentParams{}, agent::parse_overrides(paper_as_written_overrides()));
  const auto& s = calibration_space();
  const Setting v = setting_of(s, base);
  EXPECT_DOUBLE_EQ(v[index_of("binn.beta")], base.binn.beta);
  EXPECT_DOUBLE_EQ(v[index_of("adaptive.average_over")], 0.0);
  EXPECT_DOUBLE_EQ(v[index_of("forces.robot_obstacle_distance")], 0.0);
  EXPECT_EQ(decode(s, encode(s, v)), v);
  // and the setting's overrides give back exactly the base parameters
  EXPECT_EQ(agent::params_sha256(agent::apply_overrides(base, setting_overrides(s, v))), agent::params_sha256(base));
}

TEST(CalibrationSpace, GivenTheBoxCornersWhenAppliedAsOverridesThenTheParametersValidate) {
  const auto base = agent::apply_overrides(agent::AgentParams{}, agent::parse_overrides(paper_as_written_overrides()));
  const auto& s = calibration_space();
  for (double corner : {0.0, 1.0}) {
    const auto p = agent::apply_overrides(base, setting_overrides(s, decode(s, std::vector<double>(s.size(), corner))));
    EXPECT_EQ(p.binn.iterations, corner == 0.0 ? 1 : 50);
  }
}

}  // namespace
}  // namespace shoal::study
