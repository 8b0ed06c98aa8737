#include "paper_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "aggregate.hpp"
#include "alpha_analysis.hpp"
#include "case_generator.hpp"
#include "clearance_scenario.hpp"
#include "engine_fingerprint.hpp"
#include "failure_anatomy.hpp"
#include "paper_reference.hpp"
#include "report_document.hpp"
#include "shoal/agent/params_io.hpp"
#include "shoal/observer/pictures.hpp"
#include "shoal/observer/run_reader.hpp"
#include "shoal/observer/trajectory_svg.hpp"
#include "study_io.hpp"
#include "svg_chart.hpp"

namespace shoal::study {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<std::string> kMethods{"paper", "shoal", "fixed-ratio", "zhao", "novak", "berlinger"};
const std::vector<std::string> kFamilies{"static", "moving", "new-threats"};

std::string method_title(const std::string& m) {
  if (m == "paper") return "Paper, as written (Li & Yang)";
  if (m == "shoal") return "shoal (the paper's controller with shoal's rules)";
  if (m == "fixed-ratio") return "Fixed ratio (ablation)";
  if (m == "zhao") return "Zhao et al. (distance-based ratio)";
  if (m == "novak") return "Novák et al.";
  if (m == "berlinger") return "Berlinger et al.";
  return m;
}

std::string colour_of(const std::string& m) {
  if (m == "paper") return "#6d4c41";
  if (m == "shoal") return "#2e7d32";
  if (m == "fixed-ratio") return "#f9a825";
  if (m == "zhao") return "#1565c0";
  if (m == "novak") return "#8e24aa";
  if (m == "berlinger") return "#c62828";
  return "#607d8b";
}
constexpr const char* kPaperColour = "#9e9e9e";

std::optional<paper::Row> paper_row(const auto& table, const std::string& name) {
  for (const auto& r : table) {
    if (r.name == name) return r;
  }
  return std::nullopt;
}

// ---- number formatting -------------------------------------------------------

std::string ms(const MeanSd& m, int prec) {
  if (m.n == 0) return "–";
  if (m.n == 1) return fmt::format("{:.{}f} (1 run)", m.mean, prec);
  return fmt::format("{:.{}f} ± {:.{}f}", m.mean, prec, m.sd, prec);
}
std::string ms_n(const MeanSd& m, int prec) {
  if (m.n == 0) return "– (n=0)";
  if (m.n == 1) return fmt::format("{:.{}f} (n=1)", m.mean, prec);
  return fmt::format("{} (n={})", ms(m, prec), m.n);
}
std::string pct(double frac) { return fmt::format("{:.0f} %", 100.0 * frac); }
std::string success_cell(const GroupStats& g) {
  if (g.runs == 0) return "no runs";
  return fmt::format("{}/{} = {} [{:.0f}–{:.0f} %]", g.successes, g.runs, pct(g.success_rate), 100 * g.success_ci.lo,
                     100 * g.success_ci.hi);
}
std::string ratio_text(double r) { return std::isfinite(r) ? fmt::format("{:.2f}", r) : "n/a"; }
std::string times_text(double r) { return std::isfinite(r) ? fmt::format("×{:.2f}", r) : "n/a"; }
double ratio(const MeanSd& a, const MeanSd& b) { return a.n && b.n && b.mean != 0 ? a.mean / b.mean : kNaN; }
std::string saving_text(double s) { return std::isfinite(s) ? fmt::format("{:+.0f} %", 100.0 * s) : "n/a"; }
// population standard deviation (the paper's "standard deviation ... at different parameters")
double population_sd(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size()));
}
double mean_of(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m += x;
  return v.empty() ? kNaN : m / static_cast<double>(v.size());
}
std::string csv_num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : ""; }

// ---- files ------------------------------------------------------------------

class FigureFiles {
 public:
  explicit FigureFiles(fs::path dir) : dir_(std::move(dir)) {}
  /// Writes figures/<name>.svg (and .png when rsvg-convert works); returns the SVG text.
  std::string write(const std::string& name, std::string svg) {
    const fs::path svg_path = dir_ / "figures" / (name + ".svg");
    write_file_atomic(svg_path, svg);
    if (png_) {
      png_ = observer::svg_to_png(svg_path, dir_ / "figures" / (name + ".png"));
      if (!png_) spdlog::info("PNG figures skipped: rsvg-convert (librsvg2-bin) is missing or failed");
    }
    return svg;
  }
  static std::string rel(const std::string& name) { return "figures/" + name + ".svg"; }

 private:
  fs::path dir_;
  bool png_ = true;
};

void write_table_csv(const fs::path& dir, const std::string& name, const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows) {
  std::string out;
  for (std::size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + header[i];
  out += "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) out += (i ? "," : "") + r[i];
    out += "\n";
  }
  write_file_atomic(dir / "tables" / (name + ".csv"), out);
}

std::string failure_summary(const GroupStats& g) {
  const auto& f = g.failures;
  std::vector<std::string> parts;
  if (f.not_escaped) parts.push_back(fmt::format("{} never escaped", f.not_escaped));
  if (f.obstacle_collision) parts.push_back(fmt::format("{} with obstacle contacts", f.obstacle_collision));
  if (f.robot_collision) parts.push_back(fmt::format("{} with robot-robot contacts", f.robot_collision));
  if (f.wall_contact) parts.push_back(fmt::format("{} touching the arena wall", f.wall_contact));
  if (f.lost_members) parts.push_back(fmt::format("{} with lost members", f.lost_members));
  if (f.incomplete) parts.push_back(fmt::format("{} cut short", f.incomplete));
  if (parts.empty()) return "no failures";
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? ", " : "") + parts[i];
  return fmt::format("{} failed runs: {}", g.runs - g.successes, s);
}

struct Context {
  fs::path dir;
  const PaperPlan& plan;
  const std::vector<RunRow>& rows;
  FigureFiles figures;
  ReportDocument doc;
  std::vector<std::string> summary_points;  // the point-by-point comparison, filled by each section
};

GroupStats stats(const Context& c, const std::string& family, const std::string& method, const std::string& overrides = "") {
  return aggregate(select_rows(c.rows, family, method, overrides));
}

// ---- where failed runs left their robots -----------------------------------

struct AnatomySum {
  std::size_t failed = 0, with_cut_off = 0, cut_off = 0, cut_off_follow = 0, cut_off_align = 0, runaway_runs = 0;
  std::size_t with_unsafe = 0, unsafe = 0, unsafe_main = 0, unsafe_align = 0, split_runs = 0;
  std::int32_t max_hierarchy = 0;
  int robots = 0;
};

AnatomySum anatomy_of_failures(const Context& c, const std::vector<const RunRow*>& rows) {
  AnatomySum a;
  for (const auto* r : rows) {
    if (r->success) continue;
    ++a.failed;
    const auto f = failure_anatomy(observer::read_run_dir(c.dir / r->run_dir));
    a.robots = f.robots;
    if (f.cut_off > 0) ++a.with_cut_off;
    a.cut_off += static_cast<std::size_t>(f.cut_off);
    a.cut_off_follow += static_cast<std::size_t>(f.cut_off_follow);
    a.cut_off_align += static_cast<std::size_t>(f.cut_off_align);
    if (f.cut_off_runaway_index > 0) ++a.runaway_runs;
    if (f.unsafe > 0) ++a.with_unsafe;
    if (f.groups > 2) ++a.split_runs;
    a.unsafe += static_cast<std::size_t>(f.unsafe);
    a.unsafe_main += static_cast<std::size_t>(f.unsafe_in_main_group);
    a.unsafe_align += static_cast<std::size_t>(f.unsafe_align);
    a.max_hierarchy = std::max(a.max_hierarchy, f.max_hierarchy);
  }
  return a;
}

