// Scenario YAML: the paper's scenarios load, and every bad input is named as
// file:line: field: reason. (A larger corpus of bad files comes with another
// issue; these are representative cases.)
#include "shoal/world/scenario_loader.hpp"

#include "shoal/world/shape.hpp"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace shoal::world {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SHOAL_SOURCE_DIR) / "deploy/scenarios";

/// A small valid scenario, one YAML line per entry (line N is lines[N-1]),
/// edited line by line so each case says exactly what it breaks.
class ScenarioText {
 public:
  ScenarioText()
      : lines_{
            "name: t",                  // 1
            "arena:",                   // 2
            "  width: 20",              // 3
            "  height: 10",             // 4
            "threats:",                 // 5
            "  - position: [2, 2]",     // 6
            "robots:",                  // 7
            "  - id: 1",                // 8
            "    position: [10, 5]",    // 9
            "  - id: 2",                // 10
            "    position: [12, 5]",    // 11
            "obstacles:",               // 12
            "  - circle:",              // 13
            "      center: [5, 8]",     // 14
            "      radius: 1",          // 15
        } {}
  ScenarioText& set(int line, std::string text) {
    lines_.at(static_cast<std::size_t>(line - 1)) = std::move(text);
    return *this;
  }
  ScenarioText& insert_after(int line, std::string text) {
    lines_.insert(lines_.begin() + line, std::move(text));
    return *this;
  }
  ScenarioText& append(std::string text) {
    lines_.push_back(std::move(text));
    return *this;
  }
  ScenarioText& drop(int first, int last) {
    lines_.erase(lines_.begin() + (first - 1), lines_.begin() + last);
    return *this;
  }
  std::string text() const {
    std::string t;
    for (const auto& l : lines_) t += l + "\n";
    return t;
  }
  /// The ScenarioError message ("" if it parses).
  std::string error() const {
    try {
      parse_scenario(text(), "s.yaml");
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }

 private:
  std::vector<std::string> lines_;
};

TEST(ScenarioLoader, GivenTheBaseText_WhenParsed_ThenItIsValidWithDefaultsForWhatIsLeftOut) {
  const Scenario s = parse_scenario(ScenarioText().text(), "s.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.arena.width, 20.0);
  EXPECT_EQ(s.arena.height, 10.0);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[1].x, 12.0);
  ASSERT_EQ(s.threats.size(), 1u);
  EXPECT_EQ(s.threats[0].appear_at_s, 0.0);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].radius, 1.0);
  EXPECT_EQ(s.dt, 0.1);
  EXPECT_EQ(s.sensing_range, 8.0);
  EXPECT_EQ(s.max_speed, 1.4);
  EXPECT_EQ(s.source_text, ScenarioText().text());
}

TEST(ScenarioLoader, GivenThePapersStaticScenario_WhenLoaded_ThenItHasThirteenRobotsAndTheThreatAt15_15) {
  const Scenario s = load_scenario(kScenarios / "static.yaml");
  EXPECT_EQ(s.robots.size(), 13u);
  ASSERT_FALSE(s.threats.empty());
  EXPECT_EQ(s.threats[0].x, 15.0);
  EXPECT_EQ(s.threats[0].y, 15.0);
  EXPECT_FALSE(s.obstacles.empty());
  EXPECT_TRUE(std::is_sorted(s.robots.begin(), s.robots.end(),
                             [](const RobotSpawn& a, const RobotSpawn& b) { return a.id < b.id; }));
  for (const auto& o : s.obstacles) EXPECT_EQ(o.vx, 0.0);  // static obstacles only
}

