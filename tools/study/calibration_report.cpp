#include "calibration_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace shoal::study {
namespace {

using nlohmann::ordered_json;

constexpr double kPaperRate = 1.0;  // the paper reports every run of its method successful
constexpr std::size_t kTop = 10;

std::string scale_name(Scale s) { return s == Scale::Linear ? "linear" : s == Scale::Log ? "log" : "integer"; }

std::string seed_range(std::uint64_t first, int count) {
  return count == 1 ? fmt::format("{}", first) : fmt::format("{}-{}", first, first + static_cast<std::uint64_t>(count) - 1);
}

std::string percent(double r) { return fmt::format("{:.0f} %", 100.0 * r); }

std::string mean_text(const std::optional<double>& v) { return v ? fmt::format("{:.1f}", *v) : "-"; }

ordered_json stats_json(const GroupStats& g) {
  ordered_json j;
  j["runs"] = g.runs;
  j["successes"] = g.successes;
  j["success_rate"] = g.success_rate;
  j["wilson95"] = {g.success_ci.lo, g.success_ci.hi};
  j["mean_escape_s"] = g.escape_time_success.n ? ordered_json(g.escape_time_success.mean) : ordered_json(nullptr);
  j["failures"] = {{"not_escaped", g.failures.not_escaped},
                   {"robot_collision", g.failures.robot_collision},
                   {"obstacle_collision", g.failures.obstacle_collision},
                   {"wall_contact", g.failures.wall_contact},
                   {"lost_members", g.failures.lost_members},
                   {"incomplete", g.failures.incomplete}};
  return j;
}

ordered_json rates_json(const RateFigures& r) {
  ordered_json j = stats_json(r.all);
  ordered_json fam = ordered_json::object();
  for (const auto& [name, g] : r.per_family) fam[name] = stats_json(g);
  j["per_family"] = fam;
  return j;
}

ordered_json setting_json(const std::vector<Dimension>& space, const Setting& s) {
  ordered_json j = ordered_json::object();
  for (std::size_t i = 0; i < space.size() && i < s.size(); ++i) j[space[i].key] = s[i];
  return j;
}

std::size_t family_successes(const Evaluation& e, const std::string& family, std::size_t* runs) {
  std::size_t n = 0;
  *runs = 0;
  for (const auto& c : e.cases) {
    if (c.family != family) continue;
    ++*runs;
    n += c.success ? 1 : 0;
  }
  return n;
}

ordered_json tuning_json(const CalibrationSummary& s, const Evaluation& e) {
  ordered_json j;
  j["evaluation"] = e.index;
  j["runs"] = e.score.runs;
  j["successes"] = e.score.successes;
  j["success_rate"] = e.score.runs ? static_cast<double>(e.score.successes) / static_cast<double>(e.score.runs) : 0.0;
  j["mean_escape_s"] = e.score.mean_escape_s ? ordered_json(*e.score.mean_escape_s) : ordered_json(nullptr);
  ordered_json fam = ordered_json::object();
  for (const auto& f : s.families) {
    std::size_t runs = 0;
    const std::size_t ok = family_successes(e, f, &runs);
    fam[f] = {{"runs", runs}, {"successes", ok}};
  }
  j["per_family"] = fam;
  return j;
}

std::string tuning_row(const std::string& who, const std::string& seeds, const Evaluation& e) {
  const double rate = e.score.runs ? static_cast<double>(e.score.successes) / static_cast<double>(e.score.runs) : 0.0;
  const auto ci = wilson_interval(e.score.successes, e.score.runs);
  return fmt::format("| {} | tuning {} | {} | {} | {} | {}-{} | {} |\n", who, seeds, e.score.runs, e.score.successes,
                     percent(rate), percent(ci.lo), percent(ci.hi), mean_text(e.score.mean_escape_s));
}

std::string stats_row(const std::string& who, const std::string& seeds, const GroupStats& g) {
  return fmt::format("| {} | {} | {} | {} | {} | {}-{} | {} |\n", who, seeds, g.runs, g.successes, percent(g.success_rate),
                     percent(g.success_ci.lo), percent(g.success_ci.hi),
                     g.escape_time_success.n ? fmt::format("{:.1f}", g.escape_time_success.mean) : "-");
}

std::string failures_text(const GroupStats& g) {
  const auto& f = g.failures;
  return fmt::format("not escaped {}, robot-robot contact {}, obstacle contact {}, wall contact {}, members lost {}",
                     f.not_escaped, f.robot_collision, f.obstacle_collision, f.wall_contact, f.lost_members);
}

}  // namespace