/// A table of where the failed runs of each (family, method) left their robots; returns the sums by method.
std::map<std::string, AnatomySum> anatomy_table(Context& c, const std::string& family, const std::vector<std::string>& methods,
                                                bool explain) {
  std::map<std::string, AnatomySum> out;
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : methods) {
    const auto a = anatomy_of_failures(c, select_rows(c.rows, family, m, ""));
    out[m] = a;
    rows.push_back({method_title(m), fmt::format("{}", a.failed), fmt::format("{}", a.with_cut_off),
                    fmt::format("{} ({} Follow, {} Align)", a.cut_off, a.cut_off_follow, a.cut_off_align),
                    fmt::format("{}", a.split_runs), fmt::format("{}", a.runaway_runs),
                    fmt::format("{}", a.with_unsafe), fmt::format("{} ({} in the swarm, {} in Align)", a.unsafe, a.unsafe_main, a.unsafe_align)});
  }
  if (explain) {
    c.doc.paragraph(fmt::format(
        "Where the failed runs ({}) left their robots at the end of the run (read from each run's trajectories): "
        "robots cut off from the swarm (outside its largest sensing-connected group) and their mode; runs split into "
        "three or more groups; runs where a cut-off robot's hierarchy index exceeds the number of robots (it can only "
        "count up like that when followers that lost the chain take their index from each other); robots left "
        "within the danger radius of a threat.",
        family));
  } else {
    c.doc.paragraph(fmt::format("Where the failed runs ({}) left their robots (columns as in Table I):", family));
  }
  c.doc.table({"method", "failed runs", "runs with cut-off robots", "cut-off robots", "runs split in ≥ 3 groups",
               "runs with a runaway hierarchy index", "runs with robots not safe", "robots not safe"},
              rows);
  return out;
}

std::string anatomy_sentence(const std::string& who, const std::string& family, const AnatomySum& a) {
  if (a.failed == 0) return "";
  std::string s = fmt::format("{}, {}: {} failed runs; in {} robots end cut off from the swarm ({} robots, {} in Follow "
                              "mode)",
                              who, family, a.failed, a.with_cut_off, a.cut_off, a.cut_off_follow);
  if (a.runaway_runs > 0) {
    s += fmt::format("; in {} of them a cut-off follower's hierarchy index has run away (up to {} for {} robots): "
                     "followers that lost sight of everyone nearer the Escape robot keep following each other, each "
                     "taking the other's index + 1",
                     a.runaway_runs, a.max_hierarchy, a.robots);
  }
  if (a.split_runs > 0) s += fmt::format("; {} runs end split into three or more groups", a.split_runs);
  s += fmt::format("; {} runs leave robots within the danger radius of a threat ({} robots, {} of them in the swarm).",
                   a.with_unsafe, a.unsafe, a.unsafe_main);
  return s;
}

// ---- Table I -----------------------------------------------------------------

