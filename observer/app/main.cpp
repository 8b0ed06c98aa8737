// shoal-observer: records a distributed run (the run directory of docs/runs.md,
// the same files shoal-sim writes). Passive: it only reads.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "observer_node.hpp"
#include "shoal/contract/topics.hpp"
#include "shoal/dds/common_options.hpp"
#include "shoal/dds/exit_codes.hpp"
#include "shoal/dds/process_main.hpp"
#include "shoal/dds/run_guarded.hpp"
#include "shoal/dds/stop_signal.hpp"

namespace shoal {
namespace {

int run(int argc, char** argv) {
  dds::StopSignal stop_signal;  // first: DDS threads inherit the blocked signals

  CLI::App app{"shoal-observer: records the ground truth of a distributed shoal run"};
  dds::CommonOptions common;
  std::string out_dir;
  app.add_option("--out", out_dir, "run directory to write")->required();
  dds::add_common_options(app, common);
  if (const auto code = dds::parse_command_line(app, argc, argv)) return *code;
  dds::init_logging("observer", common.log_level);

  return dds::run_guarded([&] {
    observer_app::ObserverNode node(out_dir, dds::participant_options(common, topics::kObserverParticipant));
    const auto handler = stop_signal.on_stop([&node](int sig) {
      spdlog::warn("signal {}: writing what has arrived", sig);
      node.stop();
    });
    spdlog::info("observer on domain {}, writing {}", common.domain_id, out_dir);
    return node.run();
  });
}

}  // namespace
}  // namespace shoal

int main(int argc, char** argv) { return shoal::run(argc, argv); }
