#include "paper_command.hpp"

#include <chrono>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "paper_plan.hpp"
#include "paper_report.hpp"
#include "run_executor.hpp"
#include "shoal/agent/params_io.hpp"
#include "study_io.hpp"

namespace shoal::study {

int paper_command(const PaperCommandOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  PaperPlan plan;
  try {
    plan = make_paper_plan(method_params_from(opt.params_file), opt.cases);
  } catch (const std::exception& e) {
    fmt::print(stderr, "shoal-study paper: {}\n", e.what());
    return 2;
  }
  try {
    write_case_files(opt.out, plan.runs);
    const auto report = execute_runs(opt.out, plan.runs, {opt.jobs, opt.fresh, opt.tty});
    write_file_atomic(opt.out / "runs.csv", runs_csv(report.rows));
    for (const auto& e : report.errors) spdlog::error("{}", e);
    fmt::print(stderr, "shoal-study: {}; wrote {}\n", totals_text(plan.runs.size(), report), (opt.out / "runs.csv").string());
    if (!report.errors.empty()) {
      fmt::print(stderr, "shoal-study paper: no report while runs end in an error; run it again to retry only those\n");
      return 1;
    }
    const auto t1 = std::chrono::steady_clock::now();
    write_paper_report(opt.out, plan, report.rows);
    const auto t2 = std::chrono::steady_clock::now();
    const double report_s = std::chrono::duration<double>(t2 - t1).count();
    const double total_s = std::chrono::duration<double>(t2 - t0).count();
    fmt::print(stderr, "shoal-study paper: report {} ({:.1f} s); total {:.1f} s with {} job(s)\n",
               (opt.out / "report.html").string(), report_s, total_s, opt.jobs);
    // timings live outside the report, so that equal runs give identical reports
    std::ofstream log(opt.out / "timing.log", std::ios::app);
    log << fmt::format("paper --cases {} --jobs {}: {} runs, executed {}, reused {}; runs {:.1f} s, report {:.1f} s, "
                       "total {:.1f} s\n",
                       opt.cases, opt.jobs, plan.runs.size(), report.executed, report.reused, report.wall_s, report_s,
                       total_s);
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "shoal-study paper: {}\n", e.what());
    return 1;
  }
}

}  // namespace shoal::study
