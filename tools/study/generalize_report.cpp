#include "generalize_report.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "case_generator.hpp"
#include "failure_anatomy.hpp"
#include "layout_families.hpp"
#include "shoal/observer/run_reader.hpp"
#include "study_io.hpp"

namespace shoal::study {
namespace {

std::string percent(double p) { return fmt::format("{:.0f} %", 100.0 * p); }

std::string rate_cell(const GroupStats& g) {
  if (g.runs == 0) return "–";
  return fmt::format("{}/{} ({:.0f}–{:.0f} %)", g.successes, g.runs, 100.0 * g.success_ci.lo, 100.0 * g.success_ci.hi);
}

std::string mean_sd_cell(const MeanSd& m, int decimals) {
  if (m.n == 0) return "–";
  return fmt::format("{:.{}f} ± {:.{}f}", m.mean, decimals, m.sd, decimals);
}

std::string seed_range(const GeneralizeHeader& h) {
  const std::uint64_t first = first_seed(h.seeds) + static_cast<std::uint64_t>(h.first_case) - 1;
  return fmt::format("{}–{}", first, first + static_cast<std::uint64_t>(h.cases) - 1);
}

std::string joined(const std::vector<std::string>& v, const char* sep = ",") {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

const GeneralizeCell* find_cell(const std::vector<GeneralizeCell>& cells, const std::string& family, const std::string& method) {
  for (const auto& c : cells) {
    if (c.family == family && c.method == method) return &c;
  }
  return nullptr;
}

nlohmann::ordered_json mean_sd_json(const MeanSd& m) {
  nlohmann::ordered_json j;
  j["n"] = m.n;
  j["mean"] = m.mean;
  j["sd"] = m.sd;
  return j;
}

}  // namespace

int unsensed_threats(const observer::RunRecord& run) {
  int n = 0;
  for (const auto& th : run.info.threats) {
    bool appeared = false, sensed = false;
    for (const auto& st : run.states) {
      if (st.time_s + 1e-9 < th.appear_at_s) continue;
      appeared = true;
      for (const auto& r : st.robots) {
        if (std::hypot(r.x - th.x, r.y - th.y) <= run.info.sensing_range) sensed = true;
      }
      if (sensed) break;
    }
    if (appeared && !sensed) ++n;
  }
  return n;
}

PrimaryCauses primary_cause(const RunRow& r) {
  PrimaryCauses c;
  if (r.success) return c;
  if (!r.complete) {
    c.incomplete = 1;
  } else if (r.robot_collisions > 0 || r.obstacle_collisions > 0) {
    c.collision = 1;
  } else if (r.lost_members > 0) {
    c.lost_members = 1;
  } else if (!r.escape_time_s) {
    c.never_escaped = 1;
  } else {
    c.other = 1;
  }
  return c;
}

std::vector<GeneralizeCell> generalize_cells(const std::filesystem::path& study_dir, const GeneralizeHeader& h,
                                             const std::vector<RunRow>& rows) {
  std::vector<GeneralizeCell> cells;
  for (const auto& family : h.families) {
    for (const auto& method : h.methods) {
      GeneralizeCell cell{family, method, {}, {}, {}, {}};
      std::vector<const RunRow*> mine;
      for (const auto& r : rows) {
        if (r.family == family && r.method == method) mine.push_back(&r);
      }
      cell.stats = aggregate(mine);
      for (const RunRow* r : mine) {
        if (r->success) continue;
        cell.failed_cases.push_back(r->case_name);
        const PrimaryCauses p = primary_cause(*r);
        cell.causes.incomplete += p.incomplete;
        cell.causes.collision += p.collision;
        cell.causes.lost_members += p.lost_members;
        cell.causes.never_escaped += p.never_escaped;
        cell.causes.other += p.other;
        if (r->wall_contacts > 0) ++cell.anatomy.runs_wall_contact;
        const observer::RunRecord run = observer::read_run_dir(study_dir / r->run_dir);
        const FailureAnatomy a = failure_anatomy(run);
        auto& t = cell.anatomy;
        if (unsensed_threats(run) > 0) ++t.runs_unsensed_threat;
        if (a.cut_off > 0) ++t.runs_cut_off;
        t.cut_off += static_cast<std::size_t>(a.cut_off);
        t.cut_off_follow += static_cast<std::size_t>(a.cut_off_follow);
        t.cut_off_align += static_cast<std::size_t>(a.cut_off_align);
        if (a.groups > 2) ++t.runs_split;
        if (a.unsafe > 0) ++t.runs_unsafe;
        t.unsafe += static_cast<std::size_t>(a.unsafe);
        t.unsafe_in_swarm += static_cast<std::size_t>(a.unsafe_in_main_group);
      }
      cells.push_back(std::move(cell));
    }
  }
  return cells;
}

ReportDocument generalize_document(const GeneralizeHeader& h, const std::vector<GeneralizeCell>& cells) {
  ReportDocument d;
  d.heading(1, fmt::format("Generalization study: {} seeds", to_string(h.seeds)));
  d.paragraph(fmt::format(
      "Seed set: **{}**, case seeds {} of every family ({} cases each). {}",
      to_string(h.seeds), seed_range(h), h.cases,
      h.seeds == SeedSet::Tuning
          ? "These are the seeds parameters and rules may be tuned on; their rates say how well the tuning fits, "
            "not how well it generalizes."
          : "These seeds are for one run after the last change to the method or its parameters: their rates are "
            "the ones to report."));
  d.paragraph(fmt::format("Simulation engine fingerprint `{}`, shoal {}; parameters: {}, SHA-256 `{}`{}.", h.engine,
                          h.version.empty() ? "(version unknown)" : h.version, h.params_source, h.params_sha256,
                          h.overrides.empty() ? "" : fmt::format(", with `--set {}`", h.overrides)));
  d.paragraph(
      "Success is the world's rule: every robot still in the swarm at least the case's danger radius from every "
      "threat that has appeared, no contact, no member lost. Intervals are Wilson 95 % score intervals. Escape time "
      "and energy are mean ± sample standard deviation over the successful runs.");

  d.heading(2, "Successes per family and method");
  std::vector<std::string> header{"family"};
  for (const auto& m : h.methods) header.push_back(m);
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : h.families) {
    std::vector<std::string> row{f};
    for (const auto& m : h.methods) {
      const auto* c = find_cell(cells, f, m);
      row.push_back(c ? rate_cell(c->stats) : "–");
    }
    rows.push_back(std::move(row));
  }
  std::vector<std::string> total{"all families"};
  for (const auto& m : h.methods) {
    std::size_t s = 0, n = 0;
    for (const auto& c : cells) {
      if (c.method == m) s += c.stats.successes, n += c.stats.runs;
    }
    GroupStats g;
    g.runs = n;
    g.successes = s;
    g.success_ci = wilson_interval(s, n);
    total.push_back(rate_cell(g));
  }
  rows.push_back(std::move(total));
  d.table(header, rows);