TEST(ScenarioLoader, GivenThePapersMovingScenario_WhenLoaded_ThenSomeObstacleMoves) {
  const auto file = kScenarios / "moving.yaml";
  ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing (the scenario of the paper's Fig. 5)";
  const Scenario s = load_scenario(file);
  EXPECT_TRUE(std::any_of(s.obstacles.begin(), s.obstacles.end(), [](const ObstacleInfo& o) { return o.vx < 0.0; }))
      << "an obstacle that moves left across the escape route";
}

TEST(ScenarioLoader, GivenThePapersNewThreatsScenario_WhenLoaded_ThenThreatsAppearAt25And41Seconds) {
  const auto file = kScenarios / "new-threats.yaml";
  ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing (the scenario of the paper's Fig. 6)";
  const Scenario s = load_scenario(file);
  std::vector<double> times;
  for (const auto& t : s.threats) times.push_back(t.appear_at_s);
  EXPECT_NE(std::find(times.begin(), times.end(), 25.0), times.end());
  EXPECT_NE(std::find(times.begin(), times.end(), 41.0), times.end());
}

TEST(ScenarioLoader, GivenABoxAndAWall_WhenLoaded_ThenEachIsOneExactShapeAboutTheCentreOfItsBoundingBox) {
  const Scenario s = parse_scenario(ScenarioText()
                                        .set(13, "  - box: {min: [14, 1], max: [18, 3]}")
                                        .set(14, "  - wall: {from: [1, 9], to: [7, 9], thickness: 0.5}")
                                        .set(15, "")
                                        .text(),
                                    "s.yaml");
  ASSERT_EQ(s.obstacles.size(), 2u);
  const ObstacleInfo& box = s.obstacles[0];
  EXPECT_EQ(box.shape, ShapeKind::Polygon);
  EXPECT_EQ(box.x, 16.0);
  EXPECT_EQ(box.y, 2.0);
  EXPECT_EQ(box.points, (std::vector<Vec2>{{-2, -1}, {2, -1}, {2, 1}, {-2, 1}}));
  EXPECT_DOUBLE_EQ(area(shape_of(box)), 8.0);
  const ObstacleInfo& wall = s.obstacles[1];
  EXPECT_EQ(wall.shape, ShapeKind::Wall);
  EXPECT_EQ(wall.radius, 0.25);
  EXPECT_EQ(wall.x, 4.0);
  EXPECT_EQ(wall.y, 9.0);
  EXPECT_EQ(wall.points, (std::vector<Vec2>{{-3, 0}, {3, 0}}));
  // the wall is every point within 0.25 m of its segment: the same extent its old circles had
  EXPECT_DOUBLE_EQ(signed_distance(shape_of(wall), {0.0, 9.0}), 0.75);
  EXPECT_DOUBLE_EQ(signed_distance(shape_of(wall), {4.0, 8.0}), 0.75);
}

TEST(ScenarioLoader, GivenARotatedBoxAPolygonAndAPath_WhenLoaded_ThenTheShapesAreExactAndThePathIsKept) {
  const Scenario s = parse_scenario(ScenarioText()
                                        .set(13, "  - box: {center: [15, 5], size: [4, 2], angle: 90}")
                                        .set(14, "  - polygon: {vertices: [[1, 1], [1, 4], [4, 4], [4, 3], [2, 3], [2, 1]]}")
                                        .set(15, "    path: {waypoints: [[6, 3], [6, 6]], speed: 0.5, loop: true}")
                                        .text(),
                                    "s.yaml");
  ASSERT_EQ(s.obstacles.size(), 2u);
  const Shape rotated = shape_of(s.obstacles[0]);
  EXPECT_DOUBLE_EQ(area(rotated), 8.0);
  const Bounds b = bounds(rotated);  // 4 x 2 turned a quarter: 2 wide, 4 tall
  EXPECT_NEAR(b.min.x, 14.0, 1e-12);
  EXPECT_NEAR(b.max.y, 7.0, 1e-12);
  const ObstacleInfo& poly = s.obstacles[1];
  EXPECT_EQ(poly.shape, ShapeKind::Polygon);
  EXPECT_GT(polygon_signed_area(shape_of(poly).points), 0.0) << "written clockwise, stored counter-clockwise";
  EXPECT_DOUBLE_EQ(area(shape_of(poly)), 5.0);
  EXPECT_EQ(poly.x, 2.5);  // the centre of its bounding box [1, 4] x [1, 4]
  EXPECT_EQ(poly.waypoints, (std::vector<Vec2>{{6, 3}, {6, 6}}));
  EXPECT_EQ(poly.path_speed, 0.5);
  EXPECT_TRUE(poly.loop);
  EXPECT_TRUE(moves(poly));
}

TEST(ScenarioErrors, GivenBadNewShapesAndPaths_WhenParsed_ThenEachIsNamed) {
  EXPECT_EQ(ScenarioText().set(13, "  - polygon: {vertices: [[1, 1], [4, 4], [4, 1], [1, 4]]}").set(14, "").set(15, "").error(),
            "s.yaml:13: obstacles[0].polygon.vertices: edges cross or touch (not a simple polygon)");
  EXPECT_EQ(ScenarioText().set(13, "  - polygon: {vertices: [[1, 1], [4, 4]]}").set(14, "").set(15, "").error(),
            "s.yaml:13: obstacles[0].polygon.vertices: must be a list of at least 3 points [x, y]");
  EXPECT_EQ(ScenarioText().set(13, "  - box: {center: [5, 5], size: [0, 2]}").set(14, "").set(15, "").error(),
            "s.yaml:13: obstacles[0].box.size: must be > 0 in x and y");
  EXPECT_EQ(ScenarioText().set(13, "  - box: {center: [5, 5], size: [1, 2], min: [1, 1]}").set(14, "").set(15, "").error(),
            "s.yaml:13: obstacles[0].box.max: is missing");
  EXPECT_EQ(ScenarioText().append("    velocity: [1, 0]").append("    path: {waypoints: [[6, 3]], speed: 1}").error(),
            "s.yaml:17: obstacles[0].path: cannot be combined with velocity");
  EXPECT_EQ(ScenarioText().append("    path: {waypoints: [[60, 3]], speed: 1}").error(),
            "s.yaml:16: obstacles[0].path.waypoints[0]: (60, 3) is outside the arena");
  EXPECT_EQ(ScenarioText().append("    path: {waypoints: [[6, 3]], speed: 0}").error(),
            "s.yaml:16: obstacles[0].path.speed: must be > 0 (got 0)");
  EXPECT_EQ(ScenarioText().append("    path: {waypoints: [], speed: 1}").error(),
            "s.yaml:16: obstacles[0].path.waypoints: must be a non-empty list of points [x, y]");
  // a robot inside a rotated box's corner region that its bounding box alone would not decide
  EXPECT_EQ(ScenarioText().set(11, "    position: [15, 6.5]").append("  - box: {center: [15, 5], size: [4, 2], angle: 90}").error(),
            "s.yaml:11: robots[1].position: (15, 6.5) is inside obstacle 1 (the box spanning (14, 3) to (16, 7))");
}

TEST(ScenarioLoader, GivenRandomRobots_WhenLoadedTwiceWithTheSameSeed_ThenThePlacementIsIdenticalAndValid) {
  const auto text = ScenarioText()
                        .drop(7, 11)
                        .append("seed: 42")
                        .append("robots:")
                        .append("  random: {count: 12, region: {min: [8, 1], max: [19, 9]}}")
                        .text();
  const Scenario a = parse_scenario(text, "s.yaml");
  const Scenario b = parse_scenario(text, "s.yaml");
  ASSERT_EQ(a.robots.size(), 12u);
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].id, i + 1);
    EXPECT_EQ(a.robots[i].x, b.robots[i].x);
    EXPECT_EQ(a.robots[i].y, b.robots[i].y);
    EXPECT_GE(a.robots[i].x, 8.0);
    EXPECT_LE(a.robots[i].x, 19.0);
  }
}

