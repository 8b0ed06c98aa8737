#include "sim_runner.hpp"

#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "shoal/agent/params_io.hpp"
#include "shoal/observer/run_writer.hpp"

namespace shoal::tools {

SimResult run_simulation(const world::Scenario& scenario, const agent::AgentParams& params, const SimOptions& opt,
                         const std::filesystem::path& out_dir) {
  world::World w(scenario, opt.sensing);
  RunInfo info = w.run_info();
  info.method = std::string(agent::to_string(opt.method));
  info.params_sha256 = agent::params_sha256(params);
  observer::RunWriter out(out_dir, info);
  {
    std::ofstream p(out_dir / "params.yaml", std::ios::binary | std::ios::trunc);
    p << agent::to_canonical_yaml(params);
    if (!p) throw std::runtime_error((out_dir / "params.yaml").string() + ": cannot be written");
  }

  std::vector<std::unique_ptr<agent::Controller>> controllers;
  for (std::size_t i = 0; i < w.robot_count(); ++i) {
    controllers.push_back(agent::make_controller(opt.method, params));
    if (!controllers.back()) throw std::runtime_error(fmt::format("method {} is not available", agent::to_string(opt.method)));
  }
  std::vector<std::optional<Command>> commands(w.robot_count());
  SensorView view;  // reused for every view of the run
  while (!w.finished()) {
    for (std::size_t i = 0; i < w.robot_count(); ++i) {
      w.sense_into(i, view);
      commands[i] = controllers[i]->step(view);
    }
    const WorldState state = w.advance(commands);
    if (opt.debug_every > 0 && state.step % opt.debug_every == 0) {
      for (std::size_t i = 0; i < w.robot_count(); ++i) {
        const auto snap = controllers[i]->debug();
        if (snap.width == 0) continue;
        out.add_landscape(w.robot_id(i), observer::LandscapeFrame{state.step, snap.width, snap.height, snap.origin_x,
                                                                 snap.origin_y, snap.cell_size, snap.activity});
      }
    }
    out.add(state);
  }
  return SimResult{out.finish(w.finish_reason(), true, opt.pictures)};
}

}  // namespace shoal::tools