void table_one(Context& c) {
  auto& d = c.doc;
  d.heading(2, "Table I: methods in the moving-obstacle family");
  std::map<std::string, GroupStats> g;
  for (const auto& m : kMethods) g[m] = stats(c, "moving", m);
  const GroupStats& prop = g["shoal"];
  const auto paper_prop = *paper_row(paper::kTableI, "proposed");
  d.paragraph(fmt::format(
      "{} moving-obstacle cases (seeds 1–{}), every method on every case. Escape time and energy are mean ± sd over "
      "the **successful** runs of each method (n given); ratios divide by the proposed method's mean. The paper's "
      "energy is in kJ of an unknown power model; ours is a motion power model (P = 0.29 + 7.4 v W per robot, Mei et "
      "al.), so only the ratios between methods are comparable, not the kJ. Success: 95 % Wilson interval in brackets.",
      c.plan.cases, c.plan.cases));
  std::vector<std::vector<std::string>> rows, csv;
  for (const auto& m : kMethods) {
    const auto& s = g[m];
    // the paper's row is its proposed method: ours as written, and shoal's
    const auto p = paper_row(paper::kTableI, m == "paper" || m == "shoal" ? std::string("proposed") : m);
    rows.push_back({method_title(m), success_cell(s), p ? fmt::format("{:.0f} %", p->success_pct) : "–",
                    ms_n(s.escape_time_success, 1), p ? fmt::format("{:.1f}", p->escape_time_s) : "–",
                    ms(s.energy_success, 2), p ? fmt::format("{:.2f}", p->energy_kj) : "–",
                    ratio_text(ratio(s.escape_time_success, prop.escape_time_success)),
                    p ? ratio_text(p->escape_time_s / paper_prop.escape_time_s) : "–",
                    ratio_text(ratio(s.energy_success, prop.energy_success)),
                    p ? ratio_text(p->energy_kj / paper_prop.energy_kj) : "–"});
    csv.push_back({m, fmt::format("{}", s.runs), fmt::format("{}", s.successes), csv_num(s.success_rate),
                   csv_num(s.success_ci.lo), csv_num(s.success_ci.hi), fmt::format("{}", s.escape_time_success.n),
                   csv_num(s.escape_time_success.n ? s.escape_time_success.mean : kNaN),
                   csv_num(s.escape_time_success.sd), csv_num(s.energy_success.n ? s.energy_success.mean : kNaN),
                   csv_num(s.energy_success.sd), csv_num(s.escape_time_escaped.n ? s.escape_time_escaped.mean : kNaN),
                   fmt::format("{}", s.escape_time_escaped.n), csv_num(s.energy_all.mean), csv_num(s.energy_all.sd),
                   p ? csv_num(p->success_pct / 100) : "", p ? csv_num(p->escape_time_s) : "",
                   p ? csv_num(p->energy_kj) : ""});
  }
  d.table({"method", "success (ours)", "success (paper)", "escape time [s] (ours)", "escape time [s] (paper)",
           "energy [kJ] (ours)", "energy [kJ] (paper)", "time / proposed (ours)", "time / proposed (paper)",
           "energy / proposed (ours)", "energy / proposed (paper)"},
          rows);
  write_table_csv(c.dir, "table1",
                  {"method", "runs", "successes", "success_rate", "success_ci_lo", "success_ci_hi", "n_success",
                   "escape_time_mean_s", "escape_time_sd_s", "energy_mean_kj", "energy_sd_kj",
                   "escape_time_escaped_mean_s", "n_escaped", "energy_all_mean_kj", "energy_all_sd_kj",
                   "paper_success_rate", "paper_escape_time_s", "paper_energy_kj"},
                  csv);

  d.paragraph("The same runs over all runs, and why the unsuccessful ones failed (a run can fail for several reasons; "
              "success needs an escape, no contact of any kind and no member outside the largest sensing-connected "
              "group at the end):");
  std::vector<std::vector<std::string>> all;
  for (const auto& m : kMethods) {
    const auto& s = g[m];
    const auto& f = s.failures;
    all.push_back({method_title(m), fmt::format("{}", s.runs), ms_n(s.escape_time_escaped, 1), ms(s.energy_all, 2),
                   fmt::format("{}", s.runs - s.successes), fmt::format("{}", f.not_escaped),
                   fmt::format("{}", f.obstacle_collision), fmt::format("{}", f.robot_collision),
                   fmt::format("{}", f.wall_contact), fmt::format("{}", f.lost_members)});
  }
  d.table({"method", "runs", "escape time [s], every escaped run", "energy [kJ], every run", "failed",
           "never escaped", "obstacle contact", "robot-robot contact", "wall contact", "lost members"},
          all);
  const auto anatomy = anatomy_table(c, "moving", kMethods, true);

  // figures
  BarChart success{"Table I: success rate, moving obstacles", "success rate [%]", {}, {}, "{:.0f}", 110.0};
  BarSeries ours{"ours", colour_of("shoal"), {}, {}, {}}, theirs{"paper", kPaperColour, {}, {}, {}};
  BarChart time{"Table I: escape time (successful runs, mean ± sd)", "escape time [s]", {}, {}, "{:.1f}", {}};
  BarSeries t_ours{"ours", colour_of("shoal"), {}, {}, {}}, t_paper{"paper", kPaperColour, {}, {}, {}};
  BarChart energy{"Table I: energy relative to the proposed method", "energy / proposed", {}, {}, "{:.2f}", {}};
  BarSeries e_ours{"ours", colour_of("shoal"), {}, {}, {}}, e_paper{"paper", kPaperColour, {}, {}, {}};
  for (const auto& m : kMethods) {
    const auto& s = g[m];
    const auto p = paper_row(paper::kTableI, m);
    for (auto* ch : {&success, &time, &energy}) ch->groups.push_back(m);
    ours.values.push_back(100 * s.success_rate);
    ours.notes.push_back(fmt::format("n={}", s.runs));
    theirs.values.push_back(p ? p->success_pct : kNaN);
    t_ours.values.push_back(s.escape_time_success.n ? s.escape_time_success.mean : kNaN);
    t_ours.errors.push_back(s.escape_time_success.sd);
    t_ours.notes.push_back(fmt::format("n={}", s.escape_time_success.n));
    t_paper.values.push_back(p ? p->escape_time_s : kNaN);
    const double r = ratio(s.energy_success, prop.energy_success);
    e_ours.values.push_back(r);
    // sd of the ratio: the method's sd scaled by the proposed mean (the proposed mean's own spread is not propagated)
    e_ours.errors.push_back(std::isfinite(r) ? s.energy_success.sd / prop.energy_success.mean : kNaN);
    e_ours.notes.push_back(fmt::format("n={}", s.energy_success.n));
    e_paper.values.push_back(p ? p->energy_kj / paper_prop.energy_kj : kNaN);
  }
  success.series = {ours, theirs};
  time.series = {t_ours, t_paper};
  energy.series = {e_ours, e_paper};
  d.figure(FigureFiles::rel("table1_success"), c.figures.write("table1_success", bar_chart_svg(success)),
           "Table I, success rate per method (ours: n runs each; paper: 30 cases).");
  d.figure(FigureFiles::rel("table1_time"), c.figures.write("table1_time", bar_chart_svg(time)),
           "Table I, escape time over successful runs (error bars: ±1 sd; n under each bar). The paper gives no sd.");
  d.figure(FigureFiles::rel("table1_energy"), c.figures.write("table1_energy", bar_chart_svg(energy)),
           "Table I, energy over successful runs divided by the proposed method's mean (error bars: the method's sd "
           "divided by the proposed mean).");

  // point-by-point comparison
  std::vector<std::string> pts;
  std::vector<std::string> order_ours, order_paper{"shoal", "zhao", "novak", "berlinger"};
  {
    std::vector<std::string> four{"shoal", "zhao", "novak", "berlinger"};
    std::stable_sort(four.begin(), four.end(),
                     [&](const auto& a, const auto& b) { return g[a].success_rate > g[b].success_rate; });
    order_ours = four;
  }
  auto join = [](const std::vector<std::string>& v, const char* sep) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
  };
  pts.push_back(fmt::format("Success ranking of the four methods of Table I: paper {}; ours {} ({}).",
                            join(order_paper, " > "), join(order_ours, " ≥ "),
                            order_ours == order_paper ? "**same order**" : "**different order**"));
  for (const auto& m : std::vector<std::string>{"shoal", "zhao", "novak", "berlinger"}) {
    const auto p = *paper_row(paper::kTableI, m);
    const auto& s = g[m];
    const bool inside = p.success_pct / 100 >= s.success_ci.lo - 1e-9 && p.success_pct / 100 <= s.success_ci.hi + 1e-9;
    pts.push_back(fmt::format("{}: success {} vs the paper's {:.0f} % — {}.", method_title(m), success_cell(s),
                              p.success_pct,
                              inside ? "the paper's value lies inside our 95 % interval (**agrees**)"
                                     : "the paper's value lies outside our 95 % interval (**differs**)"));
  }
  pts.push_back(fmt::format("Proposed method: {} successful moving-obstacle runs (the target is at least 29 of 30).",
                            fmt::format("{} of {}", prop.successes, prop.runs)));
  for (const auto& m : std::vector<std::string>{"zhao", "novak", "berlinger"}) {
    const auto p = *paper_row(paper::kTableI, m);
    const double rt = ratio(g[m].escape_time_success, prop.escape_time_success);
    const double re = ratio(g[m].energy_success, prop.energy_success);
    const double pt = p.escape_time_s / paper_prop.escape_time_s, pe = p.energy_kj / paper_prop.energy_kj;
    auto same_side = [](double a, double b) { return std::isfinite(a) && ((a > 1) == (b > 1)); };
    pts.push_back(fmt::format(
        "{} vs proposed (successful runs): escape time {} (paper ×{:.2f}), energy {} (paper ×{:.2f}) — {}.",
        method_title(m), times_text(rt), pt, times_text(re), pe,
        !std::isfinite(rt) ? "no successful run to compare"
        : same_side(rt, pt) && same_side(re, pe) ? "same direction as the paper (**agrees in direction**)"
                                                 : "**differs in direction** from the paper"));
  }
  if (const auto t = anatomy_sentence("Proposed", "moving obstacles", anatomy.at("shoal")); !t.empty()) pts.push_back(t);
  c.summary_points.insert(c.summary_points.end(), pts.begin(), pts.end());

  d.heading(3, "Why each method ends as it does (from its own rules)");
  auto main_cause = [](const GroupStats& s) {
    const auto& f = s.failures;
    const std::vector<std::pair<std::size_t, std::string>> causes{
        {f.not_escaped, "never escaping"},      {f.lost_members, "lost members"}, {f.robot_collision, "robot-robot contacts"},
        {f.obstacle_collision, "obstacle contacts"}, {f.wall_contact, "wall contacts"}};
    std::size_t best = 0;
    std::string name;
    for (const auto& [n, what] : causes) {
      if (n > best) best = n, name = what;
    }
    return best == 0 ? std::string("none") : fmt::format("{} ({} of {} runs)", name, best, s.runs);
  };
  auto bullet = [&](const std::string& m, const std::string& rules) {
    return fmt::format("**{}** ({} success; most common failure: {}). {} {}.", method_title(m), pct(g[m].success_rate),
                       main_cause(g[m]), rules, failure_summary(g[m]));
  };
  const auto& bl = anatomy.at("berlinger");
  d.bullets({
      bullet("shoal", "The Escape robot descends its own BINN landscape (threat +E, obstacles −E); Follow robots "
                         "move up the attraction landscape toward the robot of lowest hierarchy index they see, and "
                         "raise α_A while negative activity (an obstacle) surrounds them."),
      bullet("zhao", "Everything as the proposed method except the ratio rule: α_A follows only whether Avr(i) exceeds "
                     "R_d, whatever obstacles are near (Fig. 11b measures what that does next to the moving obstacle)."),
      bullet("fixed-ratio", fmt::format("α_A/α_R is held at {:.2f}/{:.2f} (adaptive.fixed_alpha_A) throughout; nothing "
                                        "answers crowding next to obstacles or gaps a moving obstacle opens.",
                                        c.plan.base.adaptive.fixed_alpha_A, 1 - c.plan.base.adaptive.fixed_alpha_A)),
      bullet("novak", fmt::format("Boids cohesion, separation and alignment in steering form plus a repulsion that "
                                  "grows as the threat or an obstacle comes closer — the same law for both, as the paper "
                                  "says. Nothing plans a path: robots are pushed off obstacles, not routed round them, "
                                  "and the steering's velocity memory keeps a fleeing robot moving after the threat is "
                                  "out of sight ({} of {} runs touch the arena wall). Only robots that see the threat or "
                                  "an escaping neighbour flee; cohesion alone does not pull the rest along: its failed "
                                  "runs leave {} robots within the danger radius of the threat, {} of them never out of "
                                  "Normal (Align) mode.",
                                  g["novak"].failures.wall_contact, g["novak"].runs, anatomy.at("novak").unsafe,
                                  anatomy.at("novak").unsafe_align)),
      bullet("berlinger", fmt::format("The fountain rule flees at ±110° to the predator bearing and regroups by a "
                                      "Lennard-Jones potential; robots that see neither the threat nor an escaping "
                                      "neighbour stay at rest. Obstacles are not in its rules ({} of {} runs with "
                                      "obstacle contacts; the paper: \"many robots collide with obstacles\"). Its failed "
                                      "runs leave {} robots within the danger radius of the threat, {} of them never "
                                      "recruited (Align). Its escape heading is held at 110° from the threat bearing, not "
                                      "away from it; with the threat near a corner that heading often runs along or into "
                                      "a wall ({} of {} runs touch the arena wall).",
                                      g["berlinger"].failures.obstacle_collision, g["berlinger"].runs, bl.unsafe,
                                      bl.unsafe_align, g["berlinger"].failures.wall_contact, g["berlinger"].runs)),
  });
}