// ---------------------------------------------------------------------------
// Errors: file:line: field: reason.

TEST(ScenarioErrors, GivenAnUnknownTopLevelKey_WhenParsed_ThenItIsNamedWithItsLine) {
  EXPECT_EQ(ScenarioText().append("colour: red").error(), "s.yaml:16: colour: unknown key");
}

TEST(ScenarioErrors, GivenAnUnknownNestedKey_WhenParsed_ThenItIsNamedWithItsDottedPath) {
  EXPECT_EQ(ScenarioText().insert_after(4, "  depth: 10").error(), "s.yaml:5: arena.depth: unknown key");
  EXPECT_EQ(ScenarioText().append("  - circle: {center: [15, 8], radius: 1}").append("    colour: red").error(),
            "s.yaml:17: obstacles[1].colour: unknown key");
  EXPECT_EQ(ScenarioText().set(9, "    pos: [10, 5]").error(), "s.yaml:8: robots[0].position: is missing");
}

TEST(ScenarioErrors, GivenAWrongType_WhenParsed_ThenTheFieldAndLineAreNamed) {
  EXPECT_EQ(ScenarioText().set(3, "  width: wide").error(), "s.yaml:3: arena.width: must be a number");
  EXPECT_EQ(ScenarioText().set(9, "    position: 10").error(), "s.yaml:9: robots[0].position: must be a pair [x, y]");
  EXPECT_EQ(ScenarioText().set(5, "threats: 3").set(6, "").error(), "s.yaml:5: threats: must be a non-empty list");
  EXPECT_EQ(ScenarioText().set(3, "  width: .inf").error(), "s.yaml:3: arena.width: must be finite");
}

