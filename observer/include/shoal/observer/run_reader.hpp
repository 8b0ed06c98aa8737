#pragma once
// Reads a run directory (file formats in docs/runs.md) back into a RunRecord, so a finished run's
// pictures can be drawn again without re-running it.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "shoal/observer/run_record.hpp"

namespace shoal::observer {

/// A file of the run directory is missing or malformed; what() names the
/// file, the line (for CSV/JSONL) and the field.
class RunReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunReadReport {
  std::vector<std::string> notes;  ///< optional files absent or fallbacks used, for logging
};

/// Reads run_info.json and trajectories.csv (required), and events.csv,
/// obstacles.csv, landscapes.jsonl, scenario.yaml and summary.json when present.
/// @throws RunReadError
RunRecord read_run_dir(const std::filesystem::path& dir, RunReadReport* report = nullptr);

/// RunInfo from the text of run_info.json. `source` names it in errors.
/// @throws RunReadError
RunInfo parse_run_info(const std::string& json_text, const std::string& source = "run_info.json");

}  // namespace shoal::observer
