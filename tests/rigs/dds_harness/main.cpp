// shoal-dds-harness: the bare Fast DDS lock-step harness deploy/bench.sh compares shoal with.
//   shoal-dds-harness world --agents N --steps S [--view-bytes B] [--state-bytes B] ...
//   shoal-dds-harness agent --id I [--cmd-bytes B] ...
//   shoal-dds-harness observer ...
// deploy/bench.sh starts whole runs (world last, like deploy/launch-local.sh).

#include <pthread.h>

#include <atomic>
#include <cstdio>
#include <string>
#include <csignal>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "harness_agent.hpp"
#include "harness_observer.hpp"
#include "harness_world.hpp"
#include "shoal/cli/usage.hpp"

namespace {

/// SIGINT/SIGTERM set `stop`; blocked in every thread, taken by one watcher.
class StopOnSignal {
 public:
  StopOnSignal() {
    std::signal(SIGINT, SIG_DFL);  // background jobs start with SIGINT ignored
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    sigaddset(&set_, SIGUSR2);
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
    watcher_ = std::thread([this] {
      int sig = 0;
      while (sigwait(&set_, &sig) == 0 && sig != SIGUSR2) stop = true;
    });
  }
  ~StopOnSignal() {
    pthread_kill(watcher_.native_handle(), SIGUSR2);
    watcher_.join();
  }
  std::atomic<bool> stop{false};

 private:
  sigset_t set_;
  std::thread watcher_;
};

void add_participant_options(CLI::App& app, shoal_harness::ParticipantConfig& p) {
  app.add_option("--domain", p.domain_id, "DDS domain id")->check(CLI::Range(0, 232))->capture_default_str();
  app.add_option("--qos", p.qos_file, "Fast DDS XML profiles (shoal's deploy/qos/shoal.xml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--transport", p.transport, "default, udp, shm")
      ->check(CLI::IsMember({"default", "udp", "shm"}))
      ->capture_default_str();
  app.add_option("--participant-id", p.participant_id, "RTPS participant id (ports); -1: automatic")
      ->check(CLI::Range(-1, 10000))
      ->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  StopOnSignal signals;
  CLI::App app{"shoal-dds-harness: bare Fast DDS lock-step harness (no shoal code), for deploy/bench.sh"};
  app.require_subcommand(0, 1);  // none given: usage below, exit 2
  std::string log_level = "warn";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();

  shoal_harness::WorldConfig world;
  auto* w = app.add_subcommand("world", "the world: views out, answers in, one state per step");
  add_participant_options(*w, world.participant);
  w->add_option("--agents", world.agents, "number of agents")->required()->check(CLI::Range(1, 10000));
  w->add_option("--first-id", world.first_id, "id of the first agent")->capture_default_str();
  w->add_option("--steps", world.steps, "lock-step rounds")->check(CLI::PositiveNumber)->capture_default_str();
  w->add_option("--view-bytes", world.view_bytes, "serialized bytes of one view")->capture_default_str();
  w->add_option("--state-bytes", world.state_bytes, "serialized bytes of one state sample (0: no observer topic)")
      ->capture_default_str();
  w->add_option("--start-timeout", world.start_timeout_s, "seconds to wait for every agent")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  w->add_option("--step-timeout", world.step_timeout_s, "seconds without an answer that fail the run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  w->add_option("--resend-after", world.resend_after_s, "resend unanswered views every 2 x the last resend-free step, within [this, 0.5] s (0: never; shoal: 0.02)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  w->add_option("--out", world.out_json, "write the report (JSON) here instead of stdout");

  shoal_harness::AgentConfig agent;
  auto* a = app.add_subcommand("agent", "one agent: answers every view of its own sensor topic");
  add_participant_options(*a, agent.participant);
  a->add_option("--id", agent.id, "agent id")->required();
  a->add_option("--cmd-bytes", agent.cmd_bytes, "serialized bytes of one command")->capture_default_str();

  shoal_harness::ParticipantConfig observer;
  auto* o = app.add_subcommand("observer", "reads the world's state topic until the end marker");
  add_participant_options(*o, observer);

  shoal::cli::add_standard_flags(app);
  app.allow_extras();  // top level only (set after the subcommands): named in the error below
  constexpr const char* usage = "Usage: shoal-dds-harness [--log-level L] world|agent|observer [OPTIONS]\n";
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // a subcommand's error: that subcommand's usage ("Usage: shoal-dds-harness world [OPTIONS]")
    std::fprintf(stderr, "%s\n%s", e.what(), app.get_subcommands().empty() ? usage : shoal::cli::usage_text(app).c_str());
    return 2;
  }
  if (app.get_subcommands().empty() || !app.remaining().empty()) {
    std::string extra;
    for (const auto& r : app.remaining()) extra += " " + r;
    std::fprintf(stderr, "shoal-dds-harness: %s\n%s", extra.empty() ? "a subcommand is required" : ("unexpected arguments:" + extra).c_str(), usage);
    return 2;
  }
  auto logger = spdlog::stderr_color_mt("harness");
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  logger->set_level(spdlog::level::from_str(log_level));
  spdlog::set_default_logger(logger);
  try {
    if (*w) {
      world.participant.name = "harness-world";
      return shoal_harness::run_world(world, signals.stop);
    }
    if (*a) {
      agent.participant.name = "harness-agent-" + std::to_string(agent.id);
      return shoal_harness::run_agent(agent, signals.stop);
    }
    observer.name = "harness-observer";
    return shoal_harness::run_observer(observer, signals.stop);
  } catch (const shoal_harness::HarnessError& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