  for (const auto& f : h.families) {
    d.heading(2, f);
    if (const auto fam = family_from_string(f)) d.paragraph(fmt::format("{}.", family_summary(*fam)));
    std::vector<std::vector<std::string>> rate_rows, cause_rows, anatomy_rows;
    std::vector<std::string> failed;
    for (const auto& m : h.methods) {
      const auto* c = find_cell(cells, f, m);
      if (!c) continue;
      const auto& g = c->stats;
      rate_rows.push_back({m, fmt::format("{}/{}", g.successes, g.runs), percent(g.success_rate),
                           fmt::format("{:.0f}–{:.0f} %", 100.0 * g.success_ci.lo, 100.0 * g.success_ci.hi),
                           mean_sd_cell(g.escape_time_success, 1), mean_sd_cell(g.energy_success, 2)});
      const auto& p = c->causes;
      cause_rows.push_back({m, fmt::format("{}", g.runs - g.successes), fmt::format("{}", p.collision),
                            fmt::format("{}", p.lost_members), fmt::format("{}", p.never_escaped),
                            fmt::format("{}", p.incomplete + p.other)});
      const auto& a = c->anatomy;
      anatomy_rows.push_back({m, fmt::format("{}", a.runs_cut_off),
                              fmt::format("{} ({} Follow, {} Align)", a.cut_off, a.cut_off_follow, a.cut_off_align),
                              fmt::format("{}", a.runs_split), fmt::format("{}", a.runs_unsafe),
                              fmt::format("{} ({} in the swarm)", a.unsafe, a.unsafe_in_swarm),
                              fmt::format("{}", a.runs_wall_contact), fmt::format("{}", a.runs_unsensed_threat)});
      if (!c->failed_cases.empty()) failed.push_back(fmt::format("{}: {}", m, joined(c->failed_cases, ", ")));
    }
    d.table({"method", "successes", "rate", "Wilson 95 %", "escape time [s]", "energy [kJ]"}, rate_rows);
    if (failed.empty()) {
      d.paragraph("No run of this family failed.");
      continue;
    }
    d.paragraph("Why the failed runs failed, one cause per run (the first that applies, in the order of the columns):");
    d.table({"method", "failed", "collision", "lost members", "never escaped (t_max)", "cut short / other"}, cause_rows);
    d.paragraph("Where the failed runs left their robots at the end (from each run's trajectories), and in how many a "
                "threat appeared that no robot ever came within R_s of (the swarm could not sense it):");
    d.table({"method", "runs with cut-off robots", "cut-off robots", "runs split in ≥ 3 groups", "runs with robots not safe",
             "robots not safe", "runs touching a wall", "runs with a threat no robot sensed"},
            anatomy_rows);
    d.paragraph("Failed cases (each reruns alone: `shoal-sim --scenario cases/NAME.yaml --method METHOD`):");
    d.bullets(failed);
  }

