#pragma once
// report.md and report.json of a calibration: the best setting, its rate on
// the tuning and on the evaluation seeds (Wilson 95 %), the base parameters'
// rate on the same evaluation seeds, and the ten best settings of the search.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aggregate.hpp"
#include "calibration_log.hpp"
#include "calibration_space.hpp"

namespace shoal::study {

/// Success-rate figures of one group of runs, overall and per family.
struct RateFigures {
  GroupStats all;
  std::vector<std::pair<std::string, GroupStats>> per_family;
};

RateFigures rate_figures(const std::vector<RunRow>& rows, const std::vector<std::string>& families);

struct CalibrationSummary {
  std::string command_line;
  std::string method;
  std::string base;                       ///< "--set a=b ..." / "--base-params FILE" as applied
  std::vector<std::string> families;
  std::vector<Dimension> space;
  std::string algorithm;
  int budget = 0;
  std::string stop_reason;
  std::uint64_t seed = 0;
  std::uint64_t tuning_first_seed = 0;
  int tuning_cases = 0;                   ///< per family
  std::uint64_t evaluation_first_seed = 0;
  int evaluation_cases = 0;               ///< per family
  std::vector<Evaluation> evaluations;    ///< every evaluation of the search, in order
  std::vector<int> ranked;                ///< indices of the distinct settings, best first
  Setting base_setting;                   ///< the base parameters' values in the space
  std::optional<int> base_evaluation;     ///< the evaluation that ran the base parameters on the tuning seeds
  RateFigures best_on_evaluation;
  RateFigures base_on_evaluation;
  std::string engine;
};

std::string calibration_report_json(const CalibrationSummary& s);
std::string calibration_report_markdown(const CalibrationSummary& s);

}  // namespace shoal::study
