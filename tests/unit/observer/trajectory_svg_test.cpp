#include "shoal/observer/trajectory_svg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

namespace shoal::observer {
namespace {

/// Builds a RunRecord step by step: robots move in straight lines.
class RunBuilder {
 public:
  RunBuilder(double width, double height, double dt = 1.0) {
    run_.info.arena = {width, height};
    run_.info.dt_s = dt;
    run_.info.robot_radius = 0.2;
    run_.info.sensing_range = 8.0;
    run_.info.scenario_name = "unit";
  }
  RunBuilder& obstacle(double x, double y, double r, double vx = 0.0, double vy = 0.0, bool bounce = false) {
    run_.info.obstacles.push_back({x, y, r, vx, vy, bounce});
    return *this;
  }
  RunBuilder& threat(double x, double y, double at) {
    run_.info.threats.push_back({x, y, at});
    return *this;
  }
  /// Adds a step; `robots` are (id, x, y, mode).
  RunBuilder& step(const std::vector<RobotState>& robots, std::vector<ObstaclePosition> moving = {}) {
    WorldState s;
    s.step = static_cast<std::int64_t>(run_.states.size());
    s.time_s = static_cast<double>(s.step) * run_.info.dt_s;
    s.robots = robots;
    s.moving_obstacles = std::move(moving);
    for (const auto& r : robots) {
      bool known = false;
      for (const auto id : run_.info.robot_ids) known = known || id == r.id;
      if (!known) run_.info.robot_ids.push_back(r.id);
    }
    run_.states.push_back(std::move(s));
    return *this;
  }
  RunRecord build() const { return run_; }

 private:
  RunRecord run_;
};

RobotState robot(std::uint32_t id, double x, double y, Mode mode, RobotStatus status = RobotStatus::Active) {
  RobotState r;
  r.id = id;
  r.x = x;
  r.y = y;
  r.mode = mode;
  r.status = status;
  return r;
}

int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

/// The SVG split into its panels (text of each <g class="panel"> group).
std::vector<std::string> panels(const std::string& svg) {
  std::vector<std::string> out;
  const std::string open = "<g class=\"panel\"";
  for (auto at = svg.find(open); at != std::string::npos;) {
    const auto next = svg.find(open, at + 1);
    out.push_back(svg.substr(at, next == std::string::npos ? std::string::npos : next - at));
    at = next;
  }
  return out;
}

/// The `points` attributes of the trail polylines with the given mode class.
std::vector<std::string> trail_points(const std::string& svg, const std::string& mode) {
  std::vector<std::string> out;
  const std::regex re("<polyline class=\"trail mode-" + mode + "\"[^>]*points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
    out.push_back((*it)[1].str());
  }
  return out;
}

std::vector<std::string> split_points(const std::string& points) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < points.size()) {
    const auto space = points.find(' ', start);
    out.push_back(points.substr(start, space == std::string::npos ? std::string::npos : space - start));
    if (space == std::string::npos) break;
    start = space + 1;
  }
  return out;
}

TEST(TrajectorySvg, GivenAModeChangeMidTrail_WhenDrawn_ThenTheTrailSplitsByModeAtASharedVertex) {
  // given a robot moving 1 m per step, Align for steps 0-4 and Escape from step 5
  RunBuilder b(20.0, 20.0);
  for (int k = 0; k < 10; ++k) b.step({robot(1, 1.0 + k, 5.0, k < 5 ? Mode::Align : Mode::Escape)});
  SvgOptions opts;
  opts.trail_min_step_m = 0.0;
  // when
  const std::string svg = trajectory_svg(b.build(), opts);
  // then one polyline per mode, in the mode's colour, meeting at the step-5 position
  const auto align = trail_points(svg, "align");
  const auto escape = trail_points(svg, "escape");
  ASSERT_EQ(align.size(), 1u);
  ASSERT_EQ(escape.size(), 1u);
  EXPECT_TRUE(trail_points(svg, "follow").empty());
  const auto a = split_points(align[0]);
  const auto e = split_points(escape[0]);
  EXPECT_EQ(a.size(), 6u);  // vertices of steps 0..5 (segments 0-1 .. 4-5 are Align)
  EXPECT_EQ(e.size(), 5u);  // vertices of steps 5..9
  EXPECT_EQ(a.back(), e.front());
  EXPECT_NE(svg.find(std::string("stroke=\"") + std::string(mode_colour(Mode::Escape)) + "\""), std::string::npos);
  EXPECT_NE(svg.find(std::string("stroke=\"") + std::string(mode_colour(Mode::Align)) + "\""), std::string::npos);
}