TEST(ScenarioErrors, GivenNegativeSizes_WhenParsed_ThenTheyAreRejected) {
  EXPECT_EQ(ScenarioText().set(3, "  width: -5").error(), "s.yaml:3: arena.width: must be > 0 (got -5)");
  EXPECT_EQ(ScenarioText().set(15, "      radius: -1").error(), "s.yaml:15: obstacles[0].circle.radius: must be > 0 (got -1)");
  EXPECT_EQ(ScenarioText().append("robot_radius: -0.2").error(), "s.yaml:16: robot_radius: must be > 0 (got -0.2)");
  EXPECT_EQ(ScenarioText().append("dt: 0").error(), "s.yaml:16: dt: must be > 0 (got 0)");
}

TEST(ScenarioErrors, GivenARobotOutsideTheArena_WhenParsed_ThenItsPositionIsRejected) {
  EXPECT_EQ(ScenarioText().set(9, "    position: [30, 5]").error(),
            "s.yaml:9: robots[0].position: (30, 5) is outside the arena (robot radius 0.2)");
  // touching the wall with its body counts as outside
  EXPECT_EQ(ScenarioText().set(11, "    position: [12, 9.9]").error(),
            "s.yaml:11: robots[1].position: (12, 9.9) is outside the arena (robot radius 0.2)");
}

TEST(ScenarioErrors, GivenARobotInsideAnObstacle_WhenParsed_ThenItsPositionIsRejected) {
  EXPECT_EQ(ScenarioText().set(11, "    position: [5.5, 8]").error(),
            "s.yaml:11: robots[1].position: (5.5, 8) is inside obstacle 0 (the circle at (5, 8), radius 1)");
  // its body overlapping the obstacle's edge also counts
  EXPECT_EQ(ScenarioText().set(11, "    position: [6.1, 8]").error(),
            "s.yaml:11: robots[1].position: (6.1, 8) is inside obstacle 0 (the circle at (5, 8), radius 1)");
}

TEST(ScenarioErrors, GivenARobotInsideABox_WhenParsed_ThenItIsInsideTheBox) {
  // (13, 6) was in the 0.207 m gap between four of the box's old 1 m circles
  EXPECT_EQ(ScenarioText().set(11, "    position: [13, 6]").append("  - box: {min: [12, 5], max: [15, 8]}").error(),
            "s.yaml:11: robots[1].position: (13, 6) is inside obstacle 1 (the box spanning (12, 5) to (15, 8))");
  // a body touching the box's edge from outside counts too
  EXPECT_NE(ScenarioText().set(11, "    position: [11.9, 6]").append("  - box: {min: [12, 5], max: [15, 8]}").error(),
            "");
}

