#pragma once
// `shoal-study generalize`: every family x method x K cases of one seed set
// (tuning or evaluation, never both in one invocation), resumable like
// `run`, then the generalization report (generalize_report.hpp).

#include <filesystem>
#include <string>
#include <vector>

namespace shoal::study {

struct GeneralizeOptions {
  std::string seeds;               ///< "tuning" or "evaluation" (required: no default set)
  int cases = 20;                  ///< per family
  int first_case = 1;              ///< the set's case to start at: seeds first_seed + first_case - 1 ...
  std::string families;            ///< comma-separated; empty: the six layout families
  std::string methods;             ///< comma-separated; empty: every method the agent library names
  std::filesystem::path out;
  int jobs = 1;
  std::string params_file;         ///< empty: built-in defaults
  std::vector<std::string> sets;   ///< key=value overrides
  bool fresh = false;
  bool dry_run = false;            ///< print the plan, run and write nothing
  bool tty = false;
};

/// Every method agent::method_names() lists, comma-separated without spaces.
std::string library_methods();

/// @return process exit code: 0 done, 1 a run failed or a file could not be written, 2 bad input
int generalize_command(const GeneralizeOptions& opt);

}  // namespace shoal::study
