#include "run_command.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "run_executor.hpp"
#include "shoal/agent/params_io.hpp"
#include "study_io.hpp"

namespace shoal::study {

int run_command(const RunCommandOptions& opt) {
  std::vector<RunSpec> plan;
  try {
    const auto base_of = method_params_from(opt.params_file);
    const auto overrides = agent::parse_overrides(opt.sets);
    const auto methods = parse_methods(opt.methods);
    for (const auto m : methods) agent::apply_overrides(base_of(m), overrides);  // fail on a bad --set before generating anything
    for (const auto& family : opt.families) {
      add_runs(plan, generated_cases(family, opt.cases, opt.first_seed), methods, base_of, {overrides});
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "shoal-study run: {}\n", e.what());
    return 2;
  }
  if (opt.first_seed <= 1030 && opt.first_seed + static_cast<std::uint64_t>(opt.cases) > 1001) {
    spdlog::warn("case seeds {}..{} overlap 1001..1030, the seeds the defaults are tuned on",
                 opt.first_seed, opt.first_seed + static_cast<std::uint64_t>(opt.cases) - 1);
  }
  try {
    write_case_files(opt.out, plan);
    const auto report = execute_runs(opt.out, plan, {opt.jobs, opt.fresh, opt.tty});
    write_file_atomic(opt.out / "runs.csv", runs_csv(report.rows));
    for (const auto& e : report.errors) spdlog::error("{}", e);
    fmt::print(stderr, "shoal-study: {}; wrote {}\n", totals_text(plan.size(), report), (opt.out / "runs.csv").string());
    return report.errors.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "shoal-study run: {}\n", e.what());
    return 1;
  }
}

}  // namespace shoal::study
