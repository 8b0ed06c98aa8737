// shoal-sim: the world and N controllers in one process, lock-step and
// deterministic. The batch engine for studies and the oracle the distributed
// runtime must match bit for bit.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "shoal/agent/param_overrides.hpp"
#include "shoal/agent/params_io.hpp"
#include "shoal/agent/world_agreement.hpp"
#include "shoal/cli/usage.hpp"
#include "shoal/observer/run_writer.hpp"
#include "shoal/observer/summary_text.hpp"
#include "shoal/world/scenario_loader.hpp"
#include "sim_runner.hpp"

namespace {

/// "N:" where the top-level key `key` starts in the YAML file, for a
/// "file:line: field: reason" message about it; "" when not found.
std::string top_level_line(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.rfind(key, 0) == 0 && line.find_first_not_of(' ', key.size()) != std::string::npos &&
        line[line.find_first_not_of(' ', key.size())] == ':') {
      return std::to_string(n) + ":";
    }
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shoal-sim: run a scenario with world and controllers in one process (lock-step)"};
  std::string scenario_file, params_file, method_name = "shoal", out_dir, log_level = "info";
  std::vector<std::string> sets;
  int debug_every = 0;
  bool brute_force = false, quiet = false, no_pictures = false;
  app.add_option("--scenario", scenario_file, "scenario YAML")->required()->check(CLI::ExistingFile);
  app.add_option("--params", params_file, "agent parameters YAML (default: built-in defaults)")->check(CLI::ExistingFile);
  app.add_option("--method", method_name, std::string("controller method: ") + std::string(shoal::agent::method_names()));
  app.add_option("--set", sets,
                 "override one parameter, KEY=VALUE with the keys of a params file (binn.A=5, max_speed=1.2, "
                 "rules.NAME=false); repeatable, applied after --params")
      ->allow_extra_args(false);
  app.add_option("--out", out_dir, "run directory to write")->required();
  app.add_option("--debug-every", debug_every, "record every robot's BINN landscape every K steps (0: never)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--brute-force-sensing", brute_force, "sense by scanning every robot (for benchmarks)");
  app.add_flag("--no-pictures", no_pictures, "skip trajectory.svg/.png and replay.html (shoal-plot draws them later)");
  app.add_flag("--quiet", quiet, "print nothing but errors");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  if (const auto code = shoal::cli::parse(app, argc, argv)) return *code;
  spdlog::set_level(spdlog::level::from_str(quiet ? "error" : log_level));

  const auto method = shoal::agent::method_from_string(method_name);
  if (!method) {
    std::fprintf(stderr, "shoal-sim: --method: '%s' is not one of %s\n", method_name.c_str(),
                 std::string(shoal::agent::method_names()).c_str());
    return 2;
  }
  shoal::world::Scenario scenario;
  shoal::agent::AgentParams params;
  try {
    scenario = shoal::world::load_scenario(scenario_file);
    const auto loaded = shoal::agent::load_method_params(*method, params_file);
    const auto overrides = shoal::agent::parse_overrides(sets);
    params = shoal::agent::apply_overrides(loaded, overrides);
    // --method paper has none of shoal's rules: a --set must not switch one on
    if (const auto why = shoal::agent::method_params_conflict(*method, params); !why.empty()) {
      std::string culprit = shoal::agent::overrides_label(overrides);
      for (const auto& o : overrides) {
        if (!shoal::agent::method_params_conflict(*method, shoal::agent::apply_overrides(loaded, {o})).empty()) {
          culprit = o.key + "=" + o.value;
        }
      }
      throw shoal::agent::ParamsError("--set " + culprit + ": --method " + method_name + ": " + why);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shoal-sim: %s\n", e.what());
    return 2;
  }
  // The controllers plan with their own R_s and V_max, the world senses and
  // clamps with the scenario's: a run with two values of one quantity is refused.
  if (const std::string why = shoal::agent::disagreement_with_world(params, scenario.sensing_range, scenario.max_speed);
      !why.empty()) {
    std::fprintf(stderr, "shoal-sim: the parameters (%s) and the scenario (%s) disagree: %s; make them equal\n",
                 params_file.empty() ? "built-in defaults" : params_file.c_str(), scenario_file.c_str(), why.c_str());
    return 2;
  }
  if (const std::string why = shoal::agent::arena_map_too_large(params, *method, scenario.arena.width, scenario.arena.height);
      !why.empty()) {
    std::fprintf(stderr, "%s:%s arena: %s\n", scenario_file.c_str(), top_level_line(scenario_file, "arena").c_str(),
                 why.c_str());
    return 2;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    shoal::tools::SimOptions opt;
    opt.method = *method;
    opt.debug_every = debug_every;
    opt.pictures = !no_pictures;
    opt.sensing = brute_force ? shoal::world::SensingIndex::BruteForce : shoal::world::SensingIndex::Grid;
    const auto result = shoal::tools::run_simulation(scenario, params, opt, out_dir);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet) {
      std::printf("%s", shoal::observer::format_summary(result.summary, out_dir).c_str());
      std::printf("  wall time        %.2f s (%.0f robot-steps/s)\n", wall,
                  static_cast<double>(result.summary.steps) * static_cast<double>(scenario.robots.size()) / wall);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shoal-sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
