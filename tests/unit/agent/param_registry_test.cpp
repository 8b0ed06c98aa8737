// The parameter registry: every parameter once, with what the generated files
// need; and the committed deploy/params/default.yaml and docs/parameters.md
// are exactly what it writes.
#include "shoal/agent/param_registry.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "shoal/agent/params_docs.hpp"
#include "shoal/agent/params_io.hpp"

namespace shoal::agent {
namespace {

const std::filesystem::path kSource(SHOAL_SOURCE_DIR);

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// "" when equal; otherwise the first line that differs, both ways.
std::string first_difference(const std::string& committed, const std::string& generated) {
  if (committed == generated) return "";
  std::istringstream a(committed), b(generated);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "the files differ in their last newline";
    if (!more_a || !more_b || la != lb) {
      return "line " + std::to_string(line) + ":\n  committed: " + (more_a ? la : "(end of file)") +
             "\n  generated: " + (more_b ? lb : "(end of file)");
    }
  }
}

void expect_committed(const std::string& relative, const std::string& generated, const std::string& command) {
  const auto file = kSource / relative;
  ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing; generate it: " << command;
  const std::string why = first_difference(read_file(file), generated);
  EXPECT_TRUE(why.empty()) << relative << " is not what the parameter registry (agent/src/param_registry.cpp) writes, "
                           << why << "\nRegenerate it from the source tree and commit it:\n  " << command;
}

TEST(ParamsGenerated, GivenTheRegistry_WhenWrittenAsYaml_ThenItIsTheCommittedDefaultYaml) {
  expect_committed("deploy/params/default.yaml", to_commented_yaml(AgentParams{}),
                   "build/bin/shoal-agent --print-params > deploy/params/default.yaml");
}

TEST(ParamsGenerated, GivenTheRegistry_WhenWrittenAsMarkdown_ThenItIsTheCommittedParametersMd) {
  expect_committed("docs/parameters.md", params_markdown(AgentParams{}),
                   "build/bin/shoal-agent --print-params-markdown > docs/parameters.md");
}

TEST(ParamRegistry, GivenEveryField_WhenListed_ThenEachKeyAppearsOnceWithAMeaning) {
  AgentParams p;
  std::set<std::string> keys;
  for (const auto& f : param_fields(p)) {
    EXPECT_TRUE(keys.insert(f.key).second) << f.key << " twice";
    EXPECT_FALSE(f.meaning.empty()) << f.key << " has no meaning";
    EXPECT_EQ(f.meaning.find('\n'), std::string_view::npos) << f.key << ": the meaning is one line";
    EXPECT_EQ(f.meaning.find('#'), std::string_view::npos) << f.key << ": '#' would end the YAML comment";
  }
  EXPECT_GT(keys.size(), 70u);
}

TEST(ParamRegistry, GivenEveryField_WhenListed_ThenEachPointsToAMemberOfItsOwn) {
  AgentParams p;
  std::set<const void*> targets;
  for (const auto& f : param_fields(p)) {
    const void* t = std::visit([](auto* m) -> const void* { return m; }, f.target);
    EXPECT_TRUE(targets.insert(t).second) << f.key << " sets a member another key sets too";
  }
}

TEST(ParamRegistry, GivenEveryField_WhenListed_ThenEachGroupIsOneBlockAndNamed) {
  AgentParams p;
  std::set<std::string> closed;
  std::string current = "(none)";
  for (const auto& f : param_fields(p)) {
    const auto dot = f.key.find('.');
    const std::string group = dot == std::string::npos ? "" : f.key.substr(0, dot);
    if (group == current) continue;
    EXPECT_TRUE(closed.insert(group).second) << f.key << ": group '" << group << "' resumes after another group";
    current = group;
    if (group.empty()) continue;
    bool named = false;
    for (const auto& g : param_groups()) named = named || g.name == group;
    EXPECT_TRUE(named) << "group " << group << " is not in param_groups()";
  }
}

TEST(ParamRegistry, GivenShoalsRules_WhenListed_ThenEachIsAShoalSwitchInTheRegistry) {
  AgentParams p;
  const auto fields = param_fields(p);
  for (const auto& s : kRuleSwitches) {
    const std::string key = std::string("rules.") + s.name;
    bool found = false;
    for (const auto& f : fields) {
      if (f.key != key) continue;
      found = true;
      EXPECT_EQ(f.kind, ParamKind::Shoal) << key;
      ASSERT_TRUE(std::holds_alternative<bool*>(f.target)) << key;
      EXPECT_EQ(std::get<bool*>(f.target), &(p.rules.*s.member)) << key;
    }
    EXPECT_TRUE(found) << key << " is not in the registry";
  }
}

TEST(ParamRegistry, GivenTheCommentedYaml_WhenParsed_ThenItGivesTheSameParameters) {
  AgentParams p = paper_params();
  p.binn.local_size = 21;
  p.forces.C_R = 2.5;
  p.align = AlignBehaviour::Separate;
  p.berlinger.caudal_gain_hz = 1.0 / 3.0;
  const std::string text = to_commented_yaml(p);
  EXPECT_EQ(to_canonical_yaml(parse_params(text, "commented.yaml")), to_canonical_yaml(p));
  EXPECT_NE(text.find("  local_size: 21 "), std::string::npos) << text;
  EXPECT_NE(text.find("align: separate "), std::string::npos) << text;
}

TEST(ParamRegistry, GivenAFieldWithAUnit_WhenWritten_ThenItsLineCarriesUnitAndKind) {
  const std::string text = to_commented_yaml(AgentParams{});
  const auto at = text.find("\nsensing_range: 8 ");
  ASSERT_NE(at, std::string::npos) << text;
  const std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
  EXPECT_NE(line.find("# R_s"), std::string::npos) << line;
  EXPECT_NE(line.find(" [m] (paper)"), std::string::npos) << line;
  const std::string md = params_markdown(AgentParams{});
  EXPECT_NE(md.find("| `binn.local_size` | 17 | cells | [3, 401], odd | open | "), std::string::npos);
  EXPECT_NE(md.find("w = mu/\\|kl\\|"), std::string::npos) << "a bar in a cell must be escaped";
}

}  // namespace
}  // namespace shoal::agent
