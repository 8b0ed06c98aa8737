// shoal-bench-sizes: the mean serialized (CDR) sizes of the samples one
// lock-step run of a scenario puts on the wire (views, commands, states), so
// that the bare harness sends samples of the same sizes. It runs the world
// and the controllers in one process, like shoal-sim, and sizes each sample
// with the generated type support.
//   shoal-bench-sizes --scenario FILE [--method M] [--params FILE]

#include <cstdio>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>
#include <shoal/wire/command.h>
#include <shoal/wire/sensor_view.h>
#include <shoal/wire/world_state.h>

#include "shoal/agent/controller.hpp"
#include "shoal/agent/params_io.hpp"
#include "shoal/cli/usage.hpp"
#include "shoal/world/scenario_loader.hpp"
#include "shoal/world/world.hpp"

namespace {

std::size_t view_size(const shoal::SensorView& v) {
  shoal::wire::SensorView w;
  w.robots().resize(v.robots.size());
  w.obstacles().resize(v.obstacles.size());
  w.threats().resize(v.threats.size());
  return shoal::wire::SensorView::getCdrSerializedSize(w);
}

std::size_t state_size(const shoal::WorldState& s) {
  shoal::wire::WorldState w;
  w.robots().resize(s.robots.size());
  w.moving_obstacles().resize(s.moving_obstacles.size());
  for (const auto& e : s.events) {
    shoal::wire::WorldEvent x;
    x.detail(e.detail);
    w.events().push_back(x);
  }
  return shoal::wire::WorldState::getCdrSerializedSize(w);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shoal-bench-sizes: mean serialized sizes of a lock-step run's samples (JSON on stdout)"};
  std::string scenario_file, params_file, method_name = "shoal";
  int max_steps = 0;
  app.add_option("--scenario", scenario_file, "scenario YAML")->required()->check(CLI::ExistingFile);
  app.add_option("--params", params_file, "agent parameters YAML")->check(CLI::ExistingFile);
  app.add_option("--method", method_name, "controller method")->capture_default_str();
  app.add_option("--max-steps", max_steps, "stop after this many steps (0: the whole run)")
      ->check(CLI::NonNegativeNumber);
  shoal::cli::add_standard_flags(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (app.exit(e) == 0) return 0;
    std::fprintf(stderr, "Usage: shoal-bench-sizes --scenario FILE [--method M] [--params FILE] [--max-steps K]\n");
    return 2;
  }
  const auto method = shoal::agent::method_from_string(method_name);
  if (!method) {
    std::fprintf(stderr, "shoal-bench-sizes: unknown method %s\n", method_name.c_str());
    return 2;
  }
  try {
    const shoal::world::Scenario scenario = shoal::world::load_scenario(scenario_file);
    const shoal::agent::AgentParams params = shoal::agent::load_method_params(*method, params_file);
    shoal::world::World w(scenario);
    std::vector<std::unique_ptr<shoal::agent::Controller>> controllers;
    for (std::size_t i = 0; i < w.robot_count(); ++i) controllers.push_back(shoal::agent::make_controller(*method, params));
    std::vector<std::optional<shoal::Command>> commands(w.robot_count());
    double views = 0, view_bytes = 0, states = 0, state_bytes = 0, command_bytes = 0;
    std::int64_t steps = 0;
    while (!w.finished() && (max_steps == 0 || steps < max_steps)) {
      for (std::size_t i = 0; i < w.robot_count(); ++i) {
        const shoal::SensorView v = w.sense(i);
        view_bytes += static_cast<double>(view_size(v));
        ++views;
        commands[i] = controllers[i]->step(v);
      }
      const shoal::WorldState s = w.advance(commands);
      state_bytes += static_cast<double>(state_size(s));
      ++states;
      ++steps;
    }
    shoal::wire::Command c;  // empty method and digest strings: what a step answer carries
    command_bytes = static_cast<double>(shoal::wire::Command::getCdrSerializedSize(c));
    std::printf("{\"scenario\": \"%s\", \"robots\": %zu, \"steps\": %lld, \"view_bytes\": %.0f, \"cmd_bytes\": %.0f, "
                "\"state_bytes\": %.0f}\n",
                scenario.name.c_str(), w.robot_count(), static_cast<long long>(steps), views > 0 ? view_bytes / views : 0.0,
                command_bytes, states > 0 ? state_bytes / states : 0.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shoal-bench-sizes: %s\n", e.what());
    return 2;
  }
  return 0;
}
