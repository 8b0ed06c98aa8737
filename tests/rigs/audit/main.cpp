// shoal-audit: joins a domain as a silent participant, collects every
// endpoint through built-in discovery and checks the isolation rules
// (audit_rules.hpp). Exit 0: the graph complies; 1: a rule is broken.

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "audit_rules.hpp"
#include "discovery_collector.hpp"
#include "shoal/dds/common_options.hpp"
#include "shoal/dds/dds_error.hpp"
#include "shoal/dds/exit_codes.hpp"
#include "shoal/dds/stop_signal.hpp"
#include "shoal/world/scenario_loader.hpp"

namespace shoal {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::uint32_t> parse_ids(const std::string& list) {
  std::vector<std::uint32_t> ids;
  std::stringstream s(list);
  std::string item;
  while (std::getline(s, item, ',')) {
    if (!item.empty()) ids.push_back(static_cast<std::uint32_t>(std::stoul(item)));
  }
  return ids;
}

nlohmann::ordered_json to_json(const std::vector<audit::DiscoveredParticipant>& graph,
                               const std::vector<std::string>& violations) {
  nlohmann::ordered_json j;
  j["schema"] = "shoal.endpoint_audit/1";
  j["ok"] = violations.empty();
  j["violations"] = violations;
  auto& parts = j["participants"] = nlohmann::ordered_json::array();
  for (const auto& p : graph) {
    nlohmann::ordered_json x;
    x["name"] = p.name;
    x["guid_prefix"] = p.guid_prefix;
    for (const auto& [guid, e] : p.readers) x["readers"].push_back(e.topic);
    for (const auto& [guid, e] : p.writers) x["writers"].push_back(e.topic);
    parts.push_back(std::move(x));
  }
  return j;
}

int run(int argc, char** argv) {
  dds::StopSignal stop_signal;
  CLI::App app{"shoal-audit: check on a live domain that every agent has only its own endpoints"};
  dds::CommonOptions common;
  std::string scenario_file;
  std::string agents_list;
  std::string debug_list;
  bool debug_all = false;
  audit::Expectation expected;
  double timeout_s = 30.0;
  double settle_s = 1.0;
  std::string json_file;
  app.add_option("--scenario", scenario_file, "expect one agent per robot of this scenario")
      ->check(CLI::ExistingFile);
  app.add_option("--agents", agents_list, "expect these agent ids (comma-separated)");
  app.add_option("--debug-agents", debug_list, "agent ids running with --debug (comma-separated)");
  app.add_flag("--debug-all", debug_all, "every expected agent runs with --debug");
  app.add_flag("--expect-world", expected.expect_world, "the world must be on the domain");
  app.add_flag("--expect-observer", expected.expect_observer, "the observer must be on the domain");
  app.add_flag("--allow-unknown", expected.allow_unknown, "tolerate participants with other names");
  app.add_option("--timeout", timeout_s, "seconds to wait for every expected endpoint")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--settle", settle_s, "then seconds without discovery news before judging")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--json", json_file, "write the graph and the verdict to this file");
  dds::add_common_options(app, common);
  try {
    app.parse(argc, argv);
    if (!agents_list.empty()) expected.agents = parse_ids(agents_list);
    for (auto id : parse_ids(debug_list)) expected.debug_agents.insert(id);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? dds::kExitOk : dds::kExitUsage;
  } catch (const std::exception&) {
    std::cerr << "shoal-audit: --agents/--debug-agents: expected comma-separated ids\n";
    return dds::kExitUsage;
  }
  dds::init_logging("audit", common.log_level);
  if (!scenario_file.empty()) {
    try {
      for (const auto& r : world::load_scenario(scenario_file).robots) expected.agents.push_back(r.id);
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      return dds::kExitUsage;
    }
  }
  if (debug_all) expected.debug_agents.insert(expected.agents.begin(), expected.agents.end());

  try {
    audit::DiscoveryCollector collector;
    auto options = dds::participant_options(common, audit::kAuditParticipantName);
    options.listener = &collector;
    dds::Participant participant(options);
    const auto handler = stop_signal.on_stop([&collector](int) { collector.interrupt(); });
    const auto settle = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(settle_s));
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
    // Judge once everything expected is there and discovery has been quiet
    // for `settle`, or at the deadline with whatever arrived.
    while (!stop_signal.requested() && Clock::now() < deadline) {
      if (audit::complete(collector.snapshot(), expected) && Clock::now() - collector.last_change() >= settle) break;
      collector.wait_for_change(std::min(deadline, std::max(Clock::now(), collector.last_change() + settle)));
    }
    const auto graph = collector.snapshot();
    if (!audit::complete(graph, expected)) spdlog::warn("not every expected endpoint was discovered");
    const auto violations = audit::check(graph, expected);
    for (const auto& p : graph) {
      spdlog::info("{} [{}]: {} reader(s), {} writer(s)", p.name, p.guid_prefix, p.readers.size(), p.writers.size());
    }
    for (const auto& v : violations) std::cout << "VIOLATION " << v << '\n';
    std::cout << (violations.empty() ? "audit ok: " : "audit FAILED: ") << graph.size() << " participants, "
              << violations.size() << " violation(s)\n";
    if (!json_file.empty()) std::ofstream(json_file) << to_json(graph, violations).dump(2) << '\n';
    if (stop_signal.requested()) return dds::kExitInterrupted;
    return violations.empty() ? dds::kExitOk : dds::kExitFailure;
  } catch (const dds::DdsError& e) {
    spdlog::error("{}", e.what());
    return dds::kExitUsage;
  }
}

}  // namespace
}  // namespace shoal

int main(int argc, char** argv) { return shoal::run(argc, argv); }
