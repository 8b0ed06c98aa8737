// shoal-study: the paper's comparison studies (docs/studies.md).
// Thin: parses the command line and hands over to the subcommands.

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fmt/format.h>

#include "calibrate_command.hpp"
#include "case_generator.hpp"
#include "generalize_command.hpp"
#include "paper_command.hpp"
#include "run_command.hpp"
#include "shoal/agent/controller.hpp"
#include "shoal/cli/usage.hpp"

namespace {

int write_cases(const std::string& family_name, int count, std::uint64_t first_seed, const std::string& out) {
  const auto family = shoal::study::family_from_string(family_name);
  if (!family) {
    fmt::print(stderr, "shoal-study: --family: '{}' is not one of {}\n", family_name, shoal::study::family_names());
    return 2;
  }
  std::filesystem::create_directories(out);
  for (int i = 0; i < count; ++i) {
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(i);
    const auto path = std::filesystem::path(out) / fmt::format("{}-{:03d}.yaml", family_name, seed);
    std::ofstream f(path);
    f << shoal::study::generate_case(*family, seed);
    if (!f) {
      std::fprintf(stderr, "shoal-study: %s: cannot be written\n", path.string().c_str());
      return 1;
    }
  }
  return 0;
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = std::min(s.find(',', start), s.size());
    if (comma > start) out.push_back(s.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  CLI::App app{"shoal-study: generate cases and run the paper's comparison studies"};
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));

  auto* cases = app.add_subcommand("cases", "write random scenario cases as YAML files");
  std::string family = "moving", cases_out;
  int count = 30;
  std::uint64_t first_seed = 1;
  cases->add_option("--family", family, std::string(shoal::study::family_names()));
  cases->add_option("--count", count, "number of cases")->check(CLI::Range(1, 100000));
  cases->add_option("--first-seed", first_seed, "seed of the first case");
  cases->add_option("--out", cases_out, "directory to write the cases into")->required();

  auto* run = app.add_subcommand("run", "run every case x method of a family into a study directory (resumable)");
  shoal::study::RunCommandOptions ro;
  ro.jobs = cores;
  std::string families = "moving", run_out;
  run->add_option("--family", families, fmt::format("{} (comma-separated for several)", shoal::study::family_names()));
  run->add_option("--cases", ro.cases, "the first K cases of each family (seeds first-seed .. first-seed+K-1)")
      ->check(CLI::Range(1, 100000));
  run->add_option("--first-seed", ro.first_seed, "seed of the first case");
  run->add_option("--methods", ro.methods, std::string("comma-separated methods, or all: ") + std::string(shoal::agent::method_names()));
  run->add_option("--out", run_out, "study directory")->required();
  run->add_option("--jobs", ro.jobs, "runs in parallel (default: hardware cores)")->check(CLI::Range(1, 1024));
  run->add_option("--params", ro.params_file, "agent parameters YAML (default: built-in defaults)")->check(CLI::ExistingFile);
  run->add_option("--set", ro.sets, "override one parameter, key=value (e.g. binn.A=5); repeatable")
      ->allow_extra_args(false);
  run->add_flag("--fresh", ro.fresh, "redo every run, even those already finished");

  auto* paper = app.add_subcommand("paper", "regenerate the paper's tables and figures and report.md/.html");
  shoal::study::PaperCommandOptions po;
  po.jobs = cores;
  std::string paper_out = po.out.string();
  paper->add_option("--out", paper_out, "study directory")->capture_default_str();
  paper->add_option("--cases", po.cases, "cases 1..K of each family (the paper: 30)")->check(CLI::Range(1, 100))
      ->capture_default_str();
  paper->add_option("--jobs", po.jobs, "runs in parallel (default: hardware cores)")->check(CLI::Range(1, 1024));
  paper->add_option("--params", po.params_file, "agent parameters YAML (default: built-in defaults)")
      ->check(CLI::ExistingFile);
  paper->add_flag("--fresh", po.fresh, "redo every run, even those already finished");

  auto* gen = app.add_subcommand("generalize", "every generalization family x method on the tuning or the evaluation seeds, "
                                                "and its report (resumable)");
  shoal::study::GeneralizeOptions go;
  go.jobs = cores;
  std::string gen_out;
  gen->add_option("--seeds", go.seeds, "tuning (case seeds 100001...) or evaluation (900001...: run once, after the last "
                                       "change)")->required()->check(CLI::IsMember({"tuning", "evaluation"}));
  gen->add_option("--cases", go.cases, "cases per family")->check(CLI::Range(1, 100000))->capture_default_str();
  gen->add_option("--first-case", go.first_case,
                  "start at this case of the seed set (e.g. 101: seeds first+100 ..), for seeds no earlier study ran")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  gen->add_option("--families", go.families, fmt::format("comma-separated, of: {} (default: the six generalization "
                                                         "families)", shoal::study::family_names()));
  gen->add_option("--methods", go.methods, "comma-separated methods (default: " + shoal::study::library_methods() + ")");
  gen->add_option("--out", gen_out, "study directory")->required();
  gen->add_option("--jobs", go.jobs, "runs in parallel (default: hardware cores)")->check(CLI::Range(1, 1024));
  gen->add_option("--params", go.params_file, "agent parameters YAML (default: built-in defaults)")->check(CLI::ExistingFile);
  gen->add_option("--set", go.sets, "override one parameter, key=value; repeatable")->allow_extra_args(false);
  gen->add_flag("--fresh", go.fresh, "redo every run, even those already finished");
  gen->add_flag("--dry-run", go.dry_run, "print the runs (case, method) and run nothing");
  shoal::study::CalibrateCommandOptions co;
  co.jobs = cores;
  auto* calibrate = shoal::study::add_calibrate_subcommand(app, co);

  if (const auto code = shoal::cli::parse(app, argc, argv)) return *code;
  spdlog::set_default_logger(spdlog::stderr_color_mt("shoal-study"));
  spdlog::set_level(spdlog::level::from_str(log_level));
  const bool tty = isatty(STDERR_FILENO) == 1;

  if (*cases) return write_cases(family, count, first_seed, cases_out);
  if (*calibrate) {
    co.tty = tty;
    for (int i = 0; i < argc; ++i) co.command_line += (i ? " " : "") + std::string(i ? argv[i] : "shoal-study");
    return shoal::study::calibrate_command(co);
  }
  if (*run) {
    ro.families = split_commas(families);
    ro.out = run_out;
    ro.tty = tty;
    return shoal::study::run_command(ro);
  }
  if (*gen) {
    go.out = gen_out;
    go.tty = tty;
    return shoal::study::generalize_command(go);
  }
  po.out = paper_out;
  po.tty = tty;
  return shoal::study::paper_command(po);
}
