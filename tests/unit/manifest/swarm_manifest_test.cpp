// The swarm manifest's checks: a good manifest passes; each kind of mistake
// is named with its line, field and reason.
#include "swarm_manifest.hpp"

#include <gtest/gtest.h>

namespace shoal::manifest {
namespace {

const std::string kGood = R"(domain: 7
scenario: scenarios/static.yaml
discovery: {mode: server, server: h1, port: 11900}
hosts:
  - name: h1
    address: 10.0.0.1
    roles: [world, observer]
  - name: h2
    address: 10.0.0.2
    roles: [agents]
    agents: 1-7
  - name: h3
    address: 10.0.0.3
    roles: [agents]
    agents: "8-12,13"
)";

/// kGood over unicast peers, each host with its security bundle.
std::string secured() {
  std::string text = kGood;
  const std::vector<std::pair<std::string, std::string>> edits = {
      {"discovery: {mode: server, server: h1, port: 11900}", "discovery: {mode: peers}"},
      {"roles: [world, observer]\n", "roles: [world, observer]\n    security: bundles/h1\n"},
      {"agents: 1-7\n", "agents: 1-7\n    security: bundles/h2\n"},
      {"agents: \"8-12,13\"\n", "agents: \"8-12,13\"\n    security: /etc/shoal/h3\n"}};
  for (const auto& [from, to] : edits) text.replace(text.find(from), from.size(), to);
  return text;
}

ReadResult parse(const std::string& text) { return parse_manifest(text, "/swarm/site.yaml"); }

/// The one problem of `text`; fails the test unless there is exactly one.
Problem only_problem(const std::string& text) {
  const auto r = parse(text);
  EXPECT_EQ(r.problems.size(), 1u);
  if (r.problems.size() != 1) {
    for (const auto& p : r.problems) ADD_FAILURE() << format_problem("/swarm/site.yaml", p);
  }
  return r.problems.empty() ? Problem{} : r.problems.front();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(SwarmManifest, GoodManifestHasNoProblems) {
  // The good manifest, checked in a way that does not trip only_problem's listing.
  const auto r = parse(kGood);
  for (const auto& p : r.problems) ADD_FAILURE() << format_problem("/swarm/site.yaml", p);
  const Manifest& m = r.manifest;
  EXPECT_EQ(m.domain, 7);
  EXPECT_EQ(m.discovery, Discovery::Server);
  EXPECT_EQ(m.server_host, "h1");
  EXPECT_EQ(m.server_port, 11900);
  EXPECT_EQ(m.scenario, "/swarm/scenarios/static.yaml");  // relative to the manifest
  ASSERT_EQ(m.hosts.size(), 3u);
  EXPECT_TRUE(m.hosts[0].world && m.hosts[0].observer);
  EXPECT_EQ(m.hosts[1].agents, (std::vector<std::uint32_t>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.hosts[2].agents, (std::vector<std::uint32_t>{8, 9, 10, 11, 12, 13}));
  EXPECT_TRUE(m.hosts[1].security.empty());
  EXPECT_TRUE(check_against_scenario(m, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}).empty());
}

TEST(SwarmManifest, ProblemReadsFileLineFieldReason) {
  const Problem p{12, "hosts[1].agents", "selects no agent"};
  EXPECT_EQ(format_problem("/swarm/site.yaml", p), "/swarm/site.yaml:12: hosts[1].agents: selects no agent");
}

TEST(SwarmManifest, UnknownServerHost) {
  const Problem p = only_problem(replaced(kGood, "server: h1", "server: h9"));
  EXPECT_EQ(p.line, 3);
  EXPECT_EQ(p.field, "discovery.server");
  EXPECT_EQ(p.reason, "unknown host 'h9' (hosts: h1, h2, h3)");
}

TEST(SwarmManifest, AgentOnTwoHosts) {
  const Problem p = only_problem(replaced(kGood, "agents: \"8-12,13\"", "agents: \"7-12,13\""));
  EXPECT_EQ(p.line, 15);  // the agents field of the host that claims it second
  EXPECT_EQ(p.field, "hosts[2].agents");
  EXPECT_EQ(p.reason, "agent 7 is also on hosts[1] (h2)");
}

TEST(SwarmManifest, AgentTwiceOnOneHost) {
  const Problem p = only_problem(replaced(kGood, "agents: 1-7", "agents: [1-7, 3]"));
  EXPECT_EQ(p.field, "hosts[1].agents");
  EXPECT_EQ(p.reason, "agent 3 is given twice");
}

TEST(SwarmManifest, MissingAndUnknownAgentsAgainstTheScenario) {
  const auto r = parse(replaced(kGood, "agents: \"8-12,13\"", "agents: \"8-11,40\""));
  ASSERT_TRUE(r.problems.empty());
  const auto problems = check_against_scenario(r.manifest, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13});
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].field, "hosts[2].agents");
  EXPECT_EQ(problems[0].reason, "the scenario has no robot 40");
  EXPECT_EQ(problems[1].line, 4);  // hosts:
  EXPECT_EQ(problems[1].field, "hosts");
  EXPECT_EQ(problems[1].reason, "robot(s) 12, 13 of the scenario run on no host");
}

