#include "generalize_command.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "case_generator.hpp"
#include "engine_fingerprint.hpp"
#include "generalize_report.hpp"
#include "layout_families.hpp"
#include "run_executor.hpp"
#include "seed_sets.hpp"
#include "shoal/agent/params_io.hpp"
#include "study_io.hpp"

namespace shoal::study {
namespace {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == ',') {
      if (!item.empty()) {
        bool seen = false;
        for (const auto& x : out) seen = seen || x == item;
        if (!seen) out.push_back(item);
      }
      item.clear();
    } else if (s[i] != ' ') {
      item += s[i];
    }
  }
  return out;
}

}  // namespace

std::string library_methods() {
  std::string out;
  for (const auto m : agent::all_methods()) {
    if (!out.empty()) out += ',';
    out += agent::to_string(m);
  }
  return out;
}

int generalize_command(const GeneralizeOptions& opt) {
  constexpr const char* kWho = "shoal-study generalize";
  std::vector<RunSpec> plan;
  GeneralizeHeader header;
  try {
    const auto set = seed_set_from_string(opt.seeds);
    if (!set) throw std::invalid_argument(fmt::format("--seeds: '{}' is not tuning or evaluation", opt.seeds));
    if (opt.cases < 1 || opt.cases > kMaxSeedSetCases) {
      throw std::invalid_argument(fmt::format("--cases: {} is not in [1, {}]", opt.cases, kMaxSeedSetCases));
    }
    header.seeds = *set;
    header.cases = opt.cases;
    if (opt.first_case < 1 || opt.first_case - 1 + opt.cases > kMaxSeedSetCases) {
      throw std::invalid_argument(fmt::format("--first-case: {} with {} cases goes past the set's {} cases",
                                              opt.first_case, opt.cases, kMaxSeedSetCases));
    }
    header.first_case = opt.first_case;
    if (opt.families.empty()) {
      for (const auto f : layout_families()) header.families.emplace_back(to_string(f));
    } else {
      header.families = split_list(opt.families);
      if (header.families.empty()) throw std::invalid_argument("--families: no family given");
    }
    for (const auto& f : header.families) {
      if (!family_from_string(f)) throw std::invalid_argument(fmt::format("family '{}' is not one of {}", f, family_names()));
    }
    const auto methods = parse_methods(opt.methods.empty() ? library_methods() : opt.methods);
    for (const auto m : methods) header.methods.emplace_back(agent::to_string(m));

    const auto base_of = method_params_from(opt.params_file);
    const agent::AgentParams base = base_of(agent::Method::Shoal);
    const auto overrides = agent::parse_overrides(opt.sets);
    const auto effective = agent::effective_overrides(base, overrides);
    const agent::AgentParams params = agent::apply_overrides(base, effective);
    header.params_source = opt.params_file.empty() ? "built-in defaults" : opt.params_file;
    // shoal's parameters (the paper's method runs with its own defaults, deploy/params/paper.yaml)
    header.params_sha256 = agent::params_sha256(params);
    header.overrides = agent::overrides_label(effective);
    header.engine = std::string(engine_fingerprint());
    for (const auto& f : header.families) {
      add_runs(plan, generated_cases(f, opt.cases, first_seed(*set) + static_cast<std::uint64_t>(opt.first_case) - 1), methods, base_of, {overrides});
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: {}\n", kWho, e.what());
    return 2;
  }
  const std::uint64_t first = first_seed(header.seeds) + static_cast<std::uint64_t>(header.first_case) - 1;
  fmt::print(stderr, "{}: {} seeds {}-{}: {} families x {} methods x {} cases = {} runs\n", kWho, to_string(header.seeds),
             first, first + static_cast<std::uint64_t>(opt.cases) - 1, header.families.size(), header.methods.size(),
             opt.cases, plan.size());
  if (opt.dry_run) {
    for (const auto& r : plan) fmt::print("{} {}\n", r.scenario.name, agent::to_string(r.method));
    return 0;
  }
  if (header.seeds == SeedSet::Evaluation) {
    spdlog::warn("evaluation seeds: run them once, after the last change to the method or its parameters");
  }
  try {
    write_case_files(opt.out, plan);
    const auto report = execute_runs(opt.out, plan, {opt.jobs, opt.fresh, opt.tty});
    const std::string stem = generalize_report_stem(header.seeds);
    const auto csv = opt.out / fmt::format("runs-{}.csv", to_string(header.seeds));
    write_file_atomic(csv, runs_csv(report.rows));
    for (const auto& e : report.errors) spdlog::error("{}", e);
    fmt::print(stderr, "shoal-study: {}; wrote {}\n", totals_text(plan.size(), report), csv.string());
    if (!report.errors.empty()) {
      fmt::print(stderr, "{}: no report while runs end in an error; run it again to retry only those\n", kWho);
      return 1;
    }
    for (const auto& r : report.rows) {
      if (!r.version.empty()) {
        header.version = r.version;
        break;
      }
    }
    write_generalize_report(opt.out, header, generalize_cells(opt.out, header, report.rows));
    fmt::print(stderr, "{}: report {}\n", kWho, (opt.out / (stem + ".md")).string());
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: {}\n", kWho, e.what());
    return 1;
  }
}

}  // namespace shoal::study
