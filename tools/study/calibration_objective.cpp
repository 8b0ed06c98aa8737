#include "calibration_objective.hpp"

#include <algorithm>

namespace shoal::study {
namespace {

// Escape time folded into (0, 1]: shorter is larger; 100 s is a typical scale.
double time_merit(double mean_escape_s) { return 1.0 / (1.0 + std::max(0.0, mean_escape_s) / 100.0); }

// The tie-break g in [0, 1) of objective_value.
double tie_break(const TuningScore& s) {
  if (s.runs == 0) return 0.0;
  if (s.successes > 0) return 0.999 * time_merit(s.mean_escape_s.value_or(0.0));
  return 0.999 * static_cast<double>(s.escaped + s.contact_free) / (2.0 * static_cast<double>(s.runs));
}

}  // namespace

TuningScore score_runs(const std::vector<RunRow>& rows) {
  TuningScore s;
  double t_sum = 0.0;
  std::size_t t_n = 0;
  for (const auto& r : rows) {
    ++s.runs;
    if (r.escape_time_s) ++s.escaped;
    if (r.collisions == 0 && r.wall_contacts == 0) ++s.contact_free;
    if (!r.success) continue;
    ++s.successes;
    if (r.escape_time_s) {
      t_sum += *r.escape_time_s;
      ++t_n;
    }
  }
  if (t_n > 0) s.mean_escape_s = t_sum / static_cast<double>(t_n);
  return s;
}

bool ranks_above(const TuningScore& a, const TuningScore& b) {
  if (a.successes != b.successes) return a.successes > b.successes;
  if (a.successes > 0) return a.mean_escape_s.value_or(0.0) < b.mean_escape_s.value_or(0.0);
  return a.escaped + a.contact_free > b.escaped + b.contact_free;
}

double objective_value(const TuningScore& s) {
  if (s.runs == 0) return 0.0;
  return -(static_cast<double>(s.successes) + 0.5 * tie_break(s)) / static_cast<double>(s.runs);
}

}  // namespace shoal::study
