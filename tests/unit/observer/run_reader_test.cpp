#include "shoal/observer/run_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace shoal::observer {
namespace {

namespace fs = std::filesystem;

constexpr const char* kRunInfo = R"({
  "schema": "shoal.run_info/1",
  "scenario_name": "reader",
  "seed": 11,
  "arena_width": 70.0,
  "arena_height": 50.0,
  "dt_s": 0.1,
  "t_max_s": 60.0,
  "safe_distance": 40.0,
  "sensing_range": 8.0,
  "robot_radius": 0.2,
  "max_speed": 1.4,
  "robot_ids": [1, 2],
  "obstacles": [
    {"x": 30.0, "y": 20.0, "radius": 2.0},
    {"x": 50.0, "y": 40.0, "radius": 1.5, "vx": -0.5, "vy": 0.0, "bounce": true}
  ],
  "threats": [{"x": 15.0, "y": 15.0, "appear_at_s": 0.0}, {"x": 5.0, "y": 45.0, "appear_at_s": 0.1}],
  "method": "proposed",
  "params_sha256": "abc"
})";

constexpr const char* kTrajectories =
    "t,id,x,y,heading,speed,mode,hierarchy,alpha_A\n"
    "0,2,3.5,4.5,0.25,1.0,align,0,0.5\n"
    "0,1,1.5,2.5,0,0,escape,1,0.5\n"
    "0.10000000000000001,1,1.6,2.5,0,1.0,escape,1,0.5\n"
    "0.10000000000000001,2,3.6,4.5,0.25,1.2,follow,2,0.61\n"
    "0.20000000000000001,1,1.7,2.5,0,1.0,escape,1,0.5\n"
    "0.20000000000000001,2,3.6,4.5,0.25,0,follow,2,0.62\n";

constexpr const char* kEvents =
    "t,step,kind,robot_id,other,detail\n"
    "0,0,threat_appeared,0,0,scheduled\n"
    "0.10000000000000001,1,mode_changed,2,2,\n"
    "0.10000000000000001,1,agent_lost,2,0,\"silent, 3 steps \"\"timeout\"\"\"\n"
    "0.20000000000000001,2,agent_rejoined,2,0,\n";

constexpr const char* kObstacles =
    "t,index,x,y\n"
    "0,1,50,40\n"
    "0.10000000000000001,1,49.95,40\n"
    "0.20000000000000001,1,49.9,40\n";