// ---- Fig. 7 ------------------------------------------------------------------

void figure_seven(Context& c) {
  auto& d = c.doc;
  d.heading(2, "Fig. 7: the paper's method, shoal's and the fixed ratio in the three families");
  d.paragraph(fmt::format(
      "{} cases per family. Mean ± sd over successful runs. The fixed ratio is the ablation of shoal's method, so "
      "the savings compare those two: savings = 1 − shoal / fixed-ratio of those means "
      "(positive: shoal's method is faster / spends less). The paired columns use only the cases where both "
      "methods succeeded, which removes the case-to-case spread.",
      c.plan.cases));
  std::vector<std::vector<std::string>> rows, savings, csv;
  BarChart time{"Fig. 7(a): escape time (successful runs)", "escape time [s]", {}, {}, "{:.1f}", {}};
  BarChart energy{"Fig. 7(b): energy (successful runs)", "energy [kJ]", {}, {}, "{:.2f}", {}};
  std::map<std::string, BarSeries> ts, es;
  for (const auto& m : {"paper", "shoal", "fixed-ratio"}) {
    ts[m] = {m, colour_of(m), {}, {}, {}};
    es[m] = {m, colour_of(m), {}, {}, {}};
  }
  for (const auto& f : kFamilies) {
    time.groups.push_back(f);
    energy.groups.push_back(f);
    std::map<std::string, GroupStats> g;
    for (const auto& m : {"paper", "shoal", "fixed-ratio"}) {  // the paper's method beside shoal's
      g[m] = stats(c, f, m);
      const auto& s = g[m];
      rows.push_back({f, m, success_cell(s), ms_n(s.escape_time_success, 1), ms_n(s.energy_success, 2),
                      ms_n(s.escape_time_escaped, 1), ms(s.energy_all, 2)});
      ts[m].values.push_back(s.escape_time_success.n ? s.escape_time_success.mean : kNaN);
      ts[m].errors.push_back(s.escape_time_success.sd);
      ts[m].notes.push_back(fmt::format("n={}", s.escape_time_success.n));
      es[m].values.push_back(s.energy_success.n ? s.energy_success.mean : kNaN);
      es[m].errors.push_back(s.energy_success.sd);
      es[m].notes.push_back(fmt::format("n={}", s.energy_success.n));
      csv.push_back({f, m, fmt::format("{}", s.runs), fmt::format("{}", s.successes),
                     csv_num(s.escape_time_success.n ? s.escape_time_success.mean : kNaN), csv_num(s.escape_time_success.sd),
                     csv_num(s.energy_success.n ? s.energy_success.mean : kNaN), csv_num(s.energy_success.sd)});
    }
    const double st = 1 - ratio(g["shoal"].escape_time_success, g["fixed-ratio"].escape_time_success);
    const double se = 1 - ratio(g["shoal"].energy_success, g["fixed-ratio"].energy_success);
    // paired: cases where both succeeded
    const auto pr = select_rows(c.rows, f, "shoal", ""), fr = select_rows(c.rows, f, "fixed-ratio", "");
    std::vector<double> tp, tf, ep, ef;
    for (const auto* a : pr) {
      for (const auto* b : fr) {
        if (a->case_seed == b->case_seed && a->success && b->success) {
          tp.push_back(*a->escape_time_s);
          tf.push_back(*b->escape_time_s);
          ep.push_back(a->energy_kj);
          ef.push_back(b->energy_kj);
        }
      }
    }
    const double pst = tp.empty() ? kNaN : 1 - mean_of(tp) / mean_of(tf);
    const double pse = ep.empty() ? kNaN : 1 - mean_of(ep) / mean_of(ef);
    savings.push_back({f, saving_text(st), saving_text(se), fmt::format("{}", tp.size()), saving_text(pst),
                       saving_text(pse),
                       f == "moving" ? fmt::format("over {:.0f} % / {:.0f} %", 100 * paper::kFig7MovingTimeSaving,
                                                   100 * paper::kFig7MovingEnergySaving)
                                     : "positive (\"more effective in all scenarios\"), value not given"});
    const bool both_positive = std::isfinite(st) && std::isfinite(se) && st > 0 && se > 0;
    if (f == "moving") {
      c.summary_points.push_back(fmt::format(
          "Fig. 7, moving obstacles: the proposed method saves {} of the escape time and {} of the energy against the "
          "fixed ratio (paired over {} cases: {} / {}); the paper: over 31 % / 30 % — {}.",
          saving_text(st), saving_text(se), tp.size(), saving_text(pst), saving_text(pse),
          !both_positive ? "**differs**: no saving in our runs"
          : st >= 0.31 && se >= 0.30 ? "**agrees**"
                                     : "**same direction, smaller saving**"));
      c.summary_points.push_back(fmt::format(
          "Fig. 7, moving obstacles, success: proposed {} vs fixed ratio {} (the paper's Fig. 7 shows no success rates).",
          pct(g["shoal"].success_rate), pct(g["fixed-ratio"].success_rate)));
    } else {
      c.summary_points.push_back(fmt::format(
          "Fig. 7, {}: saving {} time, {} energy (paired over {} cases: {} / {}); success proposed {} vs fixed ratio "
          "{}. The paper: the proposed method is more effective in all scenarios — {}.",
          f, saving_text(st), saving_text(se), tp.size(), saving_text(pst), saving_text(pse),
          pct(g["shoal"].success_rate), pct(g["fixed-ratio"].success_rate),
          both_positive ? "**agrees in direction**" : "**differs**: the proposed method is not both faster and cheaper here"));
    }
  }
  d.table({"family", "method", "success", "escape time [s], successful", "energy [kJ], successful",
           "escape time [s], every escaped run", "energy [kJ], every run"},
          rows);
  d.table({"family", "time saving", "energy saving", "cases both succeeded", "paired time saving",
           "paired energy saving", "paper (time / energy)"},
          savings);
  write_table_csv(c.dir, "fig7",
                  {"family", "method", "runs", "successes", "escape_time_mean_s", "escape_time_sd_s", "energy_mean_kj",
                   "energy_sd_kj"},
                  csv);
  for (const auto& f : {"static", "new-threats"}) {
    const auto a = anatomy_table(c, f, {"shoal", "fixed-ratio"}, false);
    if (const auto t = anatomy_sentence("Proposed", f, a.at("shoal")); !t.empty()) c.summary_points.push_back(t);
  }
  time.series = {ts["paper"], ts["shoal"], ts["fixed-ratio"]};
  energy.series = {es["paper"], es["shoal"], es["fixed-ratio"]};
  d.figure(FigureFiles::rel("fig7_time"), c.figures.write("fig7_time", bar_chart_svg(time)),
           "Fig. 7(a) recomputed: escape time, mean ± sd over successful runs (n under each bar).");
  d.figure(FigureFiles::rel("fig7_energy"), c.figures.write("fig7_energy", bar_chart_svg(energy)),
           "Fig. 7(b) recomputed: energy (motion power model), mean ± sd over successful runs.");
}

