#pragma once
// The in-process lock-step loop, shared by shoal-sim and shoal-study.

#include <filesystem>
#include <string>

#include "shoal/agent/controller.hpp"
#include "shoal/observer/metrics.hpp"
#include "shoal/world/scenario.hpp"
#include "shoal/world/world.hpp"

namespace shoal::tools {

struct SimOptions {
  agent::Method method = agent::Method::Shoal;
  int debug_every = 0;  ///< record landscapes every K steps (0: never)
  world::SensingIndex sensing = world::SensingIndex::Grid;
  bool pictures = true;  ///< trajectory.svg/.png and replay.html (studies skip them)
};

struct SimResult {
  observer::Summary summary;
};

/// Runs the scenario to its end and writes the run directory `out_dir`
/// (scenario.yaml, params.yaml, trajectories.csv, events.csv, summary.json, ...).
SimResult run_simulation(const world::Scenario& scenario, const agent::AgentParams& params, const SimOptions& opt,
                         const std::filesystem::path& out_dir);

}  // namespace shoal::tools
