#pragma once
// `shoal-study calibrate`: searches the parameters the paper leaves open
// (calibration_space) for one method on tuning seeds, then runs the best
// setting found, and the method's base parameters, once on evaluation seeds
// the search never saw, and writes report.md / report.json
// (docs/calibration.md).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace shoal::study {

/// The paper's method as written: the proposed controller with every rule
/// shoal adds switched off (the base overrides when none are given).
const std::vector<std::string>& paper_as_written_overrides();

struct CalibrateCommandOptions {
  std::string method = "paper";
  std::string base_params_file;            ///< base parameters YAML; given: the built-in base overrides are not applied
  std::vector<std::string> sets;           ///< base overrides key=value; given: replace the built-in ones
  std::vector<std::string> families{"moving", "static"};
  int tuning_cases = 10;
  std::uint64_t tuning_first_seed = 20001;
  int evaluation_cases = 30;
  std::uint64_t evaluation_first_seed = 30001;
  int evaluations = 60;                    ///< objective evaluations of the search
  std::string algorithm = "direct-l";
  int initial_design = 0;                  ///< sbplx: design points (0: 2 (n + 1))
  std::uint64_t seed = 1;                  ///< Latin hypercube / CRS2
  int jobs = 1;
  bool fresh = false;
  bool keep_runs = false;                  ///< keep the tuning runs' directories
  bool tty = false;
  std::filesystem::path out;
  std::string command_line;                ///< as given, for the report
};

/// Adds the `calibrate` subcommand and its options (bound to `opt`) to `app`.
CLI::App* add_calibrate_subcommand(CLI::App& app, CalibrateCommandOptions& opt);

/// @return process exit code: 0 done, 1 a run failed, 2 bad input
int calibrate_command(const CalibrateCommandOptions& opt);

}  // namespace shoal::study
