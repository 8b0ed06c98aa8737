// shoal-world: the truth (physics, sensing, events) as its own process. Each
// agent gets only its own sensor view; the observer gets the ground truth.

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "agent_inbox.hpp"
#include "shoal/contract/topics.hpp"
#include "shoal/dds/common_options.hpp"
#include "shoal/dds/exit_codes.hpp"
#include "shoal/dds/process_main.hpp"
#include "shoal/dds/run_guarded.hpp"
#include "shoal/dds/stop_signal.hpp"
#include "shoal/security/security_files.hpp"
#include "shoal/world/scenario_loader.hpp"
#include "shoal/world/world.hpp"
#include "world_bus.hpp"
#include "world_loop.hpp"
#include "world_report.hpp"

namespace shoal {
namespace {

int run(int argc, char** argv) {
  dds::StopSignal stop_signal;  // first: DDS threads inherit the blocked signals

  CLI::App app{"shoal-world: the world of a distributed shoal run, over DDS"};
  dds::CommonOptions common;
  std::string scenario_file;
  std::string out_dir;
  bool lockstep = false;
  bool realtime = false;
  bool list_robots = false;
  double linger_s = 10.0;
  world_app::LoopOptions loop;
  app.add_option("--scenario", scenario_file, "scenario YAML")->required()->check(CLI::ExistingFile);
  auto* lock_flag = app.add_flag("--lockstep", lockstep, "wait for every agent's command each step (default)");
  auto* rt_flag = app.add_flag("--realtime", realtime, "tick on the wall clock, use each agent's latest command");
  lock_flag->excludes(rt_flag);
  app.add_option("--rate", loop.rate, "real time: simulated seconds per wall-clock second")
      ->check(CLI::PositiveNumber)
      ->needs(rt_flag)
      ->capture_default_str();
  app.add_option("--start-timeout", loop.start_timeout_s, "seconds to wait for every agent to announce itself")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--step-timeout", loop.step_timeout_s, "seconds of silence after which an agent is lost")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--linger", linger_s, "seconds to wait at the end for the observer's acknowledgements")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--out", out_dir, "run directory: the world writes world.json there");
  app.add_flag("--list-robots", list_robots, "print the scenario's robot ids, one per line, and exit");
  dds::add_common_options(app, common);
  if (const auto code = dds::parse_command_line(app, argc, argv)) return *code;
  loop.realtime = realtime;
  dds::init_logging("world", common.log_level);

  std::optional<world::World> world;
  try {
    world.emplace(world::load_scenario(scenario_file));
  } catch (const std::exception& e) {  // ScenarioError, or the World refusing the scenario
    spdlog::error("{}", e.what());
    return dds::kExitUsage;
  }
  std::vector<std::uint32_t> ids;
  for (std::size_t i = 0; i < world->robot_count(); ++i) ids.push_back(world->robot_id(i));
  if (list_robots) {
    for (auto id : ids) std::cout << id << '\n';
    return dds::kExitOk;
  }

  return dds::run_guarded([&] {
    // Secure runs whose bundle holds the agents' certificates (peers/): the
    // CRL is read again while running and every command's writer must carry
    // its robot's subject.
    std::optional<world_app::RevocationWatch> revocations;
    if (!common.secure_dir.empty()) {
      const std::filesystem::path dir = common.secure_dir;
      std::vector<std::optional<std::filesystem::path>> certs;
      for (auto id : ids) {
        // A bundle's peers/, or a whole credentials directory's agent_<id>/.
        const auto in_bundle = dir / "peers" / (security::agent_identity(id) + ".cert.pem");
        const auto in_full = dir / security::agent_identity(id) / "cert.pem";
        certs.push_back(std::filesystem::exists(in_bundle) ? std::optional(in_bundle)
                        : std::filesystem::exists(in_full) ? std::optional(in_full)
                                                           : std::nullopt);
      }
      if (std::ranges::any_of(certs, [](const auto& c) { return c.has_value(); })) {
        revocations.emplace(dir / "identity_ca.cert.pem", dir / "identity_ca.crl.pem", certs);
        loop.revocations = &*revocations;
        spdlog::info("revocation while running: watching {} for the agents' certificates",
                     (dir / "identity_ca.crl.pem").string());
      } else {
        spdlog::info("no agent certificates in {} (peers/ or agent_<id>/): the CRL is read only at start (by Fast DDS)",
                     dir.string());
      }
    }
    world_app::AgentInbox inbox(ids);
    const world_app::EnforcedLimits limits{world->scenario().sensing_range, world->scenario().max_speed};
    world_app::WorldBus bus(ids, limits, dds::participant_options(common, topics::kWorldParticipant), inbox,
                             revocations ? &*revocations : nullptr);
    // First signal: end the run (end markers, linger). Second: stop lingering.
    std::atomic<bool> abort_linger{false};
    const auto handler = stop_signal.on_stop([&inbox, &abort_linger](int sig) {
      if (inbox.interrupted()) {
        spdlog::warn("signal {} again: not waiting for acknowledgements", sig);
        abort_linger = true;
        return;
      }
      spdlog::warn("signal {}: ending the run", sig);
      inbox.interrupt();
    });
    spdlog::info("scenario {} with {} robots on domain {} ({})", world->scenario().name, ids.size(),
                 common.domain_id, realtime ? "real time" : "lock-step");
    const world_app::LoopResult result = world_app::run_world(*world, bus, inbox, loop);
    // After an interrupt the observer, if any, is stopping too: do not wait for a new one.
    const bool acknowledged =
        linger_s > 0 && bus.linger(std::chrono::duration<double>(linger_s), result.reason != "interrupted", abort_linger);
    if (!out_dir.empty()) {
      world_app::write_world_report(out_dir, result,
                                    {realtime ? "realtime" : "lockstep", loop.rate, common.domain_id, scenario_file,
                                     acknowledged});
    }
    if (!result.started) return result.reason == "interrupted" ? dds::kExitInterrupted : dds::kExitFailure;
    return result.reason == "interrupted" ? dds::kExitInterrupted : dds::kExitOk;
  });
}

}  // namespace
}  // namespace shoal

int main(int argc, char** argv) { return shoal::run(argc, argv); }