// ---- Tables II and III ------------------------------------------------------

void sweep_table(Context& c, const std::string& title, const std::string& symbol, const std::string& file,
                 const std::vector<SweepPoint>& points, const auto& paper_rows, double paper_sd_time,
                 double paper_sd_energy) {
  auto& d = c.doc;
  d.heading(2, title);
  d.paragraph(fmt::format(
      "The proposed method on the {} moving-obstacle cases with only {} changed. The row of the default value is the "
      "same set of runs as the proposed row of Table I.",
      c.plan.cases, symbol));
  std::vector<std::vector<std::string>> rows, csv;
  std::vector<double> our_t, our_e, paper_t, paper_e;  // rows where every run succeeded (the paper's condition)
  BarChart time{title + ": escape time (successful runs)", "escape time [s]", {}, {}, "{:.1f}", {}};
  BarChart energy{title + ": energy (successful runs)", "energy [kJ]", {}, {}, "{:.2f}", {}};
  BarSeries ts{"ours", colour_of("shoal"), {}, {}, {}}, es{"ours", colour_of("shoal"), {}, {}, {}};
  BarSeries tp{"paper", kPaperColour, {}, {}, {}};
  std::vector<std::string> outside_ci;  // rows whose paper success lies outside our 95 % interval
  double lo_rate = 1.0, hi_rate = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& pt = points[i];
    const auto s = stats(c, "moving", "shoal", pt.label);
    const auto& p = paper_rows[i];
    const std::string v = fmt::format("{}", pt.value);
    rows.push_back({fmt::format("{} = {}{}", symbol, v, pt.label.empty() ? " (default)" : ""), success_cell(s),
                    fmt::format("{:.0f} %", p.success_pct), ms_n(s.escape_time_success, 1),
                    fmt::format("{:.1f}", p.escape_time_s), ms(s.energy_success, 2), fmt::format("{:.2f}", p.energy_kj)});
    csv.push_back({v, fmt::format("{}", s.runs), fmt::format("{}", s.successes), csv_num(s.success_rate),
                   csv_num(s.escape_time_success.n ? s.escape_time_success.mean : kNaN), csv_num(s.escape_time_success.sd),
                   csv_num(s.energy_success.n ? s.energy_success.mean : kNaN), csv_num(s.energy_success.sd),
                   csv_num(p.success_pct / 100), csv_num(p.escape_time_s), csv_num(p.energy_kj)});
    time.groups.push_back(symbol + "=" + v);
    energy.groups.push_back(symbol + "=" + v);
    ts.values.push_back(s.escape_time_success.n ? s.escape_time_success.mean : kNaN);
    ts.errors.push_back(s.escape_time_success.sd);
    ts.notes.push_back(fmt::format("n={}", s.escape_time_success.n));
    tp.values.push_back(p.escape_time_s);
    es.values.push_back(s.energy_success.n ? s.energy_success.mean : kNaN);
    es.errors.push_back(s.energy_success.sd);
    es.notes.push_back(fmt::format("n={}", s.energy_success.n));
    if (p.success_pct >= 100) {
      paper_t.push_back(p.escape_time_s);
      paper_e.push_back(p.energy_kj);
      if (s.escape_time_success.n) {
        our_t.push_back(s.escape_time_success.mean);
        our_e.push_back(s.energy_success.mean);
      }
    }
    lo_rate = std::min(lo_rate, s.success_rate);
    hi_rate = std::max(hi_rate, s.success_rate);
    if (p.success_pct / 100 < s.success_ci.lo - 1e-9 || p.success_pct / 100 > s.success_ci.hi + 1e-9) {
      outside_ci.push_back(fmt::format("{} = {}: {} vs {:.0f} %", symbol, v, pct(s.success_rate), p.success_pct));
    }
  }
  d.table({symbol, "success (ours)", "success (paper)", "escape time [s] (ours)", "escape time [s] (paper)",
           "energy [kJ] (ours)", "energy [kJ] (paper)"},
          rows);
  write_table_csv(c.dir, file,
                  {symbol, "runs", "successes", "success_rate", "escape_time_mean_s", "escape_time_sd_s",
                   "energy_mean_kj", "energy_sd_kj", "paper_success_rate", "paper_escape_time_s", "paper_energy_kj"},
                  csv);
  const double ot = population_sd(our_t), oe = population_sd(our_e);
  const double pt = population_sd(paper_t), pe = population_sd(paper_e);
  const double ort = ot / mean_of(our_t), ore = oe / mean_of(our_e);
  d.paragraph(fmt::format(
      "Spread of the row means (population sd, as the paper computes it) over the rows where the paper has 100 % "
      "success: ours, over the {} of those rows with at least one successful run, {:.2f} s ({:.1f} % of the mean) "
      "escape time and {:.3f} kJ ({:.1f} %) energy; the paper quotes {:.2f} s and {:.2f} kJ, which its own {} rows "
      "give: {:.2f} s ({:.1f} %) and {:.2f} kJ ({:.1f} %).",
      our_t.size(), ot, 100 * ort, oe, 100 * ore, paper_sd_time, paper_sd_energy, paper_t.size(), pt,
      100 * pt / mean_of(paper_t), pe, 100 * pe / mean_of(paper_e)));
  auto join = [](const std::vector<std::string>& v) {
    std::string out;
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "; " : "") + v[i];
    return out;
  };
  const bool small = std::isfinite(ort) && std::isfinite(ore) && ort < 0.05 && ore < 0.05;
  c.summary_points.push_back(fmt::format(
      "{}: success {}–{} across the rows — {}. Escape time and energy of the successful runs vary by {:.1f} % and "
      "{:.1f} % (relative sd over {} rows) against the paper's {:.1f} % and {:.1f} % — {}.",
      title, pct(lo_rate), pct(hi_rate),
      outside_ci.empty() ? "the paper's success lies inside our 95 % interval in every row (**agrees**)"
                         : "**differs**: the paper's success lies outside our 95 % interval for " + join(outside_ci),
      100 * ort, 100 * ore, our_t.size(), 100 * pt / mean_of(paper_t), 100 * pe / mean_of(paper_e),
      small ? "**agrees**: where runs succeed, performance is insensitive to " + symbol + " (our threshold: relative sd < 5 %)"
            : "**differs**: our successful runs depend more on " + symbol + " than the paper's (relative sd ≥ 5 %)"));
  time.series = {ts, tp};
  energy.series = {es};
  d.figure(FigureFiles::rel(file + "_time"), c.figures.write(file + "_time", bar_chart_svg(time)),
           title + ", escape time: ours (mean ± sd over successful runs, n under each bar) and the paper's.");
  d.figure(FigureFiles::rel(file + "_energy"), c.figures.write(file + "_energy", bar_chart_svg(energy)),
           title + ", energy (ours; the paper's kJ are on another scale).");
}

