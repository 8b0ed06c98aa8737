#pragma once
// The start every shoal DDS process's main shares: the command line parsed
// the same way (exit 0 after --help, kExitUsage after a bad one), and for an
// agent process (shoal-agent, the fault agent) the node run under the stop
// signal with set-up errors turned into exit codes.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "shoal/dds/exit_codes.hpp"
#include "shoal/dds/run_guarded.hpp"
#include "shoal/dds/stop_signal.hpp"

namespace shoal::dds {

/// @return the exit code when the program must stop now; nothing when it goes on
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  return std::nullopt;
}

/// Builds the node (`make_node()` returns it), routes every SIGINT/SIGTERM to
/// its stop(), logs `started` and returns what its run() returns; an
/// exception at set-up is an exit code as run_guarded() says.
template <class MakeNode>
int run_agent_node(StopSignal& stop_signal, MakeNode&& make_node, const std::string& started) {
  return run_guarded([&] {
    auto node = make_node();  // a prvalue: nodes are neither copied nor moved
    const auto handler = stop_signal.on_stop([&node](int sig) {
      spdlog::warn("signal {}: stopping", sig);
      node.stop();
    });
    spdlog::info("{}", started);
    return node.run();
  });
}

}  // namespace shoal::dds
