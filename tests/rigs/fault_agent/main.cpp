// shoal-fault-agent: a faulty or hostile robot for the fault tests. It joins
// as shoal-agent-<id> and answers views with NaN, infinite, oversized,
// wrong-step or foreign-id commands (--faults), or as an --impostor that
// drives a robot whose id another agent already has.

#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "fault_node.hpp"
#include "shoal/agent/params_io.hpp"
#include "shoal/contract/topics.hpp"
#include "shoal/dds/common_options.hpp"
#include "shoal/dds/exit_codes.hpp"
#include "shoal/dds/process_main.hpp"
#include "shoal/dds/stop_signal.hpp"

namespace shoal {
namespace {

int run(int argc, char** argv) {
  dds::StopSignal stop_signal;  // first: DDS threads inherit the blocked signals

  CLI::App app{"shoal-fault-agent: a faulty or hostile agent for the fault tests, over DDS"};
  dds::CommonOptions common;
  fault_agent::FaultConfig config;
  std::string params_file;
  std::string fault_list;
  app.add_option("--id", config.id, "robot id to speak for")->required();
  app.add_option("--params", params_file, "algorithm parameters (YAML) of the honest controller")
      ->check(CLI::ExistingFile);
  app.add_option("--faults", fault_list, "comma-separated faults taken in turn: " + fault_agent::fault_names());
  app.add_option("--every", config.every, "inject a fault on every k-th step")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--from-step", config.from_step, "first step with a fault")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--other-robot", config.other_robot, "robot id named by other-robot-id (default: 1, or 2 for id 1)");
  app.add_flag("--forged-frames", config.forged_frames,
               "on every --forged-every-th step, beside its honest debug frame: one naming --other-robot and one "
               "with an oversized map");
  app.add_option("--forged-every", config.forged_every, "steps between two sets of --forged-frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  auto* impostor = app.add_flag("--impostor", config.impostor, "ignore the views: drive the robot at full speed");
  app.add_option("--start-timeout", config.start_timeout_s, "seconds to wait for the first view (exit 1)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  dds::add_common_options(app, common);
  impostor->excludes(app.get_option("--faults"));
  if (const auto code = dds::parse_command_line(app, argc, argv)) return *code;
  dds::init_logging("fault-agent-" + std::to_string(config.id), common.log_level);

  std::stringstream names(fault_list);
  for (std::string name; std::getline(names, name, ',');) {
    const auto f = fault_agent::fault_from_string(name);
    if (!f) {
      spdlog::error("--faults: unknown fault '{}' (one of {})", name, fault_agent::fault_names());
      return dds::kExitUsage;
    }
    config.faults.push_back(*f);
  }
  if (config.other_robot == 0) config.other_robot = config.id == 1 ? 2 : 1;
  try {
    config.params = agent::load_method_params(agent::Method::Shoal, params_file);
    agent::validate(config.params, params_file.empty() ? "defaults" : params_file);
  } catch (const std::exception& e) {  // ParamsError, or the loader letting another error through
    spdlog::error("{}", e.what());
    return dds::kExitUsage;
  }

  return dds::run_agent_node(
      stop_signal,
      [&] {
        return fault_agent::FaultNode(config, dds::participant_options(common, topics::agent_participant(config.id)));
      },
      fmt::format("fault agent {} on domain {}: {}", config.id, common.domain_id,
                  config.impostor ? "impostor" : (fault_list.empty() ? "honest" : fault_list)));
}

}  // namespace
}  // namespace shoal

int main(int argc, char** argv) { return shoal::run(argc, argv); }
