#pragma once
// The report of `shoal-study generalize`: per family and method, successes
// out of runs with the Wilson 95 % interval, escape time and energy of the
// successful runs, why the others failed (one cause per run) and where they
// left their robots (failure_anatomy). Written as generalization-<set>.md,
// .html and .json; only run results enter it, so equal runs give identical
// files.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "aggregate.hpp"
#include "report_document.hpp"
#include "run_row.hpp"
#include "shoal/observer/run_record.hpp"
#include "seed_sets.hpp"

namespace shoal::study {

/// What was run: the report's header.
struct GeneralizeHeader {
  SeedSet seeds = SeedSet::Tuning;
  int cases = 0;                      ///< per family: seeds first_seed(seeds) + first_case - 1 .. + cases - 1
  int first_case = 1;                 ///< the set's case the study starts at (1: its first seed)
  std::vector<std::string> families;
  std::vector<std::string> methods;
  std::string params_source;          ///< "built-in defaults" or the file given
  std::string params_sha256;
  std::string overrides;              ///< agent::overrides_label(), empty for none
  std::string engine;                 ///< engine_fingerprint()
  std::string version;                ///< shoal's version, from the runs' summaries
};

/// One cause per failed run, the first that applies, in this order.
struct PrimaryCauses {
  std::size_t incomplete = 0;    ///< cut short
  std::size_t collision = 0;     ///< a robot-robot or robot-obstacle contact
  std::size_t lost_members = 0;  ///< no contact, but robots cut off from the swarm at the end
  std::size_t never_escaped = 0; ///< none of those: t_max reached with robots within the danger radius
  std::size_t other = 0;
};

/// Where the failed runs left their robots (sums of failure_anatomy).
struct AnatomyTotals {
  std::size_t runs_cut_off = 0, cut_off = 0, cut_off_follow = 0, cut_off_align = 0;
  std::size_t runs_split = 0;    ///< three or more sensing-connected groups
  std::size_t runs_unsafe = 0, unsafe = 0, unsafe_in_swarm = 0;
  std::size_t runs_wall_contact = 0;
  std::size_t runs_unsensed_threat = 0;  ///< a threat appeared that no robot came within R_s of
};

/// Threats of `run` that appeared but that no robot came within R_s of
/// before the run ended: the swarm could not react to them with local sensing.
int unsensed_threats(const observer::RunRecord& run);

struct GeneralizeCell {
  std::string family, method;
  GroupStats stats;
  PrimaryCauses causes;
  AnatomyTotals anatomy;
  std::vector<std::string> failed_cases;  ///< case names, seed order
};

/// The primary cause of one failed run.
PrimaryCauses primary_cause(const RunRow& r);

/// Cells in header order (family-major); reads each failed run's directory
/// under `study_dir` for its anatomy.
std::vector<GeneralizeCell> generalize_cells(const std::filesystem::path& study_dir, const GeneralizeHeader& h,
                                             const std::vector<RunRow>& rows);

ReportDocument generalize_document(const GeneralizeHeader& h, const std::vector<GeneralizeCell>& cells);
std::string generalize_json(const GeneralizeHeader& h, const std::vector<GeneralizeCell>& cells);

/// The stem of the report files for a seed set: generalization-tuning, ...
std::string generalize_report_stem(SeedSet s);

/// Writes <stem>.md, <stem>.html and <stem>.json into `study_dir`.
/// @throws std::runtime_error when a file cannot be written
void write_generalize_report(const std::filesystem::path& study_dir, const GeneralizeHeader& h,
                             const std::vector<GeneralizeCell>& cells);

}  // namespace shoal::study
