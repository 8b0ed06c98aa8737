// The generalization families of the case generator: the same (family, seed)
// gives the same text; every case loads with the scenario loader and is
// solvable in principle (check_case); each family spans its stated range
// over 30 consecutive seeds, from the tuning and from the evaluation range.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "case_generator.hpp"
#include "case_validity.hpp"
#include "layout_families.hpp"
#include "shoal/world/scenario_loader.hpp"

namespace shoal::study {
namespace {

const std::vector<Family> kLayoutFamilies{Family::ThreatAnywhere, Family::SwarmSize,   Family::ArenaSize,
                                          Family::Clutter,        Family::MovingBounce, Family::MultiThreat};
// two runs of 30 seeds: a low one and one from the far end of the seed space the study uses
const std::vector<std::uint64_t> kFirstSeeds{1, 900001};
constexpr int kSeeds = 30;

struct Counts {
  int static_obstacles = 0, moving = 0, bouncing = 0;
};
Counts obstacle_counts(const std::string& yaml) {
  Counts c;
  for (const auto& o : YAML::Load(yaml)["obstacles"]) {
    if (o["velocity"]) {
      ++c.moving;
      if (o["bounce"] && o["bounce"].as<bool>()) ++c.bouncing;
    } else {
      ++c.static_obstacles;
    }
  }
  return c;
}

// corner: near two walls; wall: near one; centre: near none (near = within 20 m)
std::string threat_place(const world::Scenario& s) {
  const auto& t = s.threats.front();
  const int near = (std::min(t.x, s.arena.width - t.x) <= 20.0) + (std::min(t.y, s.arena.height - t.y) <= 20.0);
  return near == 2 ? "corner" : near == 1 ? "wall" : "centre";
}

TEST(LayoutFamilies, GivenTheSameFamilyAndSeedThenTheSameText) {
  for (const auto f : kLayoutFamilies) {
    for (std::uint64_t seed : {1ULL, 7ULL, 100003ULL}) {
      EXPECT_EQ(generate_case(f, seed), generate_case(f, seed)) << to_string(f) << " " << seed;
    }
    EXPECT_NE(generate_case(f, 1), generate_case(f, 2)) << to_string(f);
  }
  EXPECT_NE(generate_case(Family::Clutter, 5), generate_case(Family::ThreatAnywhere, 5));
}

TEST(LayoutFamilies, GivenAnyNameThenItRoundTrips) {
  for (const auto f : kLayoutFamilies) {
    EXPECT_TRUE(is_layout_family(f));
    EXPECT_EQ(family_from_string(to_string(f)), f);
    EXPECT_NE(std::string(family_names()).find(to_string(f)), std::string::npos) << to_string(f);
  }
  EXPECT_FALSE(is_layout_family(Family::Moving));
}

TEST(LayoutFamilies, GivenEveryCaseThenItLoadsAndIsSolvableInPrinciple) {
  for (const auto f : kLayoutFamilies) {
    for (const auto first : kFirstSeeds) {
      for (int i = 0; i < kSeeds; ++i) {
        const std::uint64_t seed = first + static_cast<std::uint64_t>(i);
        const std::string yaml = generate_case(f, seed);
        world::Scenario s;
        ASSERT_NO_THROW(s = world::parse_scenario(yaml, "case.yaml")) << to_string(f) << " " << seed;
        const CaseValidity v = check_case(s);
        EXPECT_TRUE(v.ok) << to_string(f) << " " << seed << ": " << v.reason;
        EXPECT_GE(v.room_m2, v.room_needed_m2);
        // the danger radius fits the arena with room to spare for the swarm
        EXPECT_LT(2.0 * s.danger_radius, std::max(s.arena.width, s.arena.height)) << to_string(f) << " " << seed;
        const double rr = s.robot_radius;
        for (const auto& r : s.robots) {
          for (const auto& o : s.obstacles) {
            EXPECT_GT(std::hypot(r.x - o.x, r.y - o.y), o.radius + rr) << to_string(f) << " " << seed << " robot " << r.id;
          }
        }
      }
    }
  }
}

TEST(LayoutFamilies, GivenThePaperFamiliesThenTheyPassTheSameChecks) {
  for (const auto f : {Family::Static, Family::Moving, Family::NewThreats}) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      const auto v = check_case(world::parse_scenario(generate_case(f, seed), "case.yaml"));
      EXPECT_TRUE(v.ok) << to_string(f) << " " << seed << ": " << v.reason;
    }
  }
}

