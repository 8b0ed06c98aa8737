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
  std::vector<RunRow> rows;        ///< plan order; runs that ended in an error are left out
  std::size_t executed = 0;
  std::size_t reused = 0;
  std::vector<std::string> errors; ///< runs that ended in an error (threw, wrote no summary): "runs/<...>: what went wrong"
  double wall_s = 0.0;
};

/// The run's result if `study_dir/spec.run_dir` holds a finished run of
/// exactly this case, parameters and method; empty otherwise.
std::optional<RunRow> finished_run(const std::filesystem::path& study_dir, const RunSpec& spec);

/// The row identity fields (family, case, method, overrides, run_dir) of `spec`.
RunRow row_identity(const RunSpec& spec);

/// How a run that completed ended, for its progress line: "success, escape
/// 52.1 s, 4.93 kJ" or "no success: never escaped, 2 collisions, 3 lost".
/// (A run that could not complete is an error, "error: ...", never this.)
std::string outcome_text(const RunRow& r);

/// The batch's last line after "shoal-study: ": "40 runs: executed 38, reused 2,
/// errors 0 (12.3 s)" -- errors are runs that ended in an error, not runs without success.
std::string totals_text(std::size_t planned, const ExecReport& report);

ExecReport execute_runs(const std::filesystem::path& study_dir, const std::vector<RunSpec>& plan, const ExecOptions& opt);

}  // namespace shoal::study