TEST(TrajectorySvg, GivenSnapshotTimes_WhenDrawn_ThenOnePanelPerTimeLabelledInOrder) {
  RunBuilder b(20.0, 20.0);
  for (int k = 0; k < 10; ++k) b.step({robot(1, 1.0 + k, 5.0, Mode::Follow)});
  SvgOptions opts;
  opts.snapshot_times_s = {0.0, 4.0, 50.0};
  const std::string svg = trajectory_svg(b.build(), opts);
  const auto p = panels(svg);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NE(p[0].find("(a) t = 0.0 s"), std::string::npos);
  EXPECT_NE(p[1].find("(b) t = 4.0 s"), std::string::npos);
  // a time past the end shows the last step and says which time that is
  EXPECT_NE(p[2].find("(c) t = 9.0 s"), std::string::npos);
  // the trail grows with time: panel (a) has no segment yet, (b) 4 segments
  EXPECT_TRUE(trail_points(p[0], "follow").empty());
  ASSERT_EQ(trail_points(p[1], "follow").size(), 1u);
}

TEST(TrajectorySvg, GivenAThreatThatAppearsLater_WhenDrawn_ThenOnlyLaterPanelsShowIt) {
  RunBuilder b(30.0, 30.0);
  b.threat(5.0, 5.0, 0.0).threat(25.0, 25.0, 5.0);
  for (int k = 0; k < 10; ++k) b.step({robot(1, 10.0, 10.0, Mode::Align)});
  SvgOptions opts;
  opts.snapshot_times_s = {2.0, 5.0, 8.0};
  const auto p = panels(trajectory_svg(b.build(), opts));
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(count(p[0], "class=\"threat\""), 1);
  EXPECT_NE(p[0].find(">Threat 1<"), std::string::npos);
  EXPECT_EQ(p[0].find("Threat 2"), std::string::npos);
  EXPECT_EQ(count(p[1], "class=\"threat\""), 2);  // shown from the step it appears
  EXPECT_NE(p[2].find("Threat 2 (5.0 s)"), std::string::npos);
}

TEST(TrajectorySvg, GivenAMovingObstacle_WhenDrawn_ThenItHasASweptPathAndGhostsAtEarlierSnapshots) {
  RunBuilder b(40.0, 40.0);
  b.obstacle(10.0, 10.0, 2.0).obstacle(30.0, 20.0, 1.0, -1.0, 0.0);
  for (int k = 0; k < 10; ++k) b.step({robot(1, 5.0, 30.0, Mode::Align)}, {{1, 30.0 - k, 20.0}});
  SvgOptions opts;
  opts.snapshot_times_s = {0.0, 4.0, 9.0};
  opts.panels_per_row = 1;  // every panel in the first column: left edge at 16 + 34 px
  const std::string svg = trajectory_svg(b.build(), opts);
  const auto p = panels(svg);
  ASSERT_EQ(p.size(), 3u);
  for (const auto& panel : p) EXPECT_EQ(count(panel, "class=\"obstacle-static\""), 1);
  EXPECT_EQ(count(p[0], "class=\"obstacle-ghost\""), 0);
  EXPECT_EQ(count(p[1], "class=\"obstacle-ghost\""), 1);  // at t = 0
  EXPECT_EQ(count(p[2], "class=\"obstacle-ghost\""), 2);  // at t = 0 and t = 4
  EXPECT_EQ(count(p[2], "class=\"obstacle-swept\""), 1);
  EXPECT_EQ(count(p[2], "class=\"obstacle-motion\""), 1);
  // the body is drawn at the recorded position x = 21 m: 40 m over 420 px, x_px = 34 + 16 + 21 * 10.5
  const double expected_px = 16.0 + 34.0 + 21.0 * (420.0 / 40.0);
  char cx[64];
  std::snprintf(cx, sizeof cx, "class=\"obstacle-moving\" cx=\"%.2f\"", expected_px);
  EXPECT_NE(p[2].find(cx), std::string::npos) << cx;
  EXPECT_EQ(svg.find("not recorded"), std::string::npos);
}

