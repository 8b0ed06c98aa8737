// shoal-observer: records a distributed run (the run directory of docs/runs.md,
// the same files shoal-sim writes). Passive: it only reads. With
// --print-summary it prints a recorded run's summary instead (what shoal-sim
// prints at its end; launch-local.sh ends with it). With --mcap it also writes
// run.mcap at the end, as shoal-plot --mcap does.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "observer_node.hpp"
#include "shoal/contract/topics.hpp"
#include "shoal/dds/common_options.hpp"
#include "shoal/dds/exit_codes.hpp"
#include "shoal/dds/process_main.hpp"
#include "shoal/dds/exit_without_teardown.hpp"
#include "shoal/dds/run_guarded.hpp"
#include "shoal/dds/stop_signal.hpp"
#include "shoal/observer/run_reader.hpp"
#include "shoal/observer/summary_text.hpp"

namespace shoal {
namespace {

// The summary lines of the run directory `dir` from its summary.json.
int print_summary(const std::string& dir) {
  const std::filesystem::path file = std::filesystem::path(dir) / "summary.json";
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "shoal-observer: %s: cannot be read\n", file.string().c_str());
    return dds::kExitUsage;
  }
  std::ostringstream text;
  text << in.rdbuf();
  try {
    std::fputs(observer::format_summary(observer::summary_from_json(text.str(), file.string()), dir).c_str(), stdout);
  } catch (const observer::RunReadError& e) {
    std::fprintf(stderr, "shoal-observer: %s\n", e.what());
    return dds::kExitUsage;
  }
  return dds::kExitOk;
}

int run(int argc, char** argv) {
  dds::StopSignal stop_signal;  // first: DDS threads inherit the blocked signals

  CLI::App app{"shoal-observer: records the ground truth of a distributed shoal run"};
  dds::CommonOptions common;
  std::string out_dir;
  bool summary_only = false;
  bool mcap = false;
  app.add_option("--out", out_dir, "run directory to write")->required();
  app.add_flag("--mcap", mcap,
               "also write run.mcap into the run directory at the end of the run (ROS 2 CDR and Foxglove "
               "channels, what shoal-plot --mcap writes; docs/ros2.md)");
  app.add_flag("--print-summary", summary_only,
               "record nothing: print the summary of the run directory --out (from its summary.json), "
               "the lines shoal-sim prints at its end, then exit");
  double world_grace_s = 0.0;
  app.add_option("--world-grace", world_grace_s,
                 "seconds to wait for a world that went unheard (a partition past the DDS lease) before "
                 "recording the run as cut short (world_lost); 0: at once. The world sends its history again "
                 "when it comes back; world_link.json says what was missed")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  dds::add_common_options(app, common);
  if (const auto code = dds::parse_command_line(app, argc, argv)) return *code;
  if (summary_only) return print_summary(out_dir);
  dds::init_logging("observer", common.log_level);

  return dds::run_guarded([&] {
    observer_app::ObserverNode node(out_dir, dds::participant_options(common, topics::kObserverParticipant), mcap,
                                    world_grace_s);
    const auto handler = stop_signal.on_stop([&node](int sig) {
      spdlog::warn("signal {}: writing what has arrived", sig);
      node.stop();
    });
    spdlog::info("observer on domain {}, writing {}", common.domain_id, out_dir);
    const int code = node.run();
    if (!common.secure_dir.empty()) {
      // The run's files are written. Deleting a secure participant while a
      // peer is mid-handshake (a refused or late participant) can deadlock
      // inside Fast DDS 2.9.1, as it did for agents: the observer hung after
      // writing summary.json in security_no_local_plugin. Nothing is left to
      // keep, so it ends without deleting it.
      spdlog::info("exit {} without deleting the participant (a secure run)", code);
      dds::exit_without_teardown(code);
    }
    return code;
  });
}

}  // namespace
}  // namespace shoal

int main(int argc, char** argv) { return shoal::run(argc, argv); }
