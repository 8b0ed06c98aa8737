// shoal-agent: one robot as its own process. It reads only its own sensor
// topic, writes only its own cmd topic, and never sees the scenario.

#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "agent_node.hpp"
#include "shoal/agent/params_docs.hpp"
#include "shoal/agent/params_io.hpp"
#include "shoal/contract/topics.hpp"
#include "shoal/dds/common_options.hpp"
#include "shoal/dds/exit_codes.hpp"
#include "shoal/dds/exit_without_teardown.hpp"
#include "shoal/dds/process_main.hpp"
#include "shoal/dds/stop_signal.hpp"

namespace shoal {
namespace {

int run(int argc, char** argv) {
  dds::StopSignal stop_signal;  // first: DDS threads inherit the blocked signals

  CLI::App app{"shoal-agent: one robot of the swarm, over DDS"};
  dds::CommonOptions common;
  std::uint32_t id = 0;
  std::string params_file;
  std::string method_name = "shoal";
  bool debug = false;
  int debug_every = 10;
  std::string record_views;
  bool print_params = false;
  bool print_params_canonical = false;
  bool print_params_markdown = false;
  app.add_option("--id", id, "robot id (as in the scenario); required unless --print-params*");
  app.add_option("--params", params_file, "algorithm parameters (YAML); defaults when absent")
      ->check(CLI::ExistingFile);
  app.add_option("--method", method_name, std::string("controller: ") + std::string(agent::method_names()))
      ->capture_default_str();
  app.add_flag("--debug", debug, "publish the landscape on rt/shoal/agent_<id>/debug");
  app.add_option("--debug-every", debug_every, "steps between two debug frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--record-views", record_views, "write every received view to this CSV file");
  app.add_flag("--print-params", print_params,
               "print the effective parameters as commented YAML and exit (without --params: deploy/params/default.yaml)");
  app.add_flag("--print-params-canonical", print_params_canonical,
               "print the effective parameters in canonical form (the text params_sha256 digests) and exit");
  app.add_flag("--print-params-markdown", print_params_markdown,
               "print the parameter reference (docs/parameters.md) with the effective values and exit");
  double start_timeout_s = agent_app::AgentConfig{}.start_timeout_s;
  app.add_option("--start-timeout", start_timeout_s,
                 "seconds to wait for the first view before giving up (exit 1); 0: wait forever")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  double world_grace_s = agent_app::AgentConfig{}.world_grace_s;
  app.add_option("--world-grace", world_grace_s,
                 "seconds to wait for a world that went unheard (a cut link past the DDS lease) before giving "
                 "up (exit 1); 0: give up at once")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  dds::add_common_options(app, common);
  if (const auto code = dds::parse_command_line(app, argc, argv)) return *code;

  dds::init_logging("agent-" + std::to_string(id), common.log_level);
  agent_app::AgentConfig config;
  const auto method = agent::method_from_string(method_name);
  if (!method) {
    spdlog::error("--method {}: unknown method (one of {})", method_name, agent::method_names());
    return dds::kExitUsage;
  }
  try {
    config.params = agent::load_method_params(*method, params_file);
  } catch (const agent::ParamsError& e) {
    spdlog::error("{}", e.what());
    return dds::kExitUsage;
  } catch (const std::exception& e) {  // the loader let something else through: still bad input
    spdlog::error("{}: {}", params_file, e.what());
    return dds::kExitUsage;
  }
  if (print_params) {
    std::cout << agent::to_commented_yaml(config.params);
    return dds::kExitOk;
  }
  if (print_params_canonical) {
    std::cout << agent::to_canonical_yaml(config.params);
    return dds::kExitOk;
  }
  if (print_params_markdown) {
    std::cout << agent::params_markdown(config.params);
    return dds::kExitOk;
  }
  if (app.count("--id") == 0) {
    std::cerr << "--id is required (unless --print-params, --print-params-canonical or --print-params-markdown)\n" << dds::usage_text(app, "--id");
    return dds::kExitUsage;
  }
  config.id = id;
  config.method = *method;
  config.debug = debug;
  config.debug_every = debug_every;
  config.start_timeout_s = start_timeout_s;
  config.world_grace_s = world_grace_s;
  if (!record_views.empty()) config.record_views = record_views;

  const int code = dds::run_agent_node(
      stop_signal,
      [&] {
        return agent_app::AgentNode(std::move(config),
                                    dds::participant_options(common, topics::agent_participant(id)));
      },
      fmt::format("agent {} ({}) on domain {}", id, method_name, common.domain_id));
  if (agent_app::AgentNode::participants_left_behind()) {
    // Fast DDS's factory would delete the participants left behind (replaced
    // by a rejoin, or a secure one that never got a view) at exit, which can
    // deadlock (AgentNode::retire): end without static destructors.
    spdlog::info("exit {} without deleting the participant(s) left behind (a rejoin, or no view in a secure run)", code);
    dds::exit_without_teardown(code);
  }
  return code;
}

}  // namespace
}  // namespace shoal

int main(int argc, char** argv) { return shoal::run(argc, argv); }
