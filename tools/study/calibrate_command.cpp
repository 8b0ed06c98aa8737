#include "calibrate_command.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "calibration_log.hpp"
#include "calibration_report.hpp"
#include "calibration_search.hpp"
#include "engine_fingerprint.hpp"
#include "progress.hpp"
#include "run_executor.hpp"
#include "run_plan.hpp"
#include "shoal/agent/params_io.hpp"
#include "study_io.hpp"

namespace shoal::study {
namespace {

namespace fs = std::filesystem;

constexpr const char* kLog = "evaluations.jsonl";
constexpr const char* kLogCsv = "evaluations.csv";
constexpr const char* kSearch = "search.json";

// Bad input: reported with exit code 2 before anything runs.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Base {
  agent::Method method = agent::Method::Paper;
  agent::AgentParams params;
  std::string text;  // how the base was given, for the report
};

Base resolve_base(const CalibrateCommandOptions& opt) {
  Base b;
  const auto methods = parse_methods(opt.method);
  if (methods.size() != 1) throw InputError("--method: give exactly one method");
  b.method = methods.front();
  // each method starts from its own defaults: the paper's method from the paper as written
  b.params = agent::load_method_params(b.method, opt.base_params_file);
  const std::vector<std::string>& sets = opt.sets;
  b.params = agent::apply_overrides(b.params, agent::parse_overrides(sets));
  if (const auto why = agent::method_params_conflict(b.method, b.params); !why.empty()) throw InputError(why);
  if (!opt.base_params_file.empty()) b.text = "--base-params " + opt.base_params_file;
  for (const auto& s : sets) {
    if (!b.text.empty()) b.text += ' ';
    b.text += "--set ";
    b.text += s;
  }
  if (b.text.empty()) b.text = fmt::format("the built-in defaults of method {}", agent::to_string(b.method));
  return b;
}

bool ranges_overlap(std::uint64_t a, int na, std::uint64_t b, int nb) {
  return a < b + static_cast<std::uint64_t>(nb) && b < a + static_cast<std::uint64_t>(na);
}

// What makes two searches the same search (the budget is not part of it: a
// larger budget resumes and extends).
nlohmann::ordered_json search_identity(const CalibrateCommandOptions& opt, const Base& base,
                                       const std::vector<Dimension>& space) {
  nlohmann::ordered_json j;
  j["method"] = agent::to_string(base.method);
  j["base"] = base.text;
  j["base_params_sha256"] = agent::params_sha256(base.params);
  j["families"] = opt.families;
  j["tuning_first_seed"] = opt.tuning_first_seed;
  j["tuning_cases"] = opt.tuning_cases;
  j["algorithm"] = opt.algorithm;
  j["seed"] = opt.seed;
  j["initial_design"] = opt.algorithm == "sbplx" ? opt.initial_design : 0;
  auto dims = nlohmann::ordered_json::array();
  for (const auto& d : space) {
    dims.push_back({{"key", d.key}, {"lo", d.lo}, {"hi", d.hi},
                    {"scale", d.scale == Scale::Linear ? "linear" : d.scale == Scale::Log ? "log" : "integer"}});
  }
  j["space"] = dims;
  j["engine"] = engine_fingerprint();
  return j;
}

// Asks the objective: runs one setting on every tuning case, or answers from
// the log (a resumed search) or from an earlier evaluation of the same setting.
class TuningObjective {
 public:
  TuningObjective(const CalibrateCommandOptions& opt, const Base& base, const std::vector<Dimension>& space,
                  std::vector<StudyCase> cases, std::vector<Evaluation> prior)
      : opt_(opt), base_(base), space_(space), cases_(std::move(cases)), prior_(std::move(prior)),
        progress_(static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, opt.evaluations - static_cast<std::ptrdiff_t>(prior_.size()))), opt.tty),
        quiet_(std::fopen("/dev/null", "w"), &std::fclose) {}

  double operator()(const std::vector<double>& u) {
    const int index = static_cast<int>(done_.size());
    Evaluation e;
    e.index = index;
    e.box = u;
    e.setting = decode(space_, u);
    const auto overrides = setting_overrides(space_, e.setting);
    const agent::AgentParams params = agent::apply_overrides(base_.params, overrides);
    e.overrides = agent::overrides_label(overrides);
    e.params_sha256 = agent::params_sha256(params);
    if (static_cast<std::size_t>(index) < prior_.size()) {
      const Evaluation& p = prior_[static_cast<std::size_t>(index)];
      if (p.params_sha256 != e.params_sha256) {
        throw InputError(fmt::format("{}:{}: overrides: the log holds {}, the search now asks {}: another search made "
                                     "the log (use --fresh or another --out)",
                                     (opt_.out / kLog).string(), index + 1, p.overrides, e.overrides));
      }
      done_.push_back(p);
      ++resumed_;
      return p.objective;
    }
    for (const auto& earlier : done_) {
      if (earlier.params_sha256 == e.params_sha256) {
        e.repeat_of = earlier.repeat_of.value_or(earlier.index);
        e.score = earlier.score;
        e.cases = earlier.cases;
        break;
      }
    }
    if (!e.repeat_of) run_cases(params, e);
    e.objective = objective_value(e.score);
    append_log(e);
    done_.push_back(e);
    write_file_atomic(opt_.out / kLogCsv, evaluations_csv(space_, opt_.families, done_));
    report_progress(e);
    return e.objective;
  }

  const std::vector<Evaluation>& evaluations() const { return done_; }
  int resumed() const { return resumed_; }
  void close() { progress_.close(); }

 private:
  void run_cases(const agent::AgentParams& params, Evaluation& e) {
    const fs::path dir = fs::path("tuning") / e.params_sha256.substr(0, 16);
    std::vector<RunSpec> plan;
    for (const auto& c : cases_) plan.push_back({c, base_.method, e.overrides, params, e.params_sha256, dir / c.name});
    ExecOptions exec{opt_.jobs, false, false};
    exec.progress_out = quiet_ ? quiet_.get() : stderr;
    const auto report = execute_runs(opt_.out, plan, exec);
    if (!report.errors.empty()) throw std::runtime_error(report.errors.front());
    if (!opt_.keep_runs) {
      std::error_code ec;
      fs::remove_all(opt_.out / dir, ec);
    }
    e.score = score_runs(report.rows);
    e.cases = case_outcomes(report.rows);
    e.wall_s = report.wall_s;
  }

  void append_log(const Evaluation& e) {
    const fs::path path = opt_.out / kLog;
    std::ofstream f(path, std::ios::binary | std::ios::app);
    f << evaluation_json_line(space_, e) << '\n';
    f.flush();
    if (!f) throw std::runtime_error(path.string() + ": cannot be written");
  }

  void report_progress(const Evaluation& e) {
    const Evaluation* best = &done_.front();
    for (const auto& d : done_) best = ranks_above(d.score, best->score) ? &d : best;
    progress_.finished(fmt::format("evaluation {}", e.index),
                       fmt::format("{}/{} successes{}; best {}/{} (evaluation {})", e.score.successes, e.score.runs,
                                   e.repeat_of ? fmt::format(" (repeats {})", *e.repeat_of) : "", best->score.successes,
                                   best->score.runs, best->index));
  }

  const CalibrateCommandOptions& opt_;
  const Base& base_;
  const std::vector<Dimension>& space_;
  std::vector<StudyCase> cases_;
  std::vector<Evaluation> prior_;
  std::vector<Evaluation> done_;
  int resumed_ = 0;
  Progress progress_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> quiet_;
};