RateFigures rate_figures(const std::vector<RunRow>& rows, const std::vector<std::string>& families) {
  RateFigures r;
  r.all = aggregate(rows);
  for (const auto& f : families) {
    std::vector<const RunRow*> mine;
    for (const auto& row : rows) {
      if (row.family == f) mine.push_back(&row);
    }
    r.per_family.emplace_back(f, aggregate(mine));
  }
  return r;
}

std::string calibration_report_json(const CalibrationSummary& s) {
  const Evaluation& best = s.evaluations.at(static_cast<std::size_t>(s.ranked.at(0)));
  ordered_json j;
  j["command"] = s.command_line;
  j["method"] = s.method;
  j["base"] = s.base;
  j["families"] = s.families;
  ordered_json dims = ordered_json::array();
  for (const auto& d : s.space) {
    dims.push_back({{"key", d.key}, {"lo", d.lo}, {"hi", d.hi}, {"scale", scale_name(d.scale)}, {"what", d.what}});
  }
  j["space"] = dims;
  j["search"] = {{"algorithm", s.algorithm},
                 {"budget", s.budget},
                 {"evaluations", s.evaluations.size()},
                 {"distinct_settings", s.ranked.size()},
                 {"stop_reason", s.stop_reason},
                 {"seed", s.seed},
                 {"tuning_first_seed", s.tuning_first_seed},
                 {"tuning_cases_per_family", s.tuning_cases}};
  j["evaluation_seeds"] = {{"first_seed", s.evaluation_first_seed}, {"cases_per_family", s.evaluation_cases}};
  j["best"] = {{"setting", setting_json(s.space, best.setting)},
               {"overrides", best.overrides},
               {"tuning", tuning_json(s, best)},
               {"evaluation", rates_json(s.best_on_evaluation)}};
  ordered_json base;
  base["setting"] = setting_json(s.space, s.base_setting);
  base["tuning"] = s.base_evaluation ? tuning_json(s, s.evaluations.at(static_cast<std::size_t>(*s.base_evaluation)))
                                     : ordered_json(nullptr);
  base["evaluation"] = rates_json(s.base_on_evaluation);
  j["base_parameters"] = base;
  ordered_json top = ordered_json::array();
  for (std::size_t r = 0; r < s.ranked.size() && r < kTop; ++r) {
    const Evaluation& e = s.evaluations.at(static_cast<std::size_t>(s.ranked[r]));
    ordered_json t = tuning_json(s, e);
    t["rank"] = r + 1;
    t["setting"] = setting_json(s.space, e.setting);
    top.push_back(t);
  }
  j["top"] = top;
  j["paper_success_rate"] = kPaperRate;
  j["paper_rate_reached_on_evaluation"] = s.best_on_evaluation.all.runs > 0 && s.best_on_evaluation.all.success_rate >= kPaperRate;
  j["engine"] = s.engine;
  return j.dump(2) + "\n";
}