// ---- Fig. 10 -----------------------------------------------------------------

void figure_ten(Context& c) {
  auto& d = c.doc;
  d.heading(2, "Fig. 10: obstacle clearance and σ (one robot)");
  d.paragraph(
      "The paper gives no geometry for Fig. 10, so the study uses its own small scenario (`cases/clearance-001.yaml`): "
      "one robot 5.7 m from a threat at (10, 10) escapes along the diagonal of the 70 × 70 m arena past two 4 × 4 m "
      "boxes whose corners reach into its straight way out, one on each side. Only σ changes. Min clearance is the "
      "smallest robot-surface to obstacle-surface distance over the run, both in the world's model of the boxes "
      "(rows of 1 m circles; this model decides contacts) and against the exact boxes. One run per σ: the runs are "
      "deterministic, so repeating them gives the same numbers.");
  std::vector<std::vector<std::string>> rows, csv;
  std::vector<observer::RunRecord> runs;
  std::vector<double> clearances;
  std::vector<std::string> labels;
  for (const auto& pt : c.plan.sigma_points) {
    const auto sel = select_rows(c.rows, "clearance", "shoal", pt.label);
    if (sel.empty()) continue;
    const RunRow& r = *sel.front();
    runs.push_back(observer::read_run_dir(c.dir / r.run_dir));
    const double exact = min_box_clearance(runs.back());
    clearances.push_back(r.min_clearance_m);
    labels.push_back(fmt::format("{}", pt.value));
    rows.push_back({fmt::format("σ = {}{}", pt.value, pt.label.empty() ? " (default)" : ""), r.success ? "yes" : "no",
                    r.escape_time_s ? fmt::format("{:.1f}", *r.escape_time_s) : "never", fmt::format("{:.2f}", r.min_clearance_m),
                    fmt::format("{:.2f}", exact), fmt::format("{}", r.obstacle_collisions),
                    fmt::format("{:.1f}", r.path_length_total_m)});
    csv.push_back({fmt::format("{}", pt.value), r.success ? "true" : "false", r.escape_time_s ? csv_num(*r.escape_time_s) : "",
                   csv_num(r.min_clearance_m), csv_num(exact), fmt::format("{}", r.obstacle_collisions),
                   csv_num(r.path_length_total_m)});
  }
  d.table({"σ", "success", "escape time [s]", "min clearance [m] (world model)", "min clearance [m] (exact boxes)",
           "obstacle contacts", "path length [m]"},
          rows);
  write_table_csv(c.dir, "fig10",
                  {"sigma", "success", "escape_time_s", "min_clearance_world_m", "min_clearance_boxes_m",
                   "obstacle_collisions", "path_length_m"},
                  csv);
  const std::vector<std::string> colours{"#d32f2f", "#2e7d32", "#1565c0"};  // the paper's red, green, blue
  std::vector<ClearanceTrace> traces;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    traces.push_back({"σ = " + labels[i], colours[i % colours.size()], &runs[i],
                      fmt::format("min clearance {:.2f} m", clearances[i])});
  }
  d.figure(FigureFiles::rel("fig10_clearance"),
           c.figures.write("fig10_clearance", clearance_figure_svg(traces, "Fig. 10: one robot, three values of σ")),
           "Fig. 10 recomputed: the robot's path for each σ (markers every 2.5 s), boxes grey, threat purple.");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    observer::SvgOptions o;
    o.title = "σ = " + labels[i];
    o.panel_width_px = 300;
    const std::string name = "fig10_run_sigma" + labels[i];
    d.figure(FigureFiles::rel(name), c.figures.write(name, observer::trajectory_svg(runs[i], o)),
             "The σ = " + labels[i] + " run drawn by the run pictures (whole arena, trail coloured by mode).");
  }
  if (clearances.size() == 3) {
    const bool monotone = clearances[0] < clearances[1] && clearances[1] < clearances[2];
    c.summary_points.push_back(fmt::format(
        "Fig. 10: min clearance {:.2f} / {:.2f} / {:.2f} m for σ = {} / {} / {}. The paper: σ = −1.4 clips corners "
        "(no clearance), −0.5 keeps a moderate one, −0.1 a strong one — {}.",
        clearances[0], clearances[1], clearances[2], labels[0], labels[1], labels[2],
        monotone ? (clearances[0] <= 0.05 ? "**agrees** (clearance grows with σ; at −1.4 the robot touches or clips a box)"
                                          : "**agrees in order** (clearance grows with σ), though σ = −1.4 still keeps "
                                            "some distance")
                 : "**differs**: clearance does not grow with σ here"));
  }
}

// ---- Fig. 11b ----------------------------------------------------------------

struct MethodAlpha {
  std::vector<double> run_near_means, run_far_means;
  std::size_t near_steps = 0, near_up = 0, near_down = 0, runs_with_near = 0, runs = 0;
  std::vector<std::vector<double>> entries;
};