TEST(LayoutFamilies, GivenThirtySeedsThenEachFamilySpansItsRange) {
  for (const auto first : kFirstSeeds) {
    std::set<std::string> places;
    std::set<std::size_t> sizes;
    std::set<double> widths, heights;
    std::set<int> clutter, moving, threats;
    for (int i = 0; i < kSeeds; ++i) {
      const std::uint64_t seed = first + static_cast<std::uint64_t>(i);
      places.insert(threat_place(world::parse_scenario(generate_case(Family::ThreatAnywhere, seed), "a.yaml")));

      const auto sw = world::parse_scenario(generate_case(Family::SwarmSize, seed), "b.yaml");
      sizes.insert(sw.robots.size());
      EXPECT_GE(sw.arena.width, 70.0);

      const auto ar = world::parse_scenario(generate_case(Family::ArenaSize, seed), "c.yaml");
      widths.insert(ar.arena.width);
      heights.insert(ar.arena.height);
      EXPECT_EQ(ar.robots.size(), 13U);

      const std::string cl = generate_case(Family::Clutter, seed);
      clutter.insert(obstacle_counts(cl).static_obstacles);
      EXPECT_EQ(obstacle_counts(cl).moving, 0);

      const Counts mb = obstacle_counts(generate_case(Family::MovingBounce, seed));
      moving.insert(mb.moving);
      EXPECT_EQ(mb.bouncing, mb.moving) << "moving-bounce " << seed << ": every moving obstacle bounces";

      const auto mt = world::parse_scenario(generate_case(Family::MultiThreat, seed), "d.yaml");
      threats.insert(static_cast<int>(mt.threats.size()));
      EXPECT_EQ(mt.threats.front().appear_at_s, 0.0);
      for (std::size_t k = 1; k < mt.threats.size(); ++k) {
        EXPECT_GT(mt.threats[k].appear_at_s, mt.threats[k - 1].appear_at_s) << "multi-threat " << seed;
        EXPECT_LE(mt.threats[k].appear_at_s + 60.0, mt.t_max) << "multi-threat " << seed << ": time to escape the last";
      }
    }
    EXPECT_EQ(places, (std::set<std::string>{"corner", "wall", "centre"}));
    EXPECT_EQ(*sizes.begin(), 5U);
    EXPECT_EQ(*sizes.rbegin(), 50U);
    EXPECT_GE(sizes.size(), 10U);
    EXPECT_EQ(*widths.begin(), 50.0);
    EXPECT_EQ(*widths.rbegin(), 150.0);
    EXPECT_GE(*heights.begin(), 50.0);
    EXPECT_LE(*heights.rbegin(), 150.0);
    EXPECT_GE(heights.size(), 8U);
    EXPECT_EQ(*clutter.begin(), 0);
    EXPECT_EQ(*clutter.rbegin(), 12);
    EXPECT_EQ(clutter.size(), 13U);
    EXPECT_EQ(moving, (std::set<int>{2, 3, 4}));
    EXPECT_EQ(threats, (std::set<int>{2, 3, 4}));
  }
}

TEST(CaseValidity, GivenARobotInsideAnObstacleThenInvalid) {
  auto s = world::parse_scenario(generate_case(Family::Clutter, 3), "e.yaml");
  ASSERT_TRUE(check_case(s).ok);
  s.obstacles.push_back({s.robots[2].x + 0.3, s.robots[2].y, 1.0, 0.0, 0.0, false});
  const auto v = check_case(s);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.reason.find("robot"), std::string::npos) << v.reason;
}

TEST(CaseValidity, GivenNoRoomBeyondTheDangerRadiusThenInvalid) {
  auto s = world::parse_scenario(generate_case(Family::ThreatAnywhere, 3), "f.yaml");
  ASSERT_TRUE(check_case(s).ok);
  s.danger_radius = std::hypot(s.arena.width, s.arena.height);  // no point of the arena is that far
  const auto v = check_case(s);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.room_m2, 0.0);
  EXPECT_NE(v.reason.find("reachable ground"), std::string::npos) << v.reason;
}

TEST(CaseValidity, GivenSafeGroundWalledOffFromTheSwarmThenInvalid) {
  // a 40 x 40 m arena, the swarm beside the threat in the left half (no point of
  // which is 25 m from it), a wall of circles along x = 20 cutting it off from
  // the right half
  world::Scenario s;
  s.arena = {40.0, 40.0};
  s.danger_radius = 25.0;
  s.threats.push_back({10.0, 20.0, 0.0});
  s.robots.push_back({1, 12.0, 20.0, 0.0});
  s.robots.push_back({2, 14.0, 21.0, 0.0});
  ASSERT_TRUE(check_case(s).ok) << check_case(s).reason;
  for (double y = 0.5; y < 40.0; y += 1.0) s.obstacles.push_back({20.0, y, 1.0, 0.0, 0.0, false});
  const auto v = check_case(s);
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.reason.find("reachable ground"), std::string::npos) << v.reason;
}

TEST(CaseValidity, GivenNoRobotNearTheThreatThenInvalid) {
  auto s = world::parse_scenario(generate_case(Family::SwarmSize, 4), "g.yaml");
  ASSERT_TRUE(check_case(s).ok);
  s.threats.front().x = s.arena.width - 1.0;
  s.threats.front().y = s.arena.height - 1.0;
  EXPECT_FALSE(check_case(s).ok);
}

}  // namespace
}  // namespace shoal::study