TEST(TrajectorySvg, GivenAMovingBox_WhenDrawn_ThenItIsOneRigidPolygonAtItsRecordedPlace) {
  RunBuilder b(40.0, 40.0);
  ObstacleInfo box;  // 4 x 2 about (30, 20), moving left
  box.shape = ShapeKind::Polygon;
  box.x = 30.0;
  box.y = 20.0;
  box.points = {{-2, -1}, {2, -1}, {2, 1}, {-2, 1}};
  box.vx = -1.0;
  RunRecord run = b.build();
  run.info.obstacles.push_back(box);
  for (int k = 0; k < 10; ++k) {
    WorldState s;
    s.step = k;
    s.time_s = k;
    s.robots = {robot(1, 5.0, 30.0, Mode::Align)};
    s.moving_obstacles = {{0, 30.0 - k, 20.0}};
    run.states.push_back(s);
  }
  run.info.robot_ids = {1};
  SvgOptions opts;
  opts.snapshot_times_s = {9.0};
  opts.panels_per_row = 1;
  const std::string svg = trajectory_svg(run, opts);
  // at t = 9 the box spans x in [19, 23], y in [19, 21]: its four corners, in page pixels
  const auto px = [](double x) { return 16.0 + 34.0 + x * (420.0 / 40.0); };
  char corner[96];
  std::snprintf(corner, sizeof corner, "<polygon class=\"obstacle-moving\" points=\"%.2f,", px(19.0));
  EXPECT_NE(svg.find(corner), std::string::npos) << corner;
  EXPECT_EQ(count(svg, "<polygon class=\"obstacle-moving\""), 1);
  EXPECT_EQ(count(svg, "<circle class=\"obstacle-moving\""), 0);
  EXPECT_EQ(count(svg, "class=\"obstacle-motion\""), 1);  // one arrow for the one body
}

TEST(TrajectorySvg, GivenAnArena_WhenDrawn_ThenTheScaleBarIsANiceLengthInMetres) {
  RunBuilder wide(70.0, 70.0);
  wide.step({robot(1, 1.0, 1.0, Mode::Align)});
  EXPECT_NE(trajectory_svg(wide.build()).find(">10 m</text>"), std::string::npos);
  RunBuilder small(7.0, 5.0);
  small.step({robot(1, 1.0, 1.0, Mode::Align)});
  EXPECT_NE(trajectory_svg(small.build()).find(">1 m</text>"), std::string::npos);
}