TEST(SwarmManifest, TooManyParticipantsForTheHostsPorts) {
  // 119 agents + world + observer = 121 > 120 ids inside the domain's port range.
  std::string text = replaced(kGood, "roles: [world, observer]", "roles: [world, observer, agents]\n    agents: 100-218");
  const Problem p = only_problem(text);
  EXPECT_EQ(p.field, "hosts[0].agents");
  EXPECT_NE(p.reason.find("121 participants on one host"), std::string::npos) << p.reason;
  EXPECT_NE(p.reason.find("fits 120 per host and domain"), std::string::npos) << p.reason;
  // 120 fit.
  EXPECT_TRUE(parse(replaced(text, "100-218", "100-217")).problems.empty());
}

TEST(SwarmManifest, FieldMistakes) {
  struct Case {
    std::string from, to, field, reason_start;
  };
  const std::vector<Case> cases = {
      {"domain: 7", "domain: 300", "domain", "must be an integer in [0, 232]"},
      {"mode: server", "mode: broadcast", "discovery.mode", "'broadcast' is not multicast, server or peers"},
      {"address: 10.0.0.2", "address: 10.0.0.256", "hosts[1].address", "'10.0.0.256' is not an IPv4 address"},
      {"address: 10.0.0.3", "address: 10.0.0.2", "hosts[2].address", "10.0.0.2 is also the address of hosts[1]"},
      {"name: h3", "name: h2", "hosts[2].name", "host h2 is also hosts[1]"},
      {"roles: [agents]\n    agents: 1-7", "roles: [agent]\n    agents: 1-7", "hosts[1].roles", "unknown role 'agent'"},
      {"agents: 1-7", "agents: 7-1", "hosts[1].agents", "'7-1' is neither an id nor a range"},
      {"    roles: [agents]\n    agents: 1-7\n", "    roles: [agents]\n    agents: 1-7\n    securty: b\n", "hosts[1].securty",
       "unknown field"},
      {"roles: [agents]\n    agents: 1-7", "roles: [agents]", "hosts[1].agents", "missing: the agents role needs"},
      {"roles: [world, observer]", "roles: [observer]", "hosts", "0 hosts have the world role"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.to);
    const auto r = parse(replaced(kGood, c.from, c.to));
    ASSERT_FALSE(r.problems.empty());
    bool found = false;
    for (const auto& p : r.problems) {
      found = found || (p.field == c.field && p.reason.rfind(c.reason_start, 0) == 0 && p.line > 0);
    }
    EXPECT_TRUE(found) << format_problem("/swarm/site.yaml", r.problems.front());
  }
}

TEST(SwarmManifest, SecurityBundlesPerHost) {
  auto r = parse(secured());
  for (const auto& p : r.problems) ADD_FAILURE() << format_problem("/swarm/site.yaml", p);
  ASSERT_EQ(r.manifest.hosts.size(), 3u);
  EXPECT_EQ(r.manifest.hosts[0].security, "/swarm/bundles/h1");  // relative to the manifest
  EXPECT_EQ(r.manifest.hosts[2].security, "/etc/shoal/h3");

  // On some hosts only: a secure participant never talks to a plain one.
  Problem p = only_problem(replaced(secured(), "    security: /etc/shoal/h3\n", ""));
  EXPECT_EQ(p.field, "hosts");
  EXPECT_EQ(p.reason.rfind("security is given for 2 of 3 hosts", 0), 0u) << p.reason;

  // With a discovery server, which has no identity.
  p = only_problem(replaced(secured(), "discovery: {mode: peers}", "discovery: {mode: server, server: h1}"));
  EXPECT_EQ(p.field, "discovery.server");
  EXPECT_EQ(p.reason.rfind("the discovery server has no DDS-Security identity", 0), 0u) << p.reason;
}

TEST(SwarmManifest, SyntaxErrorNamesTheLine) {
  try {
    parse("domain: 7\nhosts: [\n  - name: h1\n");
    FAIL() << "no ManifestError";
  } catch (const ManifestError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/swarm/site.yaml:", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("(syntax)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shoal::manifest
