#pragma once
// The log of a calibration: one JSON line per evaluation of the objective
// (evaluations.jsonl, appended as each finishes, so an interrupted search
// resumes where it stopped) and the same rows as evaluations.csv.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calibration_objective.hpp"
#include "calibration_space.hpp"

namespace shoal::study {

/// One tuning run, as the log keeps it.
struct CaseOutcome {
  std::string family;
  std::string case_name;
  bool success = false;
  std::optional<double> escape_time_s;
  int collisions = 0;
  int robot_collisions = 0;
  int wall_contacts = 0;
  int lost_members = 0;
};

struct Evaluation {
  int index = 0;                  ///< 0, 1, ... in the order the search asked
  std::vector<double> box;        ///< the optimiser's point in [0, 1]^n
  Setting setting;                ///< decoded values, space order
  std::string overrides;          ///< agent::overrides_label of the setting
  std::string params_sha256;      ///< of the parameters run (base + setting)
  TuningScore score;
  double objective = 0.0;         ///< objective_value(score), minimised
  std::optional<int> repeat_of;   ///< an earlier evaluation of the same setting, answered from it
  double wall_s = 0.0;            ///< time its runs took (0 for a repeat)
  std::vector<CaseOutcome> cases;
};

/// The runs of a tuning evaluation, kept in the log.
std::vector<CaseOutcome> case_outcomes(const std::vector<RunRow>& rows);

/// The evaluation as one JSON line (no newline).
std::string evaluation_json_line(const std::vector<Dimension>& space, const Evaluation& e);

/// Parses one JSON line of evaluations.jsonl.
/// @throws std::runtime_error "<where>: field: reason"
Evaluation parse_evaluation_json(const std::vector<Dimension>& space, const std::string& line, const std::string& where);

/// The evaluations of a log file; an empty list when it does not exist. A torn
/// last line (an interrupted append) is dropped and `torn` set.
/// @throws std::runtime_error for a malformed line that is not the last, or an index out of order
std::vector<Evaluation> read_evaluation_log(const std::vector<Dimension>& space, const std::filesystem::path& path,
                                            bool* torn = nullptr);

/// evaluations.csv: one row per evaluation, the setting a column per key, then
/// successes per family (in the order given).
std::string evaluations_csv(const std::vector<Dimension>& space, const std::vector<std::string>& families,
                            const std::vector<Evaluation>& evaluations);

}  // namespace shoal::study