/// A fresh run directory per test, removed afterwards.
class RunDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("shoal_run_reader_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("run_info.json", kRunInfo);
    write("trajectories.csv", kTrajectories);
    write("events.csv", kEvents);
    write("obstacles.csv", kObstacles);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream out(dir_ / name, std::ios::binary | std::ios::trunc);
    out << text;
  }

  /// The message of the RunReadError that reading the directory throws ("" if none).
  std::string read_error() {
    try {
      read_run_dir(dir_);
    } catch (const RunReadError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(RunDirTest, GivenACompleteRunDirectory_WhenRead_ThenTheRunInfoMatchesTheJson) {
  const RunRecord run = read_run_dir(dir_);
  EXPECT_EQ(run.info.scenario_name, "reader");
  EXPECT_EQ(run.info.seed, 11u);
  EXPECT_DOUBLE_EQ(run.info.arena.width, 70.0);
  EXPECT_DOUBLE_EQ(run.info.arena.height, 50.0);
  EXPECT_DOUBLE_EQ(run.info.dt_s, 0.1);
  EXPECT_DOUBLE_EQ(run.info.danger_radius, 40.0);
  EXPECT_EQ(run.info.robot_ids, (std::vector<std::uint32_t>{1, 2}));
  ASSERT_EQ(run.info.obstacles.size(), 2u);
  EXPECT_DOUBLE_EQ(run.info.obstacles[0].vx, 0.0);  // omitted for a static obstacle
  EXPECT_FALSE(run.info.obstacles[0].bounce);
  EXPECT_DOUBLE_EQ(run.info.obstacles[1].vx, -0.5);
  EXPECT_TRUE(run.info.obstacles[1].bounce);
  ASSERT_EQ(run.info.threats.size(), 2u);
  EXPECT_DOUBLE_EQ(run.info.threats[1].appear_at_s, 0.1);
  EXPECT_EQ(run.info.method, "proposed");
  EXPECT_EQ(run.info.params_sha256, "abc");
}

TEST_F(RunDirTest, GivenTrajectoryRows_WhenRead_ThenEachTimeIsOneStateWithRobotsSortedById) {
  const RunRecord run = read_run_dir(dir_);
  ASSERT_EQ(run.states.size(), 3u);
  EXPECT_EQ(run.states[1].step, 1);
  EXPECT_EQ(run.states[2].step, 2);
  EXPECT_DOUBLE_EQ(run.states[2].time_s, 0.2);
  ASSERT_EQ(run.states[0].robots.size(), 2u);
  EXPECT_EQ(run.states[0].robots[0].id, 1u);  // written 2 then 1
  EXPECT_EQ(run.states[0].robots[0].mode, Mode::Escape);
  EXPECT_EQ(run.states[0].robots[1].mode, Mode::Align);
  const RobotState& r = run.states[1].robots[1];
  EXPECT_EQ(r.id, 2u);
  EXPECT_DOUBLE_EQ(r.x, 3.6);
  EXPECT_DOUBLE_EQ(r.heading, 0.25);
  EXPECT_DOUBLE_EQ(r.speed, 1.2);
  EXPECT_EQ(r.mode, Mode::Follow);
  EXPECT_EQ(r.hierarchy, 2);
  EXPECT_DOUBLE_EQ(r.alpha_attraction, 0.61);
}

TEST_F(RunDirTest, GivenEventsAndObstacles_WhenRead_ThenTheyAreAttachedToTheirSteps) {
  const RunRecord run = read_run_dir(dir_);
  ASSERT_EQ(run.states[0].events.size(), 1u);
  EXPECT_EQ(run.states[0].events[0].kind, EventKind::ThreatAppeared);
  ASSERT_EQ(run.states[1].events.size(), 2u);
  EXPECT_EQ(run.states[1].events[0].kind, EventKind::ModeChanged);
  EXPECT_EQ(run.states[1].events[0].other, static_cast<std::int64_t>(Mode::Follow));
  EXPECT_EQ(run.states[1].events[1].kind, EventKind::AgentLost);
  EXPECT_EQ(run.states[1].events[1].detail, "silent, 3 steps \"timeout\"");  // RFC 4180 quoting undone
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_EQ(run.states[k].moving_obstacles.size(), 1u) << k;
    EXPECT_EQ(run.states[k].moving_obstacles[0].index, 1u);
  }
  EXPECT_DOUBLE_EQ(run.states[2].moving_obstacles[0].x, 49.9);
}

TEST_F(RunDirTest, GivenNoStatusColumn_WhenAgentLostAndRejoinedEvents_ThenStatusFollowsThem) {
  const RunRecord run = read_run_dir(dir_);
  EXPECT_EQ(run.states[0].robots[1].status, RobotStatus::Active);
  EXPECT_EQ(run.states[1].robots[1].status, RobotStatus::Lost);
  EXPECT_EQ(run.states[1].robots[0].status, RobotStatus::Active);
  EXPECT_EQ(run.states[2].robots[1].status, RobotStatus::Active);
}

TEST_F(RunDirTest, GivenAStatusColumn_WhenRead_ThenItIsUsedAsWritten) {
  write("trajectories.csv",
        "t,id,x,y,heading,speed,mode,hierarchy,alpha_A,status\n"
        "0,1,1,1,0,0,align,0,0.5,lost\n"
        "0.1,1,1,1,0,0,align,0,0.5,active\n");
  write("events.csv", "t,kind\n");
  const RunRecord run = read_run_dir(dir_);
  EXPECT_EQ(run.states[0].robots[0].status, RobotStatus::Lost);
  EXPECT_EQ(run.states[1].robots[0].status, RobotStatus::Active);
}

TEST_F(RunDirTest, GivenColumnsInAnotherOrderWithExtrasAndCrlf_WhenRead_ThenTheyAreFoundByName) {
  write("trajectories.csv",
        "extra,mode,alpha_A,hierarchy,speed,heading,y,x,id,t\r\n"
        "zz,follow,0.3,4,1.1,0.5,2.5,1.5,7,0\r\n");
  write("events.csv", "t,kind\r\n");
  const RunRecord run = read_run_dir(dir_);
  ASSERT_EQ(run.states.size(), 1u);
  const RobotState& r = run.states[0].robots[0];
  EXPECT_EQ(r.id, 7u);
  EXPECT_DOUBLE_EQ(r.x, 1.5);
  EXPECT_DOUBLE_EQ(r.y, 2.5);
  EXPECT_EQ(r.hierarchy, 4);
  EXPECT_EQ(r.mode, Mode::Follow);
}

TEST_F(RunDirTest, GivenLandscapesAndASummary_WhenRead_ThenFramesAreByRobotAndEscapedIsSet) {
  write("landscapes.jsonl",
        R"({"id":2,"step":2,"width":2,"height":1,"origin_x":0.5,"origin_y":0.5,"cell_size":1,"activity":[0.5,-0.25]})" "\n"
        R"({"id":2,"step":0,"width":2,"height":1,"origin_x":0.5,"origin_y":0.5,"cell_size":1,"activity":[0.1,0]})" "\n");
  write("summary.json", R"({"success": true, "escape_time_s": 0.2})");
  const RunRecord run = read_run_dir(dir_);
  ASSERT_EQ(run.landscapes.count(2), 1u);
  const auto& frames = run.landscapes.at(2);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].step, 0);  // sorted by step
  EXPECT_EQ(frames[1].activity, (std::vector<double>{0.5, -0.25}));
  EXPECT_FALSE(run.states[1].escaped);
  EXPECT_TRUE(run.states[2].escaped);
}

