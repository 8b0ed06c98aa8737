#pragma once
// What a calibration maximises over the tuning cases: the success rate, ties
// broken by the mean escape time of the successful runs (shorter is better).
// With no success there is no escape time; ties are then broken by how many
// runs escaped at all and how many were free of contacts, so the optimiser
// is not blind where every setting fails.

#include <cstddef>
#include <optional>
#include <vector>

#include "run_row.hpp"

namespace shoal::study {

struct TuningScore {
  std::size_t runs = 0;
  std::size_t successes = 0;
  std::optional<double> mean_escape_s;  ///< over the successful runs; empty when none
  std::size_t escaped = 0;              ///< runs that escaped, with or without contacts
  std::size_t contact_free = 0;         ///< runs with no collision and no wall contact
};

TuningScore score_runs(const std::vector<RunRow>& rows);

/// true when `a` is strictly better than `b` (more successes; then shorter
/// mean escape time; with no success, more escaped runs plus contact-free runs).
bool ranks_above(const TuningScore& a, const TuningScore& b);

/// The value an optimiser minimises: -(successes + 0.5 g) / runs with a
/// tie-break g in [0, 1), so it orders scores exactly as ranks_above does
/// among scores of the same number of runs.
double objective_value(const TuningScore& s);

}  // namespace shoal::study