std::string calibration_report_markdown(const CalibrationSummary& s) {
  const Evaluation& best = s.evaluations.at(static_cast<std::size_t>(s.ranked.at(0)));
  const auto& be = s.best_on_evaluation.all;
  const auto& ba = s.base_on_evaluation.all;
  const std::string tuning_seeds = seed_range(s.tuning_first_seed, s.tuning_cases);
  const std::string eval_seeds = seed_range(s.evaluation_first_seed, s.evaluation_cases);
  std::string families;
  for (const auto& f : s.families) families += (families.empty() ? "" : ", ") + f;

  std::string md = fmt::format("# Calibration of `{}`\n\n", s.method);
  md += fmt::format("Base parameters: {}.  \nFamilies: {}; tuning seeds {} and evaluation seeds {} of each.  \n", s.base,
                    families, tuning_seeds, eval_seeds);
  if (!s.command_line.empty()) md += fmt::format("Command: `{}`\n", s.command_line);
  md += "\n## Verdict\n\n";
  const bool reached = be.runs > 0 && be.success_rate >= kPaperRate;
  md += fmt::format(
      "The paper reports 100 % success. The best of {} distinct settings the search tried succeeds in {} of {} tuning "
      "runs; run once on seeds the search never saw it succeeds in **{} of {} ({}, Wilson 95 % {}-{})**, the base "
      "parameters in {} of {} ({}). The paper's 100 % is {}on these seeds.\n",
      s.ranked.size(), best.score.successes, best.score.runs, be.successes, be.runs, percent(be.success_rate),
      percent(be.success_ci.lo), percent(be.success_ci.hi), ba.successes, ba.runs, percent(ba.success_rate),
      reached ? "reached " : "**not** reached ");
  if (be.successes < be.runs) md += fmt::format("Failures of the best setting there: {}.\n", failures_text(be));

  md += "\n## Success rates\n\n| parameters | seeds | runs | successes | rate | Wilson 95 % | mean escape [s] |\n";
  md += "|---|---|---:|---:|---:|---|---:|\n";
  md += tuning_row(fmt::format("best (evaluation {})", best.index), tuning_seeds, best);
  md += stats_row("best", "evaluation " + eval_seeds, be);
  for (const auto& [f, g] : s.best_on_evaluation.per_family) md += stats_row("best, " + f, "evaluation " + eval_seeds, g);
  if (s.base_evaluation) {
    md += tuning_row(fmt::format("base (evaluation {})", *s.base_evaluation), tuning_seeds,
                     s.evaluations.at(static_cast<std::size_t>(*s.base_evaluation)));
  }
  md += stats_row("base", "evaluation " + eval_seeds, ba);
  for (const auto& [f, g] : s.base_on_evaluation.per_family) md += stats_row("base, " + f, "evaluation " + eval_seeds, g);

  md += "\n## Best setting\n\n| parameter | range | scale | base | best | what |\n|---|---|---|---:|---:|---|\n";
  for (std::size_t i = 0; i < s.space.size(); ++i) {
    const auto& d = s.space[i];
    md += fmt::format("| `{}` | [{}, {}] | {} | {} | **{}** | {} |\n", d.key, format_value(d, d.lo), format_value(d, d.hi),
                      scale_name(d.scale), i < s.base_setting.size() ? format_value(d, s.base_setting[i]) : "-",
                      format_value(d, best.setting[i]), d.what);
  }
  md += fmt::format("\nAs overrides: `{}`\n", best.overrides);

  md += "\n## Top settings on the tuning seeds\n\n| rank | evaluation | successes | mean escape [s] |";
  for (const auto& f : s.families) md += fmt::format(" {} |", f);
  for (const auto& d : s.space) md += fmt::format(" `{}` |", d.key);
  md += "\n|---:|---:|---:|---:|";
  for (std::size_t i = 0; i < s.families.size() + s.space.size(); ++i) md += "---:|";
  md += "\n";
  for (std::size_t r = 0; r < s.ranked.size() && r < kTop; ++r) {
    const Evaluation& e = s.evaluations.at(static_cast<std::size_t>(s.ranked[r]));
    md += fmt::format("| {} | {} | {}/{} | {} |", r + 1, e.index, e.score.successes, e.score.runs,
                      mean_text(e.score.mean_escape_s));
    for (const auto& f : s.families) {
      std::size_t runs = 0;
      const std::size_t ok = family_successes(e, f, &runs);
      md += fmt::format(" {}/{} |", ok, runs);
    }
    for (std::size_t i = 0; i < s.space.size(); ++i) md += fmt::format(" {} |", format_value(s.space[i], e.setting[i]));
    md += "\n";
  }

  md += fmt::format(
      "\n## Search\n\nAlgorithm {}, budget {} evaluations, {} logged ({} distinct settings), stopped: {}; seed {}. "
      "Every evaluation is a row of evaluations.jsonl / evaluations.csv; the evaluation runs are in "
      "evaluation/runs.csv. Engine {}.\n",
      s.algorithm, s.budget, s.evaluations.size(), s.ranked.size(), s.stop_reason, s.seed, s.engine);
  return md;
}

}  // namespace shoal::study