void figure_eleven(Context& c) {
  auto& d = c.doc;
  d.heading(2, "Fig. 11b: the ratio α_A near a moving obstacle, neurodynamics-based vs distance-based");
  d.paragraph(fmt::format(
      "From `trajectories.csv` (column `alpha_A`) of the default proposed and zhao runs of the {} moving-obstacle "
      "cases. A robot counts as near the moving obstacle while it is in Follow mode and its surface is within {:.1f} m "
      "of the moving obstacle's surface (α_A only steers Follow robots). Per run, α_A is averaged over those near "
      "robot-steps and over the other Follow robot-steps; the table gives mean ± sd of these run means over the runs "
      "that have any near step.",
      c.plan.cases, kNearObstacleM));
  std::map<std::string, MethodAlpha> ma;
  std::optional<std::uint64_t> example_seed;
  std::map<std::string, AlphaRunAnalysis> example;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(c.plan.cases); ++seed) {
    std::map<std::string, AlphaRunAnalysis> here;
    for (const auto& m : {"shoal", "zhao"}) {
      const auto sel = select_rows(c.rows, "moving", m, "");
      const RunRow* row = nullptr;
      for (const auto* r : sel) row = r->case_seed == seed ? r : row;
      if (row == nullptr) continue;
      auto a = analyse_alpha(observer::read_run_dir(c.dir / row->run_dir), kNearObstacleM);
      auto& s = ma[m];
      ++s.runs;
      if (a.near_steps > 0) {
        ++s.runs_with_near;
        s.run_near_means.push_back(a.mean_alpha_near);
      }
      if (a.far_steps > 0) s.run_far_means.push_back(a.mean_alpha_far);
      s.near_steps += a.near_steps;
      s.near_up += a.near_up;
      s.near_down += a.near_down;
      s.entries.insert(s.entries.end(), a.entries.begin(), a.entries.end());
      for (auto& tr : a.traces) tr.near.shrink_to_fit();
      here[m] = std::move(a);
    }
    // the example: the first case (lowest seed) where both methods spend >= 1 s near the moving obstacle
    if (!example_seed && here.size() == 2 && here["shoal"].near_steps >= 10 && here["zhao"].near_steps >= 10) {
      example_seed = seed;
      example = std::move(here);
    }
  }
  std::vector<std::vector<std::string>> rows, csv;
  for (const auto& m : {"shoal", "zhao"}) {
    auto& s = ma[m];
    const double up = s.near_steps ? static_cast<double>(s.near_up) / static_cast<double>(s.near_steps) : kNaN;
    const double down = s.near_steps ? static_cast<double>(s.near_down) / static_cast<double>(s.near_steps) : kNaN;
    const auto near = mean_sd(s.run_near_means), far = mean_sd(s.run_far_means);
    rows.push_back({method_title(m), fmt::format("{} of {}", s.runs_with_near, s.runs), fmt::format("{}", s.near_steps),
                    ms_n(near, 3), ms_n(far, 3), std::isfinite(up) ? pct(up) : "–", std::isfinite(down) ? pct(down) : "–"});
    csv.push_back({m, fmt::format("{}", s.runs), fmt::format("{}", s.runs_with_near), fmt::format("{}", s.near_steps),
                   csv_num(near.n ? near.mean : kNaN), csv_num(near.sd), csv_num(far.n ? far.mean : kNaN),
                   csv_num(far.sd), csv_num(up), csv_num(down)});
  }
  d.table({"method", "runs with a near Follow robot", "near robot-steps", "α_A near (run means)", "α_A elsewhere (run means)",
           "near steps where α_A rose", "near steps where α_A fell"},
          rows);
  write_table_csv(c.dir, "fig11b",
                  {"method", "runs", "runs_with_near", "near_steps", "alpha_near_mean", "alpha_near_sd",
                   "alpha_far_mean", "alpha_far_sd", "share_near_rising", "share_near_falling"},
                  csv);

  // entry-aligned mean +- sd
  LineChart aligned{"Fig. 11b: α_A around a follower's first approach to the moving obstacle (all runs)",
                    "time from the first approach [s]", "α_A", {}, {{0.0, 20.0}}, "", std::pair<double, double>{0.0, 1.0}};
  const auto offsets = entry_offsets_s();
  for (const auto& m : {"shoal", "zhao"}) {
    LineSeries s{fmt::format("{} (mean ± sd, {} approaches)", m, ma[m].entries.size()), colour_of(m), {}, {}, {}, {}, false};
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      std::vector<double> v;
      for (const auto& e : ma[m].entries) {
        if (std::isfinite(e[k])) v.push_back(e[k]);
      }
      if (v.size() < 3) continue;
      const auto st = mean_sd(v);
      s.x.push_back(offsets[k]);
      s.y.push_back(st.mean);
      s.band_lo.push_back(st.mean - st.sd);
      s.band_hi.push_back(st.mean + st.sd);
    }
    aligned.series.push_back(std::move(s));
  }
  aligned.shaded_x.clear();
  d.figure(FigureFiles::rel("fig11b_aligned"), c.figures.write("fig11b_aligned", line_chart_svg(aligned)),
           "Fig. 11b over all runs: α_A of every Follow robot aligned at its first approach (t = 0) to the moving "
           "obstacle; line: mean, band: ±1 sd, over the approaches counted in the legend.");

  if (example_seed) {
    for (const auto& m : {"shoal", "zhao"}) {
      auto& a = example[m];
      std::vector<const AlphaTrace*> top;
      for (const auto& tr : a.traces) top.push_back(&tr);
      std::stable_sort(top.begin(), top.end(), [](auto* x, auto* y) { return x->near_steps > y->near_steps; });
      if (top.size() > 2) top.resize(2);
      LineChart ch{fmt::format("Fig. 11b, moving-{:03d}, {}: the two robots longest near the moving obstacle",
                               *example_seed, m),
                   "t [s]", "α_A", {}, {}, "", std::pair<double, double>{0.0, 1.0}};
      ch.shaded_label = top.empty() ? "" : fmt::format("robot {} near the moving obstacle", top.front()->robot);
      bool dashed = false;
      for (const auto* tr : top) {
        // raw alpha_A faint, its 1 s centred running mean on top
        LineSeries raw{"", colour_of(m), tr->t, tr->alpha, {}, {}, dashed};
        raw.opacity = 0.3;
        raw.stroke_width = 1.0;
        raw.in_legend = false;
        ch.series.push_back(raw);
        LineSeries mean{fmt::format("robot {} (1 s mean)", tr->robot), colour_of(m), tr->t,
                        {}, {}, {}, dashed};
        for (std::size_t i = 0; i < tr->alpha.size(); ++i) {
          const std::size_t a = i >= 5 ? i - 5 : 0, b = std::min(tr->alpha.size(), i + 6);
          double sum = 0;
          for (std::size_t k = a; k < b; ++k) sum += tr->alpha[k];
          mean.y.push_back(sum / static_cast<double>(b - a));
        }
        ch.series.push_back(std::move(mean));
        dashed = true;
      }
      if (!top.empty()) {
        const auto* tr = top.front();
        for (std::size_t i = 0; i < tr->near.size(); ++i) {
          if (!tr->near[i]) continue;
          std::size_t j = i;
          while (j + 1 < tr->near.size() && tr->near[j + 1]) ++j;
          ch.shaded_x.push_back({tr->t[i], tr->t[j]});
          i = j;
        }
      }
      const std::string name = std::string("fig11b_example_") + m;
      d.figure(FigureFiles::rel(name), c.figures.write(name, line_chart_svg(ch)),
               fmt::format("Fig. 11b, one case: moving-{:03d} (the first case, by seed, where both methods have a "
                           "Follow robot near the moving obstacle for at least 1 s), {}. Lines: 1 s centred running "
                           "means; faint: α_A at every step. Grey: the first robot's near intervals.",
                           *example_seed, m));
    }
  } else {
    d.paragraph("No case has Follow robots near the moving obstacle for at least 1 s under both methods, so no example "
                "is drawn.");
  }
  const auto pn = mean_sd(ma["shoal"].run_near_means), pf = mean_sd(ma["shoal"].run_far_means);
  const auto zn = mean_sd(ma["zhao"].run_near_means), zf = mean_sd(ma["zhao"].run_far_means);
  if (pn.n && zn.n) {
    const bool prop_up = pn.mean > pf.mean, zhao_down = zn.mean < zf.mean;
    c.summary_points.push_back(fmt::format(
        "Fig. 11b: near the moving obstacle α_A averages {:.3f} (proposed) vs {:.3f} (zhao); elsewhere {:.3f} vs {:.3f}. "
        "The paper: the neurodynamics-based ratio raises attraction next to obstacles, the distance-based one lowers "
        "it — {}.",
        pn.mean, zn.mean, pf.mean, zf.mean,
        prop_up && zhao_down ? "**agrees**"
        : prop_up            ? "**partly agrees**: the proposed ratio rises near obstacles, but the distance-based one does "
                               "not fall there"
        : pn.mean > zn.mean  ? "**partly agrees**: near obstacles the proposed ratio is above the distance-based one, but it "
                               "is not higher there than elsewhere"
                             : "**differs**"));
  }
}

