// shoal-observer: records a distributed run (the run directory of docs/runs.md,
// the same files shoal-sim writes). Passive: it only reads. With
// --print-summary it prints a recorded run's summary instead (what shoal-sim
// prints at its end; launch-local.sh ends with it).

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
  app.add_option("--out", out_dir, "run directory to write")->required();
  app.add_flag("--print-summary", summary_only,
               "record nothing: print the summary of the run directory --out (from its summary.json), "
               "the lines shoal-sim prints at its end, then exit");
  dds::add_common_options(app, common);
  if (const auto code = dds::parse_command_line(app, argc, argv)) return *code;
  if (summary_only) return print_summary(out_dir);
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