TEST(ScenarioErrors, GivenAKeyTwice_WhenParsed_ThenTheSecondIsRejected) {
  EXPECT_EQ(ScenarioText().insert_after(4, "  width: 30").error(), "s.yaml:5: arena.width: duplicate key");
  EXPECT_EQ(ScenarioText().append("name: u").error(), "s.yaml:16: name: duplicate key");
}

TEST(ScenarioErrors, GivenAnEmptyOrNonScalarKey_WhenParsed_ThenTheKeyIsNamed) {
  EXPECT_EQ(ScenarioText().append("\"\": 1").error(), "s.yaml:16: \"\": unknown key");
  EXPECT_EQ(ScenarioText().append("? [a, b]").append(": 1").error(), "s.yaml:16: (key): must be a scalar");
  // control bytes are escaped: a NUL would cut the message short
  EXPECT_EQ(ScenarioText().append(std::string("\"a\\x00\\x0f\": 1")).error(), "s.yaml:16: \"a\\x00\\x0f\": unknown key");
  // a key the message could not delimit is quoted too (found by fuzz_replay: `": 3` gave "s.yaml:8: : 3 : ...")
  EXPECT_EQ(ScenarioText().append("\": 3\": 1").error(), "s.yaml:16: \": 3\": unknown key");
  EXPECT_EQ(ScenarioText().append("\" a\\\"b\": 1").error(), "s.yaml:16: \" a\\\"b\": unknown key");
}

TEST(ScenarioErrors, GivenAnEmptyDocument_WhenParsed_ThenLineOneIsNamed) {
  EXPECT_EQ(ScenarioText().drop(1, 15).append("# nothing").error(), "s.yaml:1: (root): must be a mapping");
}

TEST(ScenarioErrors, GivenTheOldCellSize_WhenParsed_ThenItIsAcceptedAndChangesNothing) {
  // boxes used to be cut into circles of `cell`; a tiny cell asked for 1e8 of them
  const Scenario tiny =
      parse_scenario(ScenarioText().append("  - box: {min: [14, 1], max: [15, 2]}").append("cell: 0.0001").text(), "s.yaml");
  const Scenario plain = parse_scenario(ScenarioText().append("  - box: {min: [14, 1], max: [15, 2]}").text(), "s.yaml");
  ASSERT_EQ(tiny.obstacles.size(), 2u);
  EXPECT_EQ(tiny.obstacles[1].points, plain.obstacles[1].points);
  EXPECT_EQ(ScenarioText().append("cell: 0").error(), "s.yaml:16: cell: must be > 0 (got 0)");
  EXPECT_EQ(ScenarioText().append("  - wall: {from: [1, 1], to: [19, 1], thickness: 0.000001}").error(), "");
}

TEST(ScenarioErrors, GivenDuplicateIds_WhenParsed_ThenTheSecondIsRejected) {
  EXPECT_EQ(ScenarioText().set(10, "  - id: 1").error(), "s.yaml:10: robots[1].id: duplicate id 1");
}

TEST(ScenarioErrors, GivenBadIds_WhenParsed_ThenTheyAreRejected) {
  EXPECT_EQ(ScenarioText().set(10, "  - id: 0").error(), "s.yaml:10: robots[1].id: must be an integer in [1, 1e9]");
  EXPECT_EQ(ScenarioText().set(10, "  - id: 2.5").error(), "s.yaml:10: robots[1].id: must be an integer in [1, 1e9]");
}