// ---- example runs -----------------------------------------------------------

void examples(Context& c) {
  auto& d = c.doc;
  d.heading(2, "One example run per method (moving-001)");
  d.paragraph("Every method on the first moving-obstacle case, drawn like the paper's Figs. 4–6 (trails coloured by "
              "mode: Align yellow, Escape red, Follow blue; the moving obstacle orange; state at the last step). "
              "`shoal-plot DIR/runs/moving-001/<method>` draws the same run with snapshots and an HTML replay.");
  for (const auto& m : kMethods) {
    const auto sel = select_rows(c.rows, "moving", m, "");
    const RunRow* row = nullptr;
    for (const auto* r : sel) row = r->case_seed == 1 ? r : row;
    if (row == nullptr) continue;
    const auto run = observer::read_run_dir(c.dir / row->run_dir);
    observer::SvgOptions o;
    o.title = fmt::format("moving-001, {}: {}", m,
                          row->success ? fmt::format("success, escape {:.1f} s", *row->escape_time_s)
                                       : "failed (" + std::to_string(row->collisions) + " contacts, " +
                                             std::to_string(row->lost_members) + " lost" +
                                             (row->escape_time_s ? "" : ", never escaped") + ")");
    const std::string name = "example_" + m;
    d.figure(FigureFiles::rel(name), c.figures.write(name, observer::trajectory_svg(run, o)),
             fmt::format("{} on moving-001 ({}).", method_title(m), row->run_dir));
  }
}

}  // namespace

void write_paper_report(const fs::path& study_dir, const PaperPlan& plan, const std::vector<RunRow>& rows) {
  Context c{study_dir, plan, rows, FigureFiles(study_dir), {}, {}};
  table_one(c);
  figure_seven(c);
  sweep_table(c, "Table II: passive decay rate A", "A", "table2", plan.a_points, paper::kTableII, paper::kTableIISdTime,
              paper::kTableIISdEnergy);
  sweep_table(c, "Table III: lateral weight μ", "μ", "table3", plan.mu_points, paper::kTableIII, paper::kTableIIISdTime,
              paper::kTableIIISdEnergy);
  figure_ten(c);
  figure_eleven(c);
  examples(c);

  ReportDocument front;
  front.heading(1, "shoal: the paper's studies, recomputed");
  front.paragraph(fmt::format(
      "Li & Yang, \"Intelligent collective escape of swarm robots based on a novel fish-inspired self-adaptive "
      "approach with neurodynamic models\": Table I, Fig. 7, Tables II–III, Figs. 10 and 11b recomputed by `shoal-study paper "
      "--cases {}` from {} runs of the in-process lock-step simulator (deterministic: the same inputs give the same "
      "numbers). Cases are seeds 1–{} of the seeded generator for each family (13 robots, 70 × 70 m arena, R_s = 8 m, "
      "threat near a corner, obstacles across the way out). The numeric defaults were chosen on other seeds "
      "(1001–1030). The follower rules for cut-off robots were designed looking at failed runs among these cases "
      "too, so these seeds are not untouched for them; docs/studies.md gives their rates on fresh seeds (3001–3200). "
      "Every case is in `cases/`, every run in `runs/`, one row per run in `runs.csv`, "
      "every table also as CSV in `tables/`.",
      plan.cases, rows.size(), plan.cases));
  front.bullets({
      fmt::format("**Success** = the swarm escaped (every robot at least the scenario's danger radius (`safe_distance`), {} m, from "
                  "every threat, and staying so to the end), with no contact of any kind (robot-robot, robot-obstacle, "
                  "arena wall) and no member outside the largest sensing-connected group at the end. Success rate = "
                  "successful runs / runs.",
                  kCaseDangerRadius),
      "**Escape time** = the start of the final escaped period; **energy** = Σ over robots of ∫ P dt from 0 to the "
      "escape time (or to the end when never escaped), P = 0.29 + 7.4 v W (motion power, Mei et al.).",
      "Unless a column says otherwise, escape time and energy are **mean ± sample sd over the successful runs** of a "
      "group, with the number of runs n. The tables also give every-run numbers where failures would hide something.",
      "The paper's kJ cannot be matched: 116 kJ for 13 robots over 43 s is about 207 W per robot, while this motion "
      "model gives at most 0.29 + 7.4 · 1.4 ≈ 10.6 W. Energies are compared as ratios between methods.",
      "The paper's cases are not published; ours come from our generator, so absolute escape times depend on its "
      "geometry (distances, obstacle sizes and speeds), not only on the methods.",
  });
  front.heading(2, "Where we agree with the paper and where we differ");
  front.paragraph("Generated from the numbers below; \"agrees\" for a success rate means the paper's value lies inside "
                  "our 95 % Wilson interval, for a ratio that it is on the same side of 1, for a sweep that the "
                  "relative sd of the row means is below 5 % as in the paper.");
  front.bullets(c.summary_points);
  front.heading(3, "What limits the comparison");
  front.bullets({
      "The paper's 30 cases, its success criterion and its energy model are not published. Our success criterion "
      "(escape, no contact of any kind, nobody lost) may be stricter than the paper's; the tables give the causes "
      "separately so other criteria can be applied to `runs.csv`.",
      "The baselines are implemented from their own papers and code where public (Berlinger: fberlinger/bluesim "
      "`fountain.py` and blueswarm `exp_LJpot.py`; Novák: abstract and summaries only, no equations; Zhao: only what "
      "Li & Yang say of it); unknown constants are chosen as documented in docs/baselines.md, not tuned "
      "here. A baseline's failures are reported with their causes, not explained away.",
      "The algorithm's open parameters (β, U, C_A, C_R, d_s, Δt, ...) are our choices (docs/algorithm.md, parameters); the paper's "
      "numbers come from its own, unknown choices. Tables II–III vary only A or μ around ours.",
      "Each run is deterministic: the spread in the tables is over cases, not over repetitions.",
  });

  ReportDocument tail;
  tail.heading(2, "Reproduce");
  tail.code_block(fmt::format(
      "shoal-study paper --out DIR --cases {0}          # everything (resumes: finished runs are reused)\n"
      "shoal-study run --family moving --cases {0} --methods all --out DIR2   # one family, any methods\n"
      "shoal-sim --scenario DIR/cases/moving-007.yaml --method zhao --out RUN  # one case alone\n"
      "shoal-sim --scenario DIR/cases/moving-007.yaml --params DIR/runs/moving-007/proposed+binn.A=5/params.yaml "
      "--out RUN\n",
      plan.cases));
  tail.heading(2, "Parameters of these runs");
  tail.paragraph(fmt::format("Base parameters (digest `{}`); the sweeps override only the named key. Each run "
                             "directory holds the exact `params.yaml` it used. Simulation engine fingerprint `{}` "
                             "(SHA-256 of the agent, world, observer and runner libraries; a rebuilt engine reruns "
                             "every run).",
                             agent::params_sha256(plan.base), engine_fingerprint()));
  tail.code_block(agent::to_canonical_yaml(plan.base));

  ReportDocument all = front;
  all.append(c.doc);
  all.append(tail);
  write_file_atomic(study_dir / "report.md", all.markdown());
  write_file_atomic(study_dir / "report.html", all.html("shoal: the paper's studies, recomputed"));
  write_file_atomic(study_dir / "params.yaml", agent::to_canonical_yaml(plan.base));
}

}  // namespace shoal::study
