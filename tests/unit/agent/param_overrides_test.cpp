// --set key=value overrides.

#include <gtest/gtest.h>

#include "shoal/agent/param_overrides.hpp"
#include "shoal/agent/params_io.hpp"

namespace shoal::agent {
namespace {

TEST(ParamOverrides, GivenGroupAndTopLevelKeysWhenAppliedThenOnlyThoseChange) {
  const AgentParams base;
  const auto p = apply_overrides(base, parse_overrides({"binn.A=5", "max_speed=1.2", "adaptive.stride=0.05"}));
  EXPECT_DOUBLE_EQ(p.binn.A, 5.0);
  EXPECT_DOUBLE_EQ(p.max_speed, 1.2);
  EXPECT_DOUBLE_EQ(p.adaptive.stride, 0.05);
  EXPECT_DOUBLE_EQ(p.binn.mu, base.binn.mu);
  EXPECT_NE(params_sha256(p), params_sha256(base));
}

TEST(ParamOverrides, GivenUnknownKeyOrBadValueWhenAppliedThenParamsErrorNamesIt) {
  const AgentParams base;
  EXPECT_THROW(apply_overrides(base, parse_overrides({"binn.nope=1"})), ParamsError);
  try {
    apply_overrides(base, parse_overrides({"binn.A=-1"}));
    FAIL() << "no exception";
  } catch (const ParamsError& e) {
    EXPECT_NE(std::string(e.what()).find("binn.A=-1"), std::string::npos);
  }
}

TEST(ParamOverrides, GivenSeveralOverridesWhenOneIsBadThenTheErrorNamesOnlyThatOne) {
  try {
    apply_overrides(AgentParams{}, parse_overrides({"max_speed=1.2", "binn.A=-1", "binn.mu=0.5"}));
    FAIL() << "no exception";
  } catch (const ParamsError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set binn.A=-1: binn.A: ", 0), 0u) << e.what();
  }
}

TEST(ParamOverrides, GivenMalformedItemsWhenParsedThenInvalidArgument) {
  EXPECT_THROW(parse_overrides({"binn.A"}), std::invalid_argument);
  EXPECT_THROW(parse_overrides({"=5"}), std::invalid_argument);
  EXPECT_THROW(parse_overrides({"binn.A="}), std::invalid_argument);
}

TEST(ParamOverrides, GivenAnOverrideEqualToTheBaseThenItIsNotEffective) {
  AgentParams base;
  base.binn.A = 15;
  const auto eff = effective_overrides(base, parse_overrides({"binn.A=15", "binn.mu=0.5"}));
  ASSERT_EQ(eff.size(), 1u);
  EXPECT_EQ(overrides_label(eff), "binn.mu=0.5");
  EXPECT_EQ(overrides_label({}), "");
}

}  // namespace
}  // namespace shoal::agent