std::vector<int> rank_distinct(const std::vector<Evaluation>& evaluations) {
  std::vector<int> out;
  for (const auto& e : evaluations) {
    if (!e.repeat_of) out.push_back(e.index);
  }
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) {
    return ranks_above(evaluations[static_cast<std::size_t>(a)].score, evaluations[static_cast<std::size_t>(b)].score);
  });
  return out;
}

void check_options(const CalibrateCommandOptions& opt) {
  if (opt.families.empty()) throw InputError("--families: give at least one family");
  for (const auto& f : opt.families) generated_cases(f, 0);  // throws naming an unknown family
  if (!search_algorithm_from_string(opt.algorithm)) {
    throw InputError("--algorithm: '" + opt.algorithm + "' is not one of direct-l, crs2, sbplx");
  }
  if (ranges_overlap(opt.tuning_first_seed, opt.tuning_cases, opt.evaluation_first_seed, opt.evaluation_cases)) {
    throw InputError(fmt::format("--evaluation-first-seed: evaluation seeds {}..{} overlap the tuning seeds {}..{}; "
                                 "the best setting must be judged on seeds the search never saw",
                                 opt.evaluation_first_seed, opt.evaluation_first_seed + opt.evaluation_cases - 1,
                                 opt.tuning_first_seed, opt.tuning_first_seed + opt.tuning_cases - 1));
  }
  if (ranges_overlap(opt.tuning_first_seed, opt.tuning_cases, 1, 30)) {
    spdlog::warn("tuning seeds {}..{} overlap 1..30, the paper study's seeds", opt.tuning_first_seed,
                 opt.tuning_first_seed + opt.tuning_cases - 1);
  }
}

