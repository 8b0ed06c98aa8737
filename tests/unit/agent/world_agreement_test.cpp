// The agent's R_s and V_max against the scenario's.
#include "shoal/agent/world_agreement.hpp"

#include <gtest/gtest.h>

namespace shoal::agent {
namespace {

TEST(WorldAgreement, GivenTheSameValues_WhenCompared_ThenThereIsNoDisagreement) {
  const AgentParams p;
  EXPECT_EQ(disagreement_with_world(p, p.sensing_range, p.max_speed), "");
}

TEST(WorldAgreement, GivenAnotherSensingRange_WhenCompared_ThenBothValuesAreNamed) {
  AgentParams p;
  p.sensing_range = 7.5;
  EXPECT_EQ(disagreement_with_world(p, 8.0, p.max_speed),
            "sensing_range: 7.5 m in the agent's parameters, 8 m in the scenario");
}

TEST(WorldAgreement, GivenBothDiffer_WhenCompared_ThenEachIsNamed) {
  AgentParams p;
  p.max_speed = 2.0;
  EXPECT_EQ(disagreement_with_world(p, 10.0, 1.4),
            "sensing_range: 8 m in the agent's parameters, 10 m in the scenario; "
            "max_speed: 2 m/s in the agent's parameters, 1.4 m/s in the scenario");
}

}  // namespace
}  // namespace shoal::agent
