// The participant name announced in discovery: the role by default, the
// given name, or a random one that reveals neither role nor robot id.

#include "shoal/dds/announced_name.hpp"

#include <regex>

#include <gtest/gtest.h>

namespace shoal::dds {
namespace {

TEST(AnnouncedName, GivenNoOptionThenTheRoleIsAnnounced) {
  EXPECT_EQ(announced_name("", "shoal-agent-5"), "shoal-agent-5");
}

TEST(AnnouncedName, GivenANameThenThatNameIsAnnounced) { EXPECT_EQ(announced_name("boat-3", "shoal-world"), "boat-3"); }

TEST(AnnouncedName, GivenAnonymousThenARandomNameWithoutTheRoleIsAnnounced) {
  const std::string a = announced_name("anonymous", "shoal-agent-5");
  const std::string b = announced_name("anonymous", "shoal-agent-5");
  EXPECT_TRUE(std::regex_match(a, std::regex("p[0-9a-f]{16}"))) << a;
  EXPECT_NE(a, b);  // two processes of one role do not share a name
  EXPECT_EQ(a.find("agent"), std::string::npos);
}

TEST(AnnouncedName, GivenNamesThenOnlyTheRandomFormIsTakenForAnonymous) {
  EXPECT_TRUE(is_anonymous_name(announced_name("anonymous", "shoal-world")));
  EXPECT_TRUE(is_anonymous_name("p0123456789abcdef"));
  EXPECT_FALSE(is_anonymous_name("shoal-world"));
  EXPECT_FALSE(is_anonymous_name("p0123456789abcde"));    // 15 digits
  EXPECT_FALSE(is_anonymous_name("p0123456789abcdeF"));   // not lower-case hex
  EXPECT_FALSE(is_anonymous_name("q0123456789abcdef"));
}

TEST(AnnouncedName, GivenBadNamesThenEachIsRefusedWithAReason) {
  EXPECT_FALSE(participant_name_problem("anonymous").has_value());
  EXPECT_FALSE(participant_name_problem("a.b_c-9").has_value());
  EXPECT_TRUE(participant_name_problem("").has_value());
  EXPECT_TRUE(participant_name_problem(std::string(65, 'a')).has_value());
  EXPECT_TRUE(participant_name_problem("a b").has_value());
  EXPECT_TRUE(participant_name_problem("a/b").has_value());
}

}  // namespace
}  // namespace shoal::dds
