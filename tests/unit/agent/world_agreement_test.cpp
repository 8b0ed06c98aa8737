// The agent's R_s and V_max against the scenario's.
#include "shoal/agent/world_agreement.hpp"

#include <string>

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

TEST(ArenaMap, GivenTheLargestArenaThatFits_WhenChecked_ThenItIsAccepted) {
  const AgentParams p;  // 1 m cells: 1000 x 1000 neurons is the limit
  EXPECT_EQ(arena_map_too_large(p, Method::Shoal, 1000.0, 1000.0), "");
  EXPECT_EQ(arena_map_too_large(p, Method::Paper, 70.0, 70.0), "");
}

TEST(ArenaMap, GivenALargerArena_WhenChecked_ThenItSaysWhyAndTheCellSizeThatFits) {
  const AgentParams p;
  const std::string why = arena_map_too_large(p, Method::Shoal, 100000.0, 100000.0);
  EXPECT_NE(why.find("needs 10000000000 neurons"), std::string::npos) << why;
  EXPECT_NE(why.find("binn.cell_size 100 m or more"), std::string::npos) << why;
  // a map just over the limit (1001 x 1001 cells) is refused too
  EXPECT_NE(arena_map_too_large(p, Method::Zhao, 1000.5, 1000.5), "");
}

TEST(ArenaMap, GivenACoarserMap_WhenChecked_ThenTheSameArenaFits) {
  AgentParams p;
  p.binn.cell_size = 100.0;
  EXPECT_EQ(arena_map_too_large(p, Method::Shoal, 100000.0, 100000.0), "");
}

TEST(ArenaMap, GivenTheBaselinesWithoutAnArenaMap_WhenChecked_ThenAnyArenaIsAccepted) {
  const AgentParams p;
  EXPECT_EQ(arena_map_too_large(p, Method::Novak, 100000.0, 100000.0), "");
  EXPECT_EQ(arena_map_too_large(p, Method::Berlinger, 100000.0, 100000.0), "");
}

}  // namespace
}  // namespace shoal::agent
