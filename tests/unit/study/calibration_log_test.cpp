// The calibration log: JSON lines that read back, a torn last line, the CSV.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "calibration_log.hpp"

namespace shoal::study {
namespace {

namespace fs = std::filesystem;

Evaluation sample(int index) {
  const auto& s = calibration_space();
  Evaluation e;
  e.index = index;
  e.box = std::vector<double>(s.size(), 0.1 * (index + 1));
  e.setting = decode(s, e.box);
  e.overrides = agent::overrides_label(setting_overrides(s, e.setting));
  e.params_sha256 = "ab" + std::to_string(index);
  e.score = {2, 1, 41.3, 2, 1};
  e.objective = objective_value(e.score);
  if (index > 0) e.repeat_of = 0;
  e.wall_s = 1.25;
  e.cases = {{"moving", "moving-20001", true, 41.3, 0, 0, 0, 0}, {"static", "static-20001", false, std::nullopt, 5, 4, 1, 2}};
  return e;
}

fs::path temp_file(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("shoal_calibration_log_test_" + name);
  fs::remove(p);
  return p;
}

TEST(CalibrationLog, GivenAnEvaluationWhenWrittenAndReadThenEveryFieldComesBack) {
  const auto& s = calibration_space();
  const Evaluation e = sample(1);
  const Evaluation back = parse_evaluation_json(s, evaluation_json_line(s, e), "test:1");
  EXPECT_EQ(back.index, 1);
  EXPECT_EQ(back.box, e.box);
  EXPECT_EQ(back.setting, e.setting);
  EXPECT_EQ(back.overrides, e.overrides);
  EXPECT_EQ(back.params_sha256, e.params_sha256);
  EXPECT_EQ(back.score.successes, 1u);
  EXPECT_EQ(back.score.mean_escape_s, e.score.mean_escape_s);
  EXPECT_EQ(back.objective, e.objective);  // exactly: a resumed search must take the same path
  EXPECT_EQ(back.repeat_of, 0);
  ASSERT_EQ(back.cases.size(), 2u);
  EXPECT_FALSE(back.cases[1].escape_time_s);
  EXPECT_EQ(back.cases[1].lost_members, 2);
  EXPECT_EQ(evaluation_json_line(s, back), evaluation_json_line(s, e));
}

TEST(CalibrationLog, GivenAMissingFieldWhenParsedThenTheErrorNamesWhereAndWhich) {
  const auto& s = calibration_space();
  try {
    parse_evaluation_json(s, R"({"index": 0, "box": [0.5]})", "log.jsonl:3");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("log.jsonl:3: setting"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_evaluation_json(s, "not json", "x:1"), std::runtime_error);
}

TEST(CalibrationLog, GivenATornLastLineWhenReadThenItIsDroppedAndFlagged) {
  const auto& s = calibration_space();
  const auto path = temp_file("torn.jsonl");
  {
    std::ofstream f(path);
    f << evaluation_json_line(s, sample(0)) << '\n' << evaluation_json_line(s, sample(1)).substr(0, 40);
  }
  bool torn = false;
  const auto log = read_evaluation_log(s, path, &torn);
  EXPECT_TRUE(torn);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0].index, 0);
  fs::remove(path);
  EXPECT_TRUE(read_evaluation_log(s, path, &torn).empty());  // no log: a new search
  EXPECT_FALSE(torn);
}

TEST(CalibrationLog, GivenABadLineBeforeTheLastOrAnIndexOutOfOrderWhenReadThenItThrows) {
  const auto& s = calibration_space();
  const auto path = temp_file("bad.jsonl");
  {
    std::ofstream f(path);
    f << "{broken\n" << evaluation_json_line(s, sample(0)) << '\n';
  }
  EXPECT_THROW(read_evaluation_log(s, path), std::runtime_error);
  {
    std::ofstream f(path, std::ios::trunc);
    f << evaluation_json_line(s, sample(1)) << '\n' << evaluation_json_line(s, sample(0)) << '\n';
  }
  EXPECT_THROW(read_evaluation_log(s, path), std::runtime_error);
  fs::remove(path);
}

TEST(CalibrationLog, GivenEvaluationsWhenWrittenAsCsvThenOneRowEachWithTheSettingAndFamilies) {
  const auto& s = calibration_space();
  const std::string csv = evaluations_csv(s, {"moving", "static"}, {sample(0), sample(1)});
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < csv.size()) {
    const auto nl = csv.find('\n', start);
    lines.push_back(csv.substr(start, nl - start));
    start = nl + 1;
  }
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("index,repeat_of,runs,successes,success_rate,mean_escape_s", 0), 0u);
  EXPECT_NE(lines[0].find("successes_moving,successes_static,binn.beta"), std::string::npos);
  const auto commas = [](const std::string& l) { return std::count(l.begin(), l.end(), ','); };
  EXPECT_EQ(commas(lines[1]), commas(lines[0]));
  EXPECT_EQ(lines[1].rfind("0,,2,1,0.5,41.3,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("1,0,", 0), 0u) << lines[2];
}

}  // namespace
}  // namespace shoal::study
