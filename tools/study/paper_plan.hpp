#pragma once
// Which runs `shoal-study paper` needs: Table I (moving x 5 methods), Fig. 7
// (proposed and fixed-ratio in all three families), Table II (A) and Table
// III (mu) over the moving family, and the sigma runs of Fig. 10. Shared runs
// (the default proposed moving runs serve Table I, Fig. 7, II and III) are
// planned once.

#include <string>
#include <utility>
#include <vector>

#include "run_plan.hpp"
#include "run_row.hpp"

namespace shoal::study {

/// A parameter value of a sweep and the overrides label its runs carry
/// ("" when the value is the base parameters' own).
struct SweepPoint {
  double value = 0.0;
  std::string label;
};

struct PaperPlan {
  int cases = 30;
  agent::AgentParams base;
  std::vector<RunSpec> runs;
  std::vector<SweepPoint> a_points, mu_points, sigma_points;
};

/// @param cases K: cases 1..K of each family (the study never uses other seeds)
PaperPlan make_paper_plan(const MethodParams& base_of, int cases);

/// The rows of `rows` with this family, method and overrides label, in row order.
std::vector<const RunRow*> select_rows(const std::vector<RunRow>& rows, const std::string& family,
                                              const std::string& method, const std::string& overrides);

}  // namespace shoal::study
