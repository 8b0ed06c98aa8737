#pragma once
// A run's summary as people read it: the lines shoal-sim prints at its end,
// and the same lines for any run directory from its summary.json (so
// launch-local.sh prints them through `shoal-observer --print-summary`
// instead of formatting them a second time).

#include <filesystem>
#include <string>

#include "shoal/observer/metrics.hpp"

namespace shoal::observer {

/// The one-screen summary: "shoal run: NAME (METHOD), N steps, ended by R",
/// then success, escape time, energy, collisions, lost members, separation
/// and clearance, and the run directory `dir`.
std::string format_summary(const Summary& s, const std::filesystem::path& dir);

/// summary.json text (to_json()) back into a Summary. `source` names it in errors.
/// @throws RunReadError (run_reader.hpp) "SOURCE: FIELD: reason" for bad JSON,
///         a missing field or one of the wrong type
Summary summary_from_json(const std::string& json_text, const std::string& source = "summary.json");

}  // namespace shoal::observer