TEST_F(RunDirTest, GivenOptionalFilesMissing_WhenRead_ThenTheReportSaysWhatWasAbsent) {
  fs::remove(dir_ / "events.csv");
  fs::remove(dir_ / "obstacles.csv");
  RunReadReport report;
  const RunRecord run = read_run_dir(dir_, &report);
  EXPECT_EQ(run.states.size(), 3u);
  EXPECT_TRUE(run.states[1].moving_obstacles.empty());
  ASSERT_EQ(report.notes.size(), 2u);
  EXPECT_NE(report.notes[0].find("events.csv absent"), std::string::npos);
  EXPECT_NE(report.notes[1].find("obstacles.csv absent"), std::string::npos);
}

TEST_F(RunDirTest, GivenMissingRequiredFiles_WhenRead_ThenTheErrorNamesTheFile) {
  fs::remove(dir_ / "trajectories.csv");
  EXPECT_NE(read_error().find("trajectories.csv: cannot open"), std::string::npos);
  fs::remove(dir_ / "run_info.json");
  EXPECT_NE(read_error().find("run_info.json: cannot open"), std::string::npos);
}

TEST_F(RunDirTest, GivenAMissingColumn_WhenRead_ThenTheErrorNamesIt) {
  write("trajectories.csv", "t,id,x,y,heading,speed,mode,hierarchy\n0,1,1,1,0,0,align,0\n");
  EXPECT_NE(read_error().find("trajectories.csv: missing column 'alpha_A'"), std::string::npos);
}