TEST(ScenarioErrors, GivenOverlappingRobots_WhenParsed_ThenTheyAreRejected) {
  const std::string e = ScenarioText().set(11, "    position: [10.3, 5]").error();
  EXPECT_EQ(e.rfind("s.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("robots: robots 1 and 2 overlap"), std::string::npos) << e;
}

TEST(ScenarioErrors, GivenAThreatOutsideTheArena_WhenParsed_ThenItsPositionIsRejected) {
  EXPECT_EQ(ScenarioText().set(6, "  - position: [25, 2]").error(),
            "s.yaml:6: threats[0].position: (25, 2) is outside the arena");
  EXPECT_EQ(ScenarioText().set(6, "  - position: [2, -0.5]").error(),
            "s.yaml:6: threats[0].position: (2, -0.5) is outside the arena");
}

TEST(ScenarioErrors, GivenAThreatAppearingAfterTMax_WhenParsed_ThenItIsRejected) {
  EXPECT_EQ(ScenarioText().set(6, "  - {position: [2, 2], appear_at: 500}").error(),
            "s.yaml:6: threats[0].appear_at: 500 s is after t_max");
}

TEST(ScenarioErrors, GivenAnObstacleWithTwoShapesOrNone_WhenParsed_ThenItIsRejected) {
  EXPECT_EQ(ScenarioText().append("    box: {min: [1, 1], max: [2, 2]}").error(),
            "s.yaml:13: obstacles[0]: needs exactly one of circle, box, polygon, wall");
  EXPECT_EQ(ScenarioText().append("  - velocity: [1, 0]").error(),
            "s.yaml:16: obstacles[1]: needs exactly one of circle, box, polygon, wall");
}

TEST(ScenarioErrors, GivenAMissingSection_WhenParsed_ThenItIsNamed) {
  EXPECT_EQ(ScenarioText().drop(2, 4).error(), "s.yaml:1: arena: is missing");
  EXPECT_EQ(ScenarioText().drop(7, 11).error(), "s.yaml:1: robots: is missing");
}

TEST(ScenarioErrors, GivenBrokenYaml_WhenParsed_ThenTheSyntaxErrorHasALine) {
  const std::string e = ScenarioText().set(9, "    position: [10, 5").error();
  EXPECT_EQ(e.rfind("s.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("(syntax)"), std::string::npos) << e;
}

TEST(ScenarioErrors, GivenAMissingFile_WhenLoaded_ThenTheErrorNamesIt) {
  try {
    load_scenario("/nonexistent/x.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.yaml: cannot be read");
  }
}

TEST(ScenarioLoader, GivenABesideSwarmThreat_WhenLoaded_ThenItHasAPlacementAndNoFixedPosition) {
  ScenarioText t;
  t.insert_after(6, "  - {beside_swarm: {ahead: 1.5, side: -4}, appear_at: 3}");
  const Scenario b = parse_scenario(t.text(), "s.yaml");
  ASSERT_EQ(b.threats.size(), 2u);
  ASSERT_EQ(b.threat_placements.size(), 2u);
  EXPECT_FALSE(b.threat_placements[0].has_value());
  ASSERT_TRUE(b.threat_placements[1].has_value());
  EXPECT_DOUBLE_EQ(b.threat_placements[1]->ahead, 1.5);
  EXPECT_DOUBLE_EQ(b.threat_placements[1]->side, -4.0);
  EXPECT_DOUBLE_EQ(b.threats[1].appear_at_s, 3.0);
}

TEST(ScenarioLoader, GivenAThreatWithBothOrNeitherPlacement_WhenLoaded_ThenTheErrorNamesTheThreat) {
  EXPECT_EQ(ScenarioText().insert_after(6, "  - {position: [3, 3], beside_swarm: {side: 4}}").error(),
            "s.yaml:7: threats[1]: needs exactly one of position or beside_swarm");
  EXPECT_EQ(ScenarioText().insert_after(6, "  - {appear_at: 2}").error(),
            "s.yaml:7: threats[1]: needs exactly one of position or beside_swarm");
  EXPECT_NE(ScenarioText().insert_after(6, "  - {beside_swarm: {ahead: 1}}").error().find("threats[1].beside_swarm.side: is missing"),
            std::string::npos);
  EXPECT_NE(ScenarioText().insert_after(6, "  - {beside_swarm: {side: 1, over: 2}}").error().find("beside_swarm.over: unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace shoal::world
