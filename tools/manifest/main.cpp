// shoal-manifest: checks a swarm manifest (which host runs what, at which
// address, how the hosts discover each other) and prints one host's share of
// it for deploy/hosts/launch-host.sh --manifest.

#include <algorithm>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "shoal/cli/usage.hpp"
#include "shoal/contract/input_text.hpp"
#include "shoal/world/scenario_loader.hpp"
#include "swarm_manifest.hpp"

namespace {

using namespace shoal::manifest;

/// Reads and checks the manifest (and its agent ids against the scenario,
/// `scenario_override` or the manifest's own); prints every problem.
/// @return the manifest, or nothing after printing why not
std::optional<Manifest> checked(const std::filesystem::path& file, const std::string& scenario_override) {
  ReadResult r;
  try {
    r = read_manifest(file);
  } catch (const ManifestError& e) {
    std::cerr << e.what() << "\n";
    return std::nullopt;
  }
  if (!scenario_override.empty()) r.manifest.scenario = std::filesystem::absolute(scenario_override);
  if (!r.manifest.scenario.empty() && !std::filesystem::is_regular_file(r.manifest.scenario)) {
    r.problems.push_back({r.manifest.scenario_line, "scenario", r.manifest.scenario.string() + " does not exist"});
  } else if (!r.manifest.scenario.empty()) {
    try {
      const auto scenario = shoal::world::load_scenario(r.manifest.scenario);
      std::vector<std::uint32_t> ids;
      for (const auto& robot : scenario.robots) ids.push_back(robot.id);
      const auto more = check_against_scenario(r.manifest, ids);
      r.problems.insert(r.problems.end(), more.begin(), more.end());
    } catch (const shoal::world::ScenarioError& e) {
      std::cerr << e.what() << "\n";
      return std::nullopt;
    }
  }
  for (const auto& p : r.problems) std::cerr << format_problem(file, p) << "\n";
  if (!r.problems.empty()) return std::nullopt;
  return r.manifest;
}

/// One host's share, as KEY=VALUE lines (launch-host.sh reads them).
void print_host(const Manifest& m, const Host& h) {
  std::vector<std::string> roles;
  if (m.discovery == Discovery::Server && m.server_host == h.name) roles.emplace_back("server");
  if (h.world) roles.emplace_back("world");
  if (h.observer) roles.emplace_back("observer");
  if (!h.agents.empty()) roles.emplace_back("agents");
  std::vector<std::string> addresses;
  for (const auto& other : m.hosts) addresses.push_back(other.address);
  const Host* server = find_host(m, m.server_host);
  std::size_t max_per_host = 1;
  for (const auto& other : m.hosts) {
    max_per_host = std::max(max_per_host, other.agents.size() + (other.world ? 1 : 0) + (other.observer ? 1 : 0));
  }
  fmt::print("name={}\naddress={}\nroles={}\nagents={}\ndomain={}\ndiscovery={}\n", h.name, h.address,
             fmt::join(roles, ","), fmt::join(h.agents, ","), m.domain, to_string(m.discovery));
  fmt::print("server_address={}\npeers={}\nmax_per_host={}\nsecurity={}\nscenario={}\n",
             server != nullptr ? fmt::format("{}:{}", server->address, m.server_port) : "", fmt::join(addresses, ","),
             max_per_host, h.security.string(), m.scenario.string());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shoal-manifest: check a swarm manifest, or print one host's share of it"};
  app.require_subcommand(1, 1);
  std::string file, scenario, host;
  auto* check = app.add_subcommand("check", "check the manifest; exit 0 when good, 2 with file:line: field: reason");
  check->add_option("manifest", file, "swarm manifest (YAML)")->required();
  check->add_option("--scenario", scenario, "check the agent ids against this scenario (default: the manifest's)")
      ->check(CLI::ExistingFile);
  auto* show = app.add_subcommand("host", "check the manifest, then print HOST's share as KEY=VALUE lines");
  show->add_option("manifest", file, "swarm manifest (YAML)")->required();
  show->add_option("name", host, "the host's name in the manifest")->required();
  show->add_option("--scenario", scenario, "check the agent ids against this scenario (default: the manifest's)")
      ->check(CLI::ExistingFile);
  if (const auto code = shoal::cli::parse(app, argc, argv)) return *code;

  const auto manifest = checked(file, scenario);
  if (!manifest) return shoal::cli::kExitUsage;
  if (*check) {
    std::size_t agents = 0;
    for (const auto& h : manifest->hosts) agents += h.agents.size();
    std::cout << fmt::format("{}: {} hosts, {} agents, domain {}, discovery {}: good\n", file, manifest->hosts.size(),
                             agents, manifest->domain, to_string(manifest->discovery));
    return 0;
  }
  const Host* h = find_host(*manifest, host);
  if (h == nullptr) {
    std::vector<std::string> names;
    for (const auto& other : manifest->hosts) names.push_back(other.name);
    std::cerr << fmt::format("{}:{}: hosts: no host named '{}' (hosts: {})\n", file, manifest->hosts_line,
                             shoal::cli::escaped(host), fmt::join(names, ", "));
    return shoal::cli::kExitUsage;
  }
  if (!h->security.empty() && !std::filesystem::is_directory(h->security)) {
    std::cerr << fmt::format("{}:{}: security: {} is not a directory on this host\n", file, h->line, h->security.string());
    return shoal::cli::kExitUsage;
  }
  print_host(*manifest, *h);
  return 0;
}
