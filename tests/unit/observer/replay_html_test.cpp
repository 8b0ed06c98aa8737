#include "shoal/observer/replay_html.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace shoal::observer {
namespace {

using nlohmann::json;

RunRecord small_run(int steps, int robots) {
  RunRecord run;
  run.info.scenario_name = "unit";
  run.info.arena = {20.0, 10.0};
  run.info.dt_s = 0.1;
  run.info.robot_radius = 0.2;
  for (int i = 1; i <= robots; ++i) run.info.robot_ids.push_back(static_cast<std::uint32_t>(i));
  for (int k = 0; k < steps; ++k) {
    WorldState s;
    s.step = k;
    s.time_s = 0.1 * k;
    for (int i = 1; i <= robots; ++i) {
      RobotState r;
      r.id = static_cast<std::uint32_t>(i);
      r.x = 1.0 + 0.01 * k;
      r.y = static_cast<double>(i);
      r.mode = k < steps / 2 ? Mode::Align : Mode::Follow;
      s.robots.push_back(r);
    }
    run.states.push_back(s);
  }
  return run;
}

/// The JSON embedded in the page, parsed back.
json embedded(const std::string& page) {
  const std::string open = "<script id=\"shoal-run-data\" type=\"application/json\">";
  const auto begin = page.find(open);
  EXPECT_NE(begin, std::string::npos);
  const auto end = page.find("</script>", begin);
  EXPECT_NE(end, std::string::npos);
  return json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

std::vector<std::int8_t> base64_bytes(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : 63;
  };
  std::vector<std::int8_t> out;
  int bits = 0, acc = 0;
  for (const char c : text) {
    if (c == '=') break;
    acc = (acc << 6) | value(c);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::int8_t>(static_cast<std::uint8_t>((acc >> bits) & 0xFF)));
    }
  }
  return out;
}