// search.json: a new search writes it; a resumed one must match it.
void check_or_write_search(const CalibrateCommandOptions& opt, const nlohmann::ordered_json& identity) {
  const fs::path path = opt.out / kSearch;
  if (const auto text = read_file_text(path)) {
    const auto stored = nlohmann::ordered_json::parse(*text, nullptr, false);
    if (stored.is_discarded()) throw InputError(path.string() + ":1: not JSON (use --fresh or another --out)");
    for (const auto& [key, value] : identity.items()) {
      if (!stored.contains(key) || stored.at(key) != value) {
        throw InputError(fmt::format("{}: {}: the directory holds a search with {}, this one has {} (use --fresh or "
                                     "another --out)",
                                     path.string(), key, stored.contains(key) ? stored.at(key).dump() : "none",
                                     value.dump()));
      }
    }
    return;
  }
  write_file_atomic(path, identity.dump(2) + "\n");
}

void clear_search(const fs::path& out) {
  for (const char* name : {kLog, kLogCsv, kSearch, "report.md", "report.json"}) fs::remove(out / name);
  fs::remove_all(out / "tuning");
  fs::remove_all(out / "evaluation");
}

}  // namespace

const std::vector<std::string>& paper_as_written_overrides() {
  static const std::vector<std::string> sets = [] {
    std::vector<std::string> out;
    for (const auto& r : agent::kRuleSwitches) out.push_back(std::string("rules.") + r.name + "=false");
    out.emplace_back("forces.robot_obstacle_distance=0");
    out.emplace_back("adaptive.average_over=0");
    return out;
  }();
  return sets;
}

CLI::App* add_calibrate_subcommand(CLI::App& app, CalibrateCommandOptions& opt) {
  auto* c = app.add_subcommand(
      "calibrate", "search the parameters the paper leaves open on tuning seeds, then judge the best once on unseen seeds");
  c->add_option("--out", opt.out, "calibration directory (resumable)")->required();
  c->add_option("--method", opt.method, "the method calibrated")->capture_default_str();
  c->add_option("--base-params", opt.base_params_file,
                "base parameters YAML; given, the built-in paper-as-written overrides are not applied")
      ->check(CLI::ExistingFile);
  c->add_option("--set", opt.sets,
                "base override key=value, repeatable; given, replaces the built-in paper-as-written overrides "
                "(applied to proposed only when neither --set nor --base-params is given)")
      ->allow_extra_args(false);
  c->add_option("--families", opt.families, "comma-separated case families")->delimiter(',')->capture_default_str();
  c->add_option("--tuning-cases", opt.tuning_cases, "tuning cases per family")->check(CLI::Range(1, 10000))
      ->capture_default_str();
  c->add_option("--tuning-first-seed", opt.tuning_first_seed, "seed of the first tuning case")->capture_default_str();
  c->add_option("--evaluation-cases", opt.evaluation_cases, "evaluation cases per family")->check(CLI::Range(1, 10000))
      ->capture_default_str();
  c->add_option("--evaluation-first-seed", opt.evaluation_first_seed, "seed of the first evaluation case")
      ->capture_default_str();
  c->add_option("--evaluations", opt.evaluations, "budget: objective evaluations of the search")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  c->add_option("--algorithm", opt.algorithm, "direct-l (NLopt GN_DIRECT_L), crs2 (GN_CRS2_LM) or sbplx "
                "(Latin hypercube, then LN_SBPLX)")->capture_default_str();
  c->add_option("--initial-design", opt.initial_design, "sbplx: Latin-hypercube points (0: 2 (n + 1))")
      ->check(CLI::Range(0, 100000))->capture_default_str();
  c->add_option("--seed", opt.seed, "seed of the Latin hypercube and of CRS2")->capture_default_str();
  c->add_option("--jobs", opt.jobs, "runs in parallel")->check(CLI::Range(1, 1024));
  c->add_flag("--fresh", opt.fresh, "start the search afresh (discard the log in --out)");
  c->add_flag("--keep-runs", opt.keep_runs, "keep the tuning runs' directories (large; the log keeps their results)");
  return c;
}