TEST_F(RunDirTest, GivenBadRows_WhenRead_ThenTheErrorNamesFileLineAndField) {
  write("trajectories.csv", "t,id,x,y,heading,speed,mode,hierarchy,alpha_A\n0,1,1,1,0,0,align,0,0.5\n0,2,one,1,0,0,align,0,0.5\n");
  EXPECT_NE(read_error().find("trajectories.csv:3: column 'x': not a finite number: 'one'"), std::string::npos);
  write("trajectories.csv", "t,id,x,y,heading,speed,mode,hierarchy,alpha_A\n0,1,1,1,0,0,swim,0,0.5\n");
  EXPECT_NE(read_error().find("trajectories.csv:2: mode must be align, escape or follow"), std::string::npos);
  write("trajectories.csv", "t,id,x,y,heading,speed,mode,hierarchy,alpha_A\n0,1,1,1,0,0,align,0,0.5\n0,1,1,1,0,0,align,0,0.5\n");
  EXPECT_NE(read_error().find("trajectories.csv:3: robot 1 appears twice"), std::string::npos);
  write("trajectories.csv", "t,id,x,y,heading,speed,mode,hierarchy,alpha_A\n1,1,1,1,0,0,align,0,0.5\n0.5,1,1,1,0,0,align,0,0.5\n");
  EXPECT_NE(read_error().find("trajectories.csv:3: t = 0.5 goes back in time"), std::string::npos);
  write("trajectories.csv", "t,id,x,y,heading,speed,mode,hierarchy,alpha_A\n0,1,1,1,0,0,align\n");
  EXPECT_NE(read_error().find("trajectories.csv:2: 7 fields, header has 9"), std::string::npos);
  write("trajectories.csv", "t,id,x,y,heading,speed,mode,hierarchy,alpha_A\n0,1,nan,1,0,0,align,0,0.5\n");
  EXPECT_NE(read_error().find("not a finite number: 'nan'"), std::string::npos);
}

TEST_F(RunDirTest, GivenBadRunInfo_WhenRead_ThenTheErrorNamesTheKey) {
  write("run_info.json", R"({"arena_width": 10, "arena_height": 10, "dt_s": 0.1, "robot_ids": [], "obstacles": [], "threats": [], "schema": "other/2"})");
  EXPECT_NE(read_error().find("unsupported schema 'other/2'"), std::string::npos);
  write("run_info.json", R"({"arena_width": 10, "arena_height": 10, "robot_ids": [], "obstacles": [], "threats": []})");
  EXPECT_NE(read_error().find("missing key 'dt_s'"), std::string::npos);
  write("run_info.json", R"({"arena_width": "wide", "arena_height": 10, "dt_s": 0.1, "robot_ids": [], "obstacles": [], "threats": []})");
  EXPECT_NE(read_error().find("key 'arena_width' must be a number"), std::string::npos);
  write("run_info.json", R"({"arena_width": 10, "arena_height": 10, "dt_s": 0.1, "robot_ids": [], "obstacles": [{"x": 1, "y": 1, "radius": 0}], "threats": []})");
  EXPECT_NE(read_error().find("obstacles[0].radius must be > 0"), std::string::npos);
  write("run_info.json", "{not json");
  EXPECT_NE(read_error().find("run_info.json: "), std::string::npos);
}

TEST_F(RunDirTest, GivenBadObstacleOrLandscapeRows_WhenRead_ThenTheErrorNamesFileAndLine) {
  write("obstacles.csv", "t,index,x,y\n0,5,1,1\n");
  EXPECT_NE(read_error().find("obstacles.csv:2: obstacle index 5 not in run_info.json (2 obstacles)"), std::string::npos);
  write("obstacles.csv", kObstacles);
  write("landscapes.jsonl", R"({"id":1,"step":0,"width":2,"height":2,"origin_x":0,"origin_y":0,"cell_size":1,"activity":[1,2,3]})" "\n");
  EXPECT_NE(read_error().find("landscapes.jsonl:1: activity has 3 values, width*height = 4"), std::string::npos);
}

TEST(ParseRunInfo, GivenOnlyTheRequiredKeys_WhenParsed_ThenTheRestTakesRunInfoDefaults) {
  const RunInfo info = parse_run_info(
      R"({"arena_width": 10, "arena_height": 20, "dt_s": 0.05, "robot_ids": [3], "obstacles": [], "threats": [{"x": 1, "y": 2}]})");
  EXPECT_DOUBLE_EQ(info.arena.height, 20.0);
  EXPECT_EQ(info.seed, 0u);
  EXPECT_TRUE(info.method.empty());
  ASSERT_EQ(info.threats.size(), 1u);
  EXPECT_DOUBLE_EQ(info.threats[0].appear_at_s, 0.0);
}

}  // namespace
}  // namespace shoal::observer