TEST(ReplayHtml, GivenARun_WhenRendered_ThenThePageIsSelfContainedWithTheDataEmbedded) {
  const std::string page = replay_html(small_run(10, 2));
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(page.find("__SHOAL_RUN_DATA__"), std::string::npos);
  EXPECT_EQ(page.find("__SHOAL_TITLE__"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_EQ(page.find(" href="), std::string::npos);
  EXPECT_NE(page.find("<title>shoal replay \xE2\x80\x94 unit</title>"), std::string::npos);
  const json data = embedded(page);
  EXPECT_EQ(data["format"], "shoal.replay/1");
  EXPECT_EQ(data["t"].size(), 10u);
  EXPECT_EQ(data["robots"].size(), 2u);
  EXPECT_EQ(data["stride"], 1);
  EXPECT_TRUE(data["notes"].empty());
}

TEST(ReplayHtml, GivenPositionsAndAngles_WhenEmbedded_ThenTheyAreRoundedToMillimetresAndMilliradians) {
  RunRecord run = small_run(2, 1);
  run.states[1].robots[0].x = 1.23456;
  run.states[1].robots[0].y = -0.0004;
  run.states[1].robots[0].heading = 0.5;
  run.states[1].robots[0].alpha_attraction = 0.7777;
  run.states[1].robots[0].hierarchy = 3;
  const json data = json::parse(replay_data_json(run));
  const json& r = data["robots"][0];
  EXPECT_EQ(r["x"][1], 1235);
  EXPECT_EQ(r["y"][1], 0);
  EXPECT_EQ(r["h"][1], 500);
  EXPECT_EQ(r["a"][1], 778);
  EXPECT_EQ(r["k"][1], 3);
  EXPECT_EQ(r["m"][1], static_cast<int>(Mode::Follow));  // small_run: second half Follow
  EXPECT_EQ(data["t"][1], 100);
  EXPECT_EQ(data["info"]["arena"], json::array({20000, 10000}));
}

TEST(ReplayHtml, GivenAHugeRun_WhenEmbedded_ThenStepsAreSubsampledKeepingTheLastAndThePageSaysSo) {
  ReplayOptions opts;
  opts.max_robot_samples = 50;  // 2 robots x 101 steps = 202 samples -> stride 5
  const json data = json::parse(replay_data_json(small_run(101, 2), opts));
  EXPECT_EQ(data["stride"], 5);
  EXPECT_EQ(data["total_steps"], 101);
  const auto& steps = data["step"];
  ASSERT_EQ(steps.size(), 21u);  // 0, 5, ..., 100
  EXPECT_EQ(steps.front(), 0);
  EXPECT_EQ(steps.back(), 100);
  ASSERT_EQ(data["notes"].size(), 1u);
  EXPECT_NE(data["notes"][0].get<std::string>().find("1 in every 5 steps shown (21 of 101)"), std::string::npos);
  // stride 7 over 101 steps does not end on the last step: it is appended
  opts.max_robot_samples = 30;
  const json data7 = json::parse(replay_data_json(small_run(101, 2), opts));
  EXPECT_EQ(data7["stride"], 7);
  EXPECT_EQ(data7["step"].back(), 100);
}

TEST(ReplayHtml, GivenALandscape_WhenEmbedded_ThenItIsLogQuantisedWithSignAndScale) {
  RunRecord run = small_run(3, 1);
  LandscapeFrame f;
  f.step = 2;
  f.width = 2;
  f.height = 2;
  f.origin_x = 0.5;
  f.origin_y = 0.5;
  f.cell_size = 1.0;
  f.activity = {0.5, -0.5, 0.0, 0.5e-3};
  run.landscapes[1].push_back(f);
  const json data = json::parse(replay_data_json(run));
  const json& frames = data["landscapes"]["1"];
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0]["t"], 200);  // step 2 at 0.2 s
  EXPECT_EQ(frames[0]["w"], 2);
  EXPECT_EQ(frames[0]["ox"], 500);
  EXPECT_DOUBLE_EQ(frames[0]["scale"].get<double>(), 0.5);
  const auto q = base64_bytes(frames[0]["q"].get<std::string>());
  ASSERT_EQ(q.size(), 4u);
  EXPECT_EQ(q[0], 127);   // the maximum
  EXPECT_EQ(q[1], -127);  // negative activity keeps its sign
  EXPECT_EQ(q[2], 0);
  EXPECT_EQ(q[3], 79);    // 3 decades below the maximum: 127 * (8 - 3) / 8 = 79.4
  EXPECT_EQ(data["landscape_decades"], 8.0);
}