TEST(TrajectorySvg, GivenMarkupInTheScenarioName_WhenDrawn_ThenItIsEscaped) {
  RunBuilder b(10.0, 10.0);
  b.step({robot(1, 1.0, 1.0, Mode::Align)});
  RunRecord run = b.build();
  run.info.scenario_name = "a<b>&\"c\"";
  const std::string svg = trajectory_svg(run);
  EXPECT_NE(svg.find("a&lt;b&gt;&amp;&quot;c&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("a<b>"), std::string::npos);
  EXPECT_EQ(count(svg, "<g"), count(svg, "</g>"));
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
}

TEST(TrajectorySvg, GivenNoSteps_WhenDrawn_ThenTheArenaIsStillDrawnAndSaysSo) {
  RunBuilder b(10.0, 10.0);
  b.obstacle(5.0, 5.0, 1.0).threat(2.0, 2.0, 0.0);
  const std::string svg = trajectory_svg(b.build());
  EXPECT_EQ(panels(svg).size(), 1u);
  EXPECT_NE(svg.find("no steps recorded"), std::string::npos);
  EXPECT_NE(svg.find("class=\"obstacle-static\""), std::string::npos);
  EXPECT_NE(svg.find(">Threat 1<"), std::string::npos);
}

TEST(TrajectorySvg, GivenALostRobot_WhenDrawn_ThenItsMarkerIsGreyAndTheLegendExplainsIt) {
  RunBuilder b(10.0, 10.0);
  b.step({robot(1, 1.0, 1.0, Mode::Follow), robot(2, 3.0, 3.0, Mode::Follow, RobotStatus::Lost)});
  const std::string svg = trajectory_svg(b.build());
  EXPECT_NE(svg.find("class=\"robot mode-follow lost\" data-robot=\"2\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"robot mode-follow\" data-robot=\"1\""), std::string::npos);
  EXPECT_NE(svg.find(">lost robot<"), std::string::npos);
}

TEST(TrajectorySvg, GivenManyTinySteps_WhenDrawn_ThenTheTrailIsThinnedButKeepsItsEnds) {
  RunBuilder b(10.0, 10.0);
  for (int k = 0; k <= 100; ++k) b.step({robot(1, 1.0 + 0.01 * k, 1.0, Mode::Align)});  // 1 cm per step
  SvgOptions opts;
  opts.trail_min_step_m = 0.1;
  const auto pts = trail_points(trajectory_svg(b.build(), opts), "align");
  ASSERT_EQ(pts.size(), 1u);
  const auto v = split_points(pts[0]);
  EXPECT_LE(v.size(), 12u);
  EXPECT_GE(v.size(), 10u);
  opts.trail_min_step_m = 0.0;
  const auto all = split_points(trail_points(trajectory_svg(b.build(), opts), "align")[0]);
  EXPECT_EQ(all.size(), 101u);
  EXPECT_EQ(v.front(), all.front());
  EXPECT_EQ(v.back(), all.back());
}

TEST(SuggestedSnapshotTimes, GivenALaterThreat_WhenSuggesting_ThenPanelsShowStartReactionEndAndBetween) {
  RunBuilder b(10.0, 10.0);
  b.threat(1.0, 1.0, 0.0).threat(9.0, 9.0, 25.0);
  for (int k = 0; k <= 60; ++k) b.step({robot(1, 5.0, 5.0, Mode::Align)});
  EXPECT_EQ(suggested_snapshot_times(b.build()), (std::vector<double>{0.0, 13.0, 26.0, 43.0, 60.0}));
}

TEST(SuggestedSnapshotTimes, GivenOneStepOrNone_WhenSuggesting_ThenAtMostOneTime) {
  RunBuilder one(10.0, 10.0);
  one.step({robot(1, 5.0, 5.0, Mode::Align)});
  EXPECT_EQ(suggested_snapshot_times(one.build()), (std::vector<double>{0.0}));
  EXPECT_TRUE(suggested_snapshot_times(RunBuilder(10.0, 10.0).build()).empty());
}

TEST(ObstaclePosition, GivenNoRecordedPosition_WhenABouncingObstacleHitsAWall_ThenItIsReflected) {
  RunBuilder b(10.0, 10.0);
  b.obstacle(8.0, 5.0, 1.0, 1.0, 0.0, true);
  for (int k = 0; k < 4; ++k) b.step({robot(1, 1.0, 1.0, Mode::Align)});
  const RunRecord run = b.build();
  bool exact = true;
  const Point p = obstacle_position(run, 3, 0, &exact);  // t = 3 s: 8 + 3 = 11 -> reflected at 9 -> 7
  EXPECT_FALSE(exact);
  EXPECT_NEAR(p.x, 7.0, 1e-12);
  EXPECT_NEAR(p.y, 5.0, 1e-12);
}

TEST(StateIndexAt, GivenFloatNoiseInStepTimes_WhenLookingUpATime_ThenTheStepStampedThenIsFound) {
  RunRecord run;
  for (int k = 0; k < 5; ++k) {
    WorldState s;
    s.step = k;
    s.time_s = k * 0.1;  // 0.30000000000000004 at k = 3
    run.states.push_back(s);
  }
  EXPECT_EQ(state_index_at(run, -1.0), 0u);
  EXPECT_EQ(state_index_at(run, 0.3), 3u);
  EXPECT_EQ(state_index_at(run, 0.35), 3u);
  EXPECT_EQ(state_index_at(run, 9.0), 4u);
}

}  // namespace
}  // namespace shoal::observer