  d.heading(2, "Reproduce");
  std::string cmd = fmt::format("shoal-study generalize --seeds {} --cases {} --families {} --methods {}",
                                to_string(h.seeds), h.cases, joined(h.families), joined(h.methods));
  if (h.first_case != 1) cmd += fmt::format(" --first-case {}", h.first_case);
  if (h.params_source != "built-in defaults") cmd += " --params " + h.params_source;
  if (!h.overrides.empty()) cmd += " --set " + h.overrides;
  d.code_block(cmd + " --out DIR");
  return d;
}

std::string generalize_json(const GeneralizeHeader& h, const std::vector<GeneralizeCell>& cells) {
  nlohmann::ordered_json j;
  j["study"] = "generalization";
  j["seed_set"] = std::string(to_string(h.seeds));
  j["first_seed"] = first_seed(h.seeds) + static_cast<std::uint64_t>(h.first_case) - 1;
  j["cases_per_family"] = h.cases;
  j["families"] = h.families;
  j["methods"] = h.methods;
  j["engine"] = h.engine;
  j["version"] = h.version;
  j["params_source"] = h.params_source;
  j["params_sha256"] = h.params_sha256;
  j["overrides"] = h.overrides;
  auto& out = j["results"] = nlohmann::ordered_json::array();
  for (const auto& c : cells) {
    nlohmann::ordered_json r;
    r["family"] = c.family;
    r["method"] = c.method;
    r["runs"] = c.stats.runs;
    r["successes"] = c.stats.successes;
    r["success_rate"] = c.stats.success_rate;
    r["wilson95"] = {c.stats.success_ci.lo, c.stats.success_ci.hi};
    r["escape_time_s"] = mean_sd_json(c.stats.escape_time_success);
    r["energy_kj"] = mean_sd_json(c.stats.energy_success);
    r["causes"] = {{"collision", c.causes.collision},
                   {"lost_members", c.causes.lost_members},
                   {"never_escaped", c.causes.never_escaped},
                   {"incomplete", c.causes.incomplete},
                   {"other", c.causes.other}};
    const auto& a = c.anatomy;
    r["anatomy"] = {{"runs_cut_off", a.runs_cut_off},     {"cut_off", a.cut_off},
                    {"cut_off_follow", a.cut_off_follow}, {"cut_off_align", a.cut_off_align},
                    {"runs_split", a.runs_split},         {"runs_unsafe", a.runs_unsafe},
                    {"unsafe", a.unsafe},                 {"unsafe_in_swarm", a.unsafe_in_swarm},
                    {"runs_wall_contact", a.runs_wall_contact},     {"runs_unsensed_threat", a.runs_unsensed_threat}};
    r["failed_cases"] = c.failed_cases;
    out.push_back(std::move(r));
  }
  return j.dump(2) + "\n";
}

std::string generalize_report_stem(SeedSet s) { return fmt::format("generalization-{}", to_string(s)); }

void write_generalize_report(const std::filesystem::path& study_dir, const GeneralizeHeader& h,
                             const std::vector<GeneralizeCell>& cells) {
  const std::string stem = generalize_report_stem(h.seeds);
  const ReportDocument doc = generalize_document(h, cells);
  write_file_atomic(study_dir / (stem + ".md"), doc.markdown());
  write_file_atomic(study_dir / (stem + ".html"), doc.html(fmt::format("shoal: generalization study, {} seeds", to_string(h.seeds))));
  write_file_atomic(study_dir / (stem + ".json"), generalize_json(h, cells));
}

}  // namespace shoal::study