TEST(ReplayHtml, GivenManyLandscapeFrames_WhenOverBudget_ThenFramesAreSubsampledAndThePageSaysSo) {
  RunRecord run = small_run(100, 1);
  for (int k = 0; k < 100; ++k) {
    LandscapeFrame f;
    f.step = k;
    f.width = 10;
    f.height = 10;
    f.cell_size = 1.0;
    f.activity.assign(100, 0.1);
    run.landscapes[1].push_back(f);
  }
  ReplayOptions opts;
  opts.max_landscape_cells = 2'000;  // 10'000 cells recorded -> every 5th frame
  const json data = json::parse(replay_data_json(run, opts));
  EXPECT_EQ(data["landscapes"]["1"].size(), 21u);  // 0, 5, ..., 95 and the last (99)
  EXPECT_EQ(data["landscapes"]["1"].back()["step"], 99);
  bool noted = false;
  for (const auto& n : data["notes"]) noted = noted || n.get<std::string>().find("Landscape of robot 1") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(ReplayHtml, GivenAScriptTagInTheScenarioName_WhenRendered_ThenItCannotCloseTheDataElement) {
  RunRecord run = small_run(2, 1);
  run.info.scenario_name = "</script><script>alert(1)</script>";
  const std::string page = replay_html(run);
  EXPECT_EQ(page.find("</script><script>alert(1)"), std::string::npos);
  EXPECT_EQ(embedded(page)["info"]["scenario"], run.info.scenario_name);
  EXPECT_NE(page.find("<title>shoal replay \xE2\x80\x94 &lt;/script&gt;"), std::string::npos);
}

TEST(ReplayHtml, GivenMovingObstaclesThreatsAndEvents_WhenEmbedded_ThenEachFrameHasThePositions) {
  RunRecord run = small_run(4, 1);
  run.info.obstacles = {{5.0, 5.0, 1.0, 0.0, 0.0, false}, {10.0, 5.0, 1.0, -1.0, 0.0, true}};
  run.info.threats = {{2.0, 2.0, 0.0}, {8.0, 8.0, 0.25}};
  for (std::size_t k = 0; k < run.states.size(); ++k) {
    run.states[k].moving_obstacles.push_back({1, 10.0 - 0.1 * static_cast<double>(k), 5.0});
  }
  run.states[3].events.push_back({EventKind::ThreatAppeared, 0, 1, ""});
  const json data = json::parse(replay_data_json(run));
  ASSERT_EQ(data["moving"].size(), 1u);
  EXPECT_EQ(data["moving"][0]["index"], 1);
  EXPECT_EQ(data["moving"][0]["x"], json::array({10000, 9900, 9800, 9700}));
  // [x, y, radius, vx, vy, bounce, moves, outline]: a circle has no outline list
  EXPECT_EQ(data["obstacles"][1], json::array({10000, 5000, 1000, -1000, 0, 1, 1, json::array()}));
  EXPECT_EQ(data["threats"][1], json::array({8000, 8000, 250}));
  ASSERT_EQ(data["events"].size(), 1u);
  EXPECT_EQ(data["events"][0][1], "threat_appeared");
  EXPECT_EQ(data["events"][0][0], 300);
  EXPECT_TRUE(data["notes"].empty());  // positions were recorded: no fallback note
}

TEST(ReplayHtml, GivenABoxAndAWall_WhenEmbedded_ThenEachCarriesItsTrueOutlineRelativeToItsReferencePoint) {
  RunRecord run = small_run(2, 1);
  ObstacleInfo box;
  box.shape = ShapeKind::Polygon;
  box.x = 5.0;
  box.y = 5.0;
  box.points = {{-2, -1}, {2, -1}, {2, 1}, {-2, 1}};
  ObstacleInfo wall;
  wall.shape = ShapeKind::Wall;
  wall.x = 10.0;
  wall.y = 5.0;
  wall.radius = 0.5;
  wall.points = {{-3, 0}, {3, 0}};
  run.info.obstacles = {box, wall};
  const json data = json::parse(replay_data_json(run));
  EXPECT_EQ(data["obstacles"][0][7], json::array({-2000, -1000, 2000, -1000, 2000, 1000, -2000, 1000}));
  EXPECT_EQ(data["obstacles"][0][6], 0);
  // the stadium: every outline vertex 0.5 m from the segment (-3, 0)-(3, 0), to the millimetre
  const json& ring = data["obstacles"][1][7];
  ASSERT_GT(ring.size(), 16u);
  for (std::size_t k = 0; k + 1 < ring.size(); k += 2) {
    const double x = ring[k].get<double>() / 1000.0, y = ring[k + 1].get<double>() / 1000.0;
    const double d = std::abs(x) <= 3.0 ? std::abs(y) : std::hypot(std::abs(x) - 3.0, y);
    EXPECT_NEAR(d, 0.5, 0.0011) << x << "," << y;
  }
}

TEST(ReplayHtml, GivenNoLandscapes_WhenEmbedded_ThenTheLandscapeObjectIsEmpty) {
  const json data = json::parse(replay_data_json(small_run(3, 2)));
  EXPECT_TRUE(data["landscapes"].is_object());
  EXPECT_TRUE(data["landscapes"].empty());
}

}  // namespace
}  // namespace shoal::observer
