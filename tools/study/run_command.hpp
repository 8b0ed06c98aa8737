#pragma once
// `shoal-study run`: every case x method of one or more families.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace shoal::study {

struct RunCommandOptions {
  std::vector<std::string> families{"moving"};
  int cases = 30;
  std::uint64_t first_seed = 1;
  std::string methods = "shoal";
  std::filesystem::path out;
  int jobs = 1;
  std::string params_file;         ///< empty: built-in defaults
  std::vector<std::string> sets;   ///< key=value overrides
  bool fresh = false;
  bool tty = false;
};

/// @return process exit code: 0 done, 1 a run failed, 2 bad input
int run_command(const RunCommandOptions& opt);

}  // namespace shoal::study
