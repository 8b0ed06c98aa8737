#pragma once
// Executes a study's runs on worker threads, each calling the in-process
// lock-step runner (tools/sim), and collects one RunRow per run. A run whose
// directory already holds a summary.json for the same case text, parameters
// and method is reused, not redone.

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "run_plan.hpp"
#include "run_row.hpp"

namespace shoal::study {

struct ExecOptions {
  int jobs = 1;           ///< worker threads
  bool fresh = false;     ///< redo every run even when a matching result exists
  bool tty = false;       ///< progress bar (else plain lines)
  std::FILE* progress_out = stderr;  ///< where progress goes (a calibration sends its many small batches elsewhere)
};

struct ExecReport {
  std::vector<RunRow> rows;        ///< plan order; failed runs are left out
  std::size_t executed = 0;
  std::size_t reused = 0;
  std::vector<std::string> errors; ///< "runs/<...>: what went wrong"
  double wall_s = 0.0;
};

/// The run's result if `study_dir/spec.run_dir` holds a finished run of
/// exactly this case, parameters and method; empty otherwise.
std::optional<RunRow> finished_run(const std::filesystem::path& study_dir, const RunSpec& spec);

/// The row identity fields (family, case, method, overrides, run_dir) of `spec`.
RunRow row_identity(const RunSpec& spec);

ExecReport execute_runs(const std::filesystem::path& study_dir, const std::vector<RunSpec>& plan, const ExecOptions& opt);

}  // namespace shoal::study
