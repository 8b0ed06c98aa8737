#include "paper_plan.hpp"

#include <fmt/format.h>

#include "clearance_scenario.hpp"
#include "paper_reference.hpp"
#include "run_row.hpp"

namespace shoal::study {
namespace {

std::vector<SweepPoint> sweep(const agent::AgentParams& base, const std::string& key, const auto& values,
                              std::vector<std::vector<agent::ParamOverride>>& variants) {
  std::vector<SweepPoint> out;
  for (double v : values) {
    const std::vector<agent::ParamOverride> o{{key, fmt::format("{}", v)}};
    out.push_back({v, agent::overrides_label(agent::effective_overrides(base, o))});
    variants.push_back(o);
  }
  return out;
}

}  // namespace

PaperPlan make_paper_plan(const MethodParams& base_of, int cases) {
  using agent::Method;
  PaperPlan p;
  p.cases = cases;
  p.base = base_of(Method::Shoal);
  const agent::AgentParams& base = p.base;
  const auto moving = generated_cases("moving", cases);
  const std::vector<std::vector<agent::ParamOverride>> defaults{{}};
  // Table I
  add_runs(p.runs, moving, agent::all_methods(), base_of, defaults);
  // Fig. 7
  for (const char* family : {"static", "new-threats"}) {
    add_runs(p.runs, generated_cases(family, cases), {Method::Paper, Method::Shoal, Method::FixedRatio}, base_of,
             defaults);
  }
  // Tables II and III
  std::vector<std::vector<agent::ParamOverride>> a_variants, mu_variants, sigma_variants;
  p.a_points = sweep(base, "binn.A", paper::kA, a_variants);
  p.mu_points = sweep(base, "binn.mu", paper::kMu, mu_variants);
  add_runs(p.runs, moving, {Method::Shoal}, base_of, a_variants);
  add_runs(p.runs, moving, {Method::Shoal}, base_of, mu_variants);
  // Fig. 10
  p.sigma_points = sweep(base, "binn.sigma", paper::kSigma, sigma_variants);
  const StudyCase clearance{"clearance", 1, "clearance-001", clearance_scenario_yaml()};
  add_runs(p.runs, {clearance}, {Method::Shoal}, base_of, sigma_variants);
  return p;
}

std::vector<const RunRow*> select_rows(const std::vector<RunRow>& rows, const std::string& family,
                                       const std::string& method, const std::string& overrides) {
  std::vector<const RunRow*> out;
  for (const auto& r : rows) {
    if (r.family == family && r.method == method && r.overrides == overrides) out.push_back(&r);
  }
  return out;
}

}  // namespace shoal::study
