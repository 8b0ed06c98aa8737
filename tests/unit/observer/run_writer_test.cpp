// The run directory as RunWriter writes it.
#include "shoal/observer/run_writer.hpp"

#include "shoal/contract/threat_event.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace shoal::observer {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

/// A fresh directory per test, removed afterwards.
class RunWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("shoal_run_writer_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    info_.scenario_name = "unit";
    info_.scenario_text = "name: unit\n";
    info_.seed = 5;
    info_.dt_s = 0.1;
    info_.sensing_range = 8.0;
    info_.robot_radius = 0.2;
    info_.robot_ids = {1, 2};
    info_.threats = {ThreatInfo{0.0, 0.0, 0.0}};
    info_.method = "proposed";
    info_.params_sha256 = "feed";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  WorldState state(std::int64_t k, Mode mode_of_2, bool escaped) const {
    WorldState s;
    s.step = k;
    s.time_s = 0.1 * static_cast<double>(k);
    s.escaped = escaped;
    s.robots = {RobotState{1, 50.0, 50.0, 0.5, 1.0, Mode::Escape, 1, 0.5, RobotStatus::Active},
                RobotState{2, 53.0, 50.0, 0.0, 0.0, mode_of_2, mode_of_2 == Mode::Follow ? 2 : 0, 0.5, RobotStatus::Active}};
    return s;
  }

  std::filesystem::path dir_;
  RunInfo info_;
};

TEST_F(RunWriterTest, GivenSteps_WhenWritten_ThenTheRunDirectoryHoldsScenarioTrajectoriesEventsAndSummary) {
  {
    RunWriter w(dir_, info_);
    w.add(state(0, Mode::Align, false));
    w.add(state(1, Mode::Follow, true));
    const Summary s = w.finish("escaped", true);
    EXPECT_TRUE(s.success);
  }
  EXPECT_EQ(read(dir_ / "scenario.yaml"), "name: unit\n");
  const auto traj = lines(read(dir_ / "trajectories.csv"));
  ASSERT_EQ(traj.size(), 5u);  // header + 2 robots x 2 steps
  EXPECT_EQ(traj[0], "t,id,x,y,heading,speed,mode,hierarchy,alpha_A");
  EXPECT_EQ(traj[4], "0.1,2,53,50,0,0,follow,2,0.5");
  const auto events = lines(read(dir_ / "events.csv"));
  ASSERT_EQ(events.size(), 2u);  // header + the derived mode change of robot 2
  EXPECT_EQ(events[0], "t,step,kind,robot_id,other,detail");
  EXPECT_EQ(events[1], "0.1,1,mode_changed,2,2,align -> follow");
  const auto j = nlohmann::json::parse(read(dir_ / "summary.json"));
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["steps"], 2);
  EXPECT_EQ(j["params_sha256"], "feed");
  const auto info = nlohmann::json::parse(read(dir_ / "run_info.json"));
  EXPECT_EQ(info["seed"], 5);
  EXPECT_EQ(info["method"], "proposed");
}

TEST_F(RunWriterTest, GivenARunCutShort_WhenFinished_ThenTheSummarySaysIncompleteAndNotSuccessful) {
  RunWriter w(dir_, info_);
  w.add(state(0, Mode::Align, true));
  const Summary s = w.finish("interrupted", false);
  EXPECT_FALSE(s.success);
  const auto j = nlohmann::json::parse(read(dir_ / "summary.json"));
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["end_reason"], "interrupted");
}

TEST_F(RunWriterTest, GivenAStepWhileRunning_WhenAdded_ThenItIsOnDiskBeforeFinish) {
  RunWriter w(dir_, info_);
  w.add(state(0, Mode::Align, false));
  EXPECT_EQ(lines(read(dir_ / "trajectories.csv")).size(), 3u);
}

TEST_F(RunWriterTest, GivenADirectoryThatCannotBeCreated_WhenOpened_ThenItThrows) {
  std::filesystem::create_directories(dir_);
  std::ofstream(dir_ / "file") << "x";
  EXPECT_THROW(RunWriter(dir_ / "file" / "sub", info_), std::runtime_error);
}

TEST_F(RunWriterTest, GivenAThreatAppearingElsewhereThanRunInfoSaid_WhenFinished_ThenRunInfoHoldsWhereItAppeared) {
  {
    RunWriter w(dir_, info_);
    EXPECT_EQ(nlohmann::json::parse(read(dir_ / "run_info.json"))["threats"][0]["x"], 0.0);
    WorldState s = state(0, Mode::Align, false);
    s.events.push_back({EventKind::ThreatAppeared, 0, 0, threat_appeared_detail(0, 10.123456789, 3.25)});
    w.add(s);
    w.finish("t_max", true);
  }
  const auto info = nlohmann::json::parse(read(dir_ / "run_info.json"));
  EXPECT_EQ(info["threats"][0]["x"], 10.123456789);
  EXPECT_EQ(info["threats"][0]["y"], 3.25);
}

}  // namespace
}  // namespace shoal::observer
