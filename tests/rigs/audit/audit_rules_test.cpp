// The isolation rules on hand-made discovery graphs, including the graphs a
// leaky agent would produce.

#include "audit_rules.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "shoal/contract/topics.hpp"

namespace shoal::audit {
namespace {

class GraphBuilder {
 public:
  GraphBuilder& participant(const std::string& name) {
    DiscoveredParticipant p;
    p.name = name;
    p.guid_prefix = fmt::format("prefix-{}", graph_.size());
    graph_.push_back(p);
    return *this;
  }
  GraphBuilder& reads(const std::string& topic) {
    auto& p = graph_.back();
    p.readers[fmt::format("r{}", p.readers.size())] = DiscoveredEndpoint{topic, "T", false};
    return *this;
  }
  GraphBuilder& writes(const std::string& topic) {
    auto& p = graph_.back();
    p.writers[fmt::format("w{}", p.writers.size())] = DiscoveredEndpoint{topic, "T", false};
    return *this;
  }
  GraphBuilder& agent(std::uint32_t id, bool debug = false) {
    participant(topics::agent_participant(id)).reads(topics::sensor(id)).writes(topics::command(id));
    if (debug) writes(topics::debug(id));
    return *this;
  }
  GraphBuilder& world(const std::vector<std::uint32_t>& ids) {
    participant(topics::kWorldParticipant).writes(topics::kWorldState).writes(topics::kRunInfo).writes(topics::kRunEnd);
    for (auto id : ids) writes(topics::sensor(id)).reads(topics::command(id));
    return *this;
  }
  std::vector<DiscoveredParticipant> build() const { return graph_; }

 private:
  std::vector<DiscoveredParticipant> graph_;
};

Expectation two_agents() {
  Expectation e;
  e.agents = {1, 10};
  return e;
}

TEST(AuditRules, GivenAgentsWithTheirOwnEndpointsOnlyThenTheGraphComplies) {
  const auto g = GraphBuilder().agent(1).agent(10).world({1, 10}).build();
  auto e = two_agents();
  e.expect_world = true;
  EXPECT_TRUE(check(g, e).empty());
  EXPECT_TRUE(complete(g, e));
}

TEST(AuditRules, GivenAnAgentReadingANeighboursSensorThenItIsFlagged) {
  const auto g = GraphBuilder().agent(1).reads(topics::sensor(10)).agent(10).build();
  const auto v = check(g, two_agents());
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("shoal-agent-1 "), std::string::npos);
  EXPECT_NE(v[0].find("rt/shoal/agent_10/sensor"), std::string::npos);
}

TEST(AuditRules, GivenAnAgentReadingTheGroundTruthThenItIsFlagged) {
  const auto g = GraphBuilder().agent(1).reads(topics::kWorldState).agent(10).build();
  EXPECT_EQ(check(g, two_agents()).size(), 1u);
}

TEST(AuditRules, GivenAnAgentWithASecondSensorReaderThenItIsFlagged) {
  const auto g = GraphBuilder().agent(1).reads(topics::sensor(1)).agent(10).build();
  EXPECT_EQ(check(g, two_agents()).size(), 1u);
}

TEST(AuditRules, GivenAnAgentWritingAnotherAgentsCommandsThenItIsFlagged) {
  const auto g = GraphBuilder().agent(1).writes(topics::command(10)).agent(10).build();
  EXPECT_EQ(check(g, two_agents()).size(), 1u);
}

TEST(AuditRules, GivenADebugWriterWhenNotDeclaredThenItIsFlaggedAndWhenDeclaredItIsRequired) {
  const auto with_debug = GraphBuilder().agent(1, true).agent(10).build();
  EXPECT_EQ(check(with_debug, two_agents()).size(), 1u);
  auto e = two_agents();
  e.debug_agents = {1};
  EXPECT_TRUE(check(with_debug, e).empty());
  const auto without = GraphBuilder().agent(1).agent(10).build();
  EXPECT_EQ(check(without, e).size(), 1u);
  EXPECT_FALSE(complete(without, e));
}

TEST(AuditRules, GivenAMissingOrDuplicatedAgentThenItIsFlagged) {
  EXPECT_EQ(check(GraphBuilder().agent(1).build(), two_agents()).size(), 1u);
  EXPECT_FALSE(complete(GraphBuilder().agent(1).build(), two_agents()));
  EXPECT_EQ(check(GraphBuilder().agent(1).agent(1).agent(10).build(), two_agents()).size(), 1u);
}

TEST(AuditRules, GivenAgent1WhenAgent10ExistsThenTheirNamesAreNotConfused) {
  const auto g = GraphBuilder().agent(10).build();
  Expectation e;
  e.agents = {1};
  EXPECT_FALSE(complete(g, e));
  EXPECT_FALSE(check(g, e).empty());
}

TEST(AuditRules, GivenAnUnknownParticipantThenItIsFlaggedUnlessAllowed) {
  const auto g = GraphBuilder().agent(1).agent(10).participant("spy").reads(topics::sensor(1)).build();
  EXPECT_EQ(check(g, two_agents()).size(), 1u);
  auto e = two_agents();
  e.allow_unknown = true;
  EXPECT_TRUE(check(g, e).empty());
}

TEST(AuditRules, GivenAnotherAuditWhenItHasEndpointsThenItIsFlagged) {
  EXPECT_TRUE(check(GraphBuilder().agent(1).agent(10).participant(kAuditParticipantName).build(), two_agents()).empty());
  const auto g = GraphBuilder().agent(1).agent(10).participant(kAuditParticipantName).reads(topics::sensor(1)).build();
  EXPECT_EQ(check(g, two_agents()).size(), 1u);
}

TEST(AuditRules, GivenAnObserverThatWritesOrReadsSensorsThenItIsFlagged) {
  const auto ok = GraphBuilder().agent(1).agent(10).participant(topics::kObserverParticipant)
                      .reads(topics::kWorldState).reads(topics::debug(10)).build();
  EXPECT_TRUE(check(ok, two_agents()).empty());
  const auto bad = GraphBuilder().agent(1).agent(10).participant(topics::kObserverParticipant)
                       .reads(topics::sensor(1)).writes(topics::command(1)).build();
  EXPECT_EQ(check(bad, two_agents()).size(), 2u);
}

TEST(AuditRules, GivenAWorldReadingTheGroundTruthThenItIsFlagged) {
  auto e = two_agents();
  e.expect_world = true;
  const auto g = GraphBuilder().agent(1).agent(10).world({1, 10}).reads(topics::kWorldState).build();
  EXPECT_EQ(check(g, e).size(), 1u);
}

}  // namespace
}  // namespace shoal::audit