int calibrate_command(const CalibrateCommandOptions& opt) {
  const auto& space = calibration_space();
  Base base;
  SearchOptions search;
  std::vector<Evaluation> prior;
  try {
    check_options(opt);
    base = resolve_base(opt);
    search.algorithm = *search_algorithm_from_string(opt.algorithm);
    search.budget = opt.evaluations;
    search.initial_design = opt.initial_design;
    search.seed = opt.seed;
    search.start = encode(space, setting_of(space, base.params));
    if (opt.fresh) clear_search(opt.out);
    fs::create_directories(opt.out);
    check_or_write_search(opt, search_identity(opt, base, space));
    bool torn = false;
    prior = read_evaluation_log(space, opt.out / kLog, &torn);
    if (torn) {
      spdlog::warn("{}: dropped a torn last line (an interrupted evaluation); it is run again", (opt.out / kLog).string());
      std::string text;
      for (const auto& e : prior) text += evaluation_json_line(space, e) + "\n";
      write_file_atomic(opt.out / kLog, text);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "shoal-study calibrate: {}\n", e.what());
    return 2;
  }

  std::vector<StudyCase> tuning, evaluation;
  for (const auto& f : opt.families) {
    for (auto& c : generated_cases(f, opt.tuning_cases, opt.tuning_first_seed)) tuning.push_back(std::move(c));
    for (auto& c : generated_cases(f, opt.evaluation_cases, opt.evaluation_first_seed)) evaluation.push_back(std::move(c));
  }
  spdlog::info("calibrating {} ({}) with {} on {} tuning runs per setting, budget {} evaluations, {} in the log",
               agent::to_string(base.method), base.text, opt.algorithm, tuning.size(), opt.evaluations, prior.size());

  CalibrationSummary summary;
  try {
    TuningObjective objective(opt, base, space, tuning, prior);
    const auto outcome = run_search(space.size(), search, std::ref(objective));
    objective.close();
    summary.evaluations = objective.evaluations();
    summary.stop_reason = outcome.stop_reason;
    if (objective.resumed() > 0) spdlog::info("{} evaluations answered from the log", objective.resumed());
  } catch (const InputError& e) {
    fmt::print(stderr, "shoal-study calibrate: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "shoal-study calibrate: search: {}\n", e.what());
    return 1;
  }
  summary.ranked = rank_distinct(summary.evaluations);
  const Evaluation& best = summary.evaluations[static_cast<std::size_t>(summary.ranked.front())];
  const std::string base_sha = agent::params_sha256(base.params);
  for (const auto& e : summary.evaluations) {
    if (!e.repeat_of && e.params_sha256 == base_sha) summary.base_evaluation = e.index;
  }

  // the best setting and the base parameters, once, on seeds the search never saw
  const agent::AgentParams best_params = agent::apply_overrides(base.params, setting_overrides(space, best.setting));
  std::vector<RunSpec> plan;
  for (const auto& c : evaluation) {
    plan.push_back({c, base.method, best.overrides, best_params, best.params_sha256, fs::path("evaluation/best") / c.name});
  }
  for (const auto& c : evaluation) {
    plan.push_back({c, base.method, "", base.params, base_sha, fs::path("evaluation/base") / c.name});
  }
  std::vector<RunRow> best_rows, base_rows;
  try {
    const auto report = execute_runs(opt.out, plan, {opt.jobs, false, opt.tty});
    for (const auto& e : report.errors) spdlog::error("{}", e);
    if (!report.errors.empty()) throw std::runtime_error(fmt::format("{} evaluation runs ended in an error", report.errors.size()));
    write_file_atomic(opt.out / "evaluation" / "runs.csv", runs_csv(report.rows));
    for (const auto& r : report.rows) (r.run_dir.rfind("evaluation/best/", 0) == 0 ? best_rows : base_rows).push_back(r);
  } catch (const std::exception& e) {
    fmt::print(stderr, "shoal-study calibrate: evaluation: {}\n", e.what());
    return 1;
  }

  summary.command_line = opt.command_line;
  summary.method = std::string(agent::to_string(base.method));
  summary.base = base.text;
  summary.families = opt.families;
  summary.space = space;
  summary.algorithm = opt.algorithm;
  summary.budget = opt.evaluations;
  summary.seed = opt.seed;
  summary.tuning_first_seed = opt.tuning_first_seed;
  summary.tuning_cases = opt.tuning_cases;
  summary.evaluation_first_seed = opt.evaluation_first_seed;
  summary.evaluation_cases = opt.evaluation_cases;
  summary.base_setting = setting_of(space, base.params);
  summary.best_on_evaluation = rate_figures(best_rows, opt.families);
  summary.base_on_evaluation = rate_figures(base_rows, opt.families);
  summary.engine = std::string(engine_fingerprint());
  try {
    write_file_atomic(opt.out / "report.json", calibration_report_json(summary));
    write_file_atomic(opt.out / "report.md", calibration_report_markdown(summary));
  } catch (const std::exception& e) {
    fmt::print(stderr, "shoal-study calibrate: {}\n", e.what());
    return 1;
  }
  const auto& b = summary.best_on_evaluation.all;
  fmt::print(stderr,
             "shoal-study calibrate: best setting (evaluation {}): tuning {}/{}, unseen seeds {}/{} ({:.0f} %, Wilson 95 % "
             "{:.0f}-{:.0f} %); base {}/{}; wrote {}\n",
             best.index, best.score.successes, best.score.runs, b.successes, b.runs, 100.0 * b.success_rate,
             100.0 * b.success_ci.lo, 100.0 * b.success_ci.hi, summary.base_on_evaluation.all.successes,
             summary.base_on_evaluation.all.runs, (opt.out / "report.md").string());
  return 0;
}

}  // namespace shoal::study
