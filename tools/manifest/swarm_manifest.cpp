#include "swarm_manifest.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "shoal/contract/input_text.hpp"

namespace shoal::manifest {
namespace {

int line_of(const YAML::Node& node) { return std::max(0, node.Mark().line) + 1; }

/// Collects the problems of one manifest; every check goes on after a
/// problem, so one run names them all.
class Checker {
 public:
  explicit Checker(std::filesystem::path dir) : dir_(std::move(dir)) {}

  void problem(const YAML::Node& at, std::string field, std::string reason) {
    problems_.push_back({line_of(at), std::move(field), std::move(reason)});
  }
  void problem(int line, std::string field, std::string reason) {
    problems_.push_back({line, std::move(field), std::move(reason)});
  }

  /// Keys of `map` outside `known` are problems (a typo must not be ignored).
  void only_keys(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& known) {
    for (const auto& kv : map) {
      const auto key = kv.first.as<std::string>();
      if (!known.contains(key)) {
        std::string names;
        for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
        problem(kv.first, prefix + cli::key_text(key), "unknown field (known: " + names + ")");
      }
    }
  }

  std::optional<std::string> text(const YAML::Node& map, const std::string& key, const std::string& field) {
    const YAML::Node n = map[key];
    if (!n) return std::nullopt;
    if (!n.IsScalar()) {
      problem(n, field, "must be a single value");
      return std::nullopt;
    }
    return n.Scalar();
  }

  std::optional<long> integer(const YAML::Node& map, const std::string& key, const std::string& field, long lo,
                              long hi) {
    const auto t = text(map, key, field);
    if (!t) return std::nullopt;
    static const std::regex digits("[0-9]{1,9}");
    if (!std::regex_match(*t, digits) || std::stol(*t) < lo || std::stol(*t) > hi) {
      problem(map[key], field, fmt::format("must be an integer in [{}, {}], not '{}'", lo, hi, cli::escaped(*t)));
      return std::nullopt;
    }
    return std::stol(*t);
  }

  std::filesystem::path path(const std::string& value) const {
    const std::filesystem::path p(value);
    return (p.is_absolute() ? p : dir_ / p).lexically_normal();
  }

  /// "1-7", "1,3,5", "8-13,20", 5, or a list of such items.
  std::vector<std::uint32_t> agent_ids(const YAML::Node& n, const std::string& field) {
    std::vector<std::uint32_t> ids;
    std::vector<YAML::Node> items;
    if (n.IsSequence()) {
      for (const auto& item : n) items.push_back(item);
    } else if (n.IsScalar()) {
      items.push_back(n);
    } else {
      problem(n, field, "must be ids and ranges: 1-7, \"1,3,5\" or a list");
      return ids;
    }
    static const std::regex one("([0-9]{1,9})"), range("([0-9]{1,9})-([0-9]{1,9})");
    for (const auto& item : items) {
      if (!item.IsScalar()) {
        problem(item, field, "must be ids and ranges: 1-7, \"1,3,5\" or a list");
        continue;
      }
      std::stringstream parts(item.Scalar());
      std::string part;
      while (std::getline(parts, part, ',')) {
        part.erase(0, part.find_first_not_of(' '));
        part.erase(part.find_last_not_of(' ') + 1);
        std::smatch m;
        if (std::regex_match(part, m, one)) {
          ids.push_back(static_cast<std::uint32_t>(std::stoul(m[1])));
        } else if (std::regex_match(part, m, range) && std::stoul(m[1]) <= std::stoul(m[2]) &&
                   std::stoul(m[2]) - std::stoul(m[1]) < 100000) {
          for (auto id = std::stoul(m[1]); id <= std::stoul(m[2]); ++id) ids.push_back(static_cast<std::uint32_t>(id));
        } else {
          problem(item, field, fmt::format("'{}' is neither an id nor a range a-b with a <= b", cli::escaped(part)));
        }
      }
    }
    return ids;
  }

  std::vector<Problem> take() { return std::move(problems_); }

 private:
  std::filesystem::path dir_;
  std::vector<Problem> problems_;
};

bool ipv4(const std::string& s) {
  static const std::regex quad("([0-9]{1,3})\\.([0-9]{1,3})\\.([0-9]{1,3})\\.([0-9]{1,3})");
  std::smatch m;
  if (!std::regex_match(s, m, quad)) return false;
  for (int i = 1; i <= 4; ++i) {
    if (std::stoi(m[i]) > 255) return false;
  }
  return true;
}

void read_host(Checker& c, const YAML::Node& node, std::size_t index, Host& h) {
  const std::string at = fmt::format("hosts[{}]", index);
  h.line = line_of(node);
  h.agents_line = h.line;
  if (!node.IsMap()) {
    c.problem(node, at, "must be a mapping with name, address, roles");
    return;
  }
  c.only_keys(node, at + ".", {"name", "address", "roles", "agents", "security"});
  if (const auto name = c.text(node, "name", at + ".name")) {
    static const std::regex host_name("[A-Za-z0-9][A-Za-z0-9_.-]*");
    if (std::regex_match(*name, host_name)) {
      h.name = *name;
    } else {
      c.problem(node["name"], at + ".name", fmt::format("'{}' is not a host name ([A-Za-z0-9_.-])", cli::escaped(*name)));
    }
  } else if (!node["name"]) {
    c.problem(node, at + ".name", "missing");
  }
  if (const auto address = c.text(node, "address", at + ".address")) {
    if (ipv4(*address)) {
      h.address = *address;
    } else {
      c.problem(node["address"], at + ".address", fmt::format("'{}' is not an IPv4 address", cli::escaped(*address)));
    }
  } else if (!node["address"]) {
    c.problem(node, at + ".address", "missing");
  }
  bool agents_role = false;
  const YAML::Node roles = node["roles"];
  if (!roles) {
    c.problem(node, at + ".roles", "missing (a list of world, observer, agents)");
  } else if (!roles.IsSequence() || roles.size() == 0) {
    c.problem(roles, at + ".roles", "must be a non-empty list of world, observer, agents");
  } else {
    for (const auto& r : roles) {
      const std::string role = r.IsScalar() ? r.Scalar() : "";
      if (role == "world") {
        h.world = true;
      } else if (role == "observer") {
        h.observer = true;
      } else if (role == "agents") {
        agents_role = true;
      } else {
        c.problem(r, at + ".roles", fmt::format("unknown role '{}' (world, observer, agents)", cli::escaped(role)));
      }
    }
  }
  if (const YAML::Node agents = node["agents"]) {
    h.agents_line = line_of(agents);
    h.agents = c.agent_ids(agents, at + ".agents");
    if (!agents_role) c.problem(agents, at + ".agents", "given, but agents is not one of the host's roles");
    if (agents_role && h.agents.empty()) c.problem(agents, at + ".agents", "selects no agent");
  } else if (agents_role) {
    c.problem(node, at + ".agents", "missing: the agents role needs the ids this host runs (e.g. 1-7)");
  }
  if (const auto security = c.text(node, "security", at + ".security")) h.security = c.path(*security);
}

}  // namespace

std::string to_string(Discovery d) {
  switch (d) {
    case Discovery::Multicast: return "multicast";
    case Discovery::Server: return "server";
    case Discovery::Peers: return "peers";
  }
  return "?";
}

std::string format_problem(const std::filesystem::path& file, const Problem& p) {
  return fmt::format("{}:{}: {}: {}", file.string(), p.line, p.field, p.reason);
}

const Host* find_host(const Manifest& manifest, const std::string& name) {
  for (const auto& h : manifest.hosts) {
    if (h.name == name) return &h;
  }
  return nullptr;
}

ReadResult parse_manifest(const std::string& text, const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ManifestError(
        fmt::format("{}:{}: (syntax): {}", file.string(), std::max(0, e.mark.line) + 1, cli::escaped(e.msg)));
  }
  ReadResult out;
  Manifest& m = out.manifest;
  m.file = file;
  Checker c(std::filesystem::absolute(file).parent_path());
  if (!root.IsMap()) {
    c.problem(root, "(root)", "must be a mapping with domain, discovery, hosts");
    out.problems = c.take();
    return out;
  }
  c.only_keys(root, "", {"domain", "scenario", "discovery", "hosts"});
  if (!root["domain"]) c.problem(root, "domain", "missing (the DDS domain id every host uses)");
  if (const auto d = c.integer(root, "domain", "domain", 0, kMaxDomainId)) m.domain = static_cast<int>(*d);
  if (const auto s = c.text(root, "scenario", "scenario")) {
    m.scenario = c.path(*s);
    m.scenario_line = line_of(root["scenario"]);
  }

  const YAML::Node discovery = root["discovery"];
  int server_line = 0;
  if (discovery && !discovery.IsMap()) {
    c.problem(discovery, "discovery", "must be a mapping with mode (multicast, server, peers)");
  } else if (discovery) {
    c.only_keys(discovery, "discovery.", {"mode", "server", "port"});
    if (const auto mode = c.text(discovery, "mode", "discovery.mode")) {
      if (*mode == "multicast") {
        m.discovery = Discovery::Multicast;
      } else if (*mode == "server") {
        m.discovery = Discovery::Server;
      } else if (*mode == "peers") {
        m.discovery = Discovery::Peers;
      } else {
        c.problem(discovery["mode"], "discovery.mode", fmt::format("'{}' is not multicast, server or peers", cli::escaped(*mode)));
      }
    }
    if (const auto server = c.text(discovery, "server", "discovery.server")) {
      m.server_host = *server;
      server_line = line_of(discovery["server"]);
    }
    if (const auto port = c.integer(discovery, "port", "discovery.port", 1, 65535)) m.server_port = static_cast<int>(*port);
    if (m.discovery == Discovery::Server && m.server_host.empty() && !discovery["server"]) {
      c.problem(discovery, "discovery.server", "missing: server mode needs the host that runs the discovery server");
    }
    if (m.discovery != Discovery::Server && discovery["server"]) {
      c.problem(discovery["server"], "discovery.server", "given, but discovery.mode is not server");
    }
  }

  const YAML::Node hosts = root["hosts"];
  if (!hosts) {
    c.problem(root, "hosts", "missing (a list of hosts)");
  } else if (!hosts.IsSequence() || hosts.size() == 0) {
    c.problem(hosts, "hosts", "must be a non-empty list of hosts");
  } else {
    for (const auto& kv : root) {
      if (kv.first.as<std::string>() == "hosts") m.hosts_line = line_of(kv.first);
    }
    for (std::size_t i = 0; i < hosts.size(); ++i) {
      Host h;
      read_host(c, hosts[i], i, h);
      m.hosts.push_back(std::move(h));
    }
  }

  // Across hosts: names and addresses once, one world, at most one observer,
  // every agent id on one host only, the port budget, security on all or none.
  std::map<std::string, std::size_t> name_at, address_at;
  std::map<std::uint32_t, std::size_t> agent_at;
  int worlds = 0, observers = 0;
  std::size_t secured = 0;
  for (std::size_t i = 0; i < m.hosts.size(); ++i) {
    const Host& h = m.hosts[i];
    const std::string at = fmt::format("hosts[{}]", i);
    if (!h.name.empty() && !name_at.emplace(h.name, i).second) {
      c.problem(h.line, at + ".name", fmt::format("host {} is also hosts[{}]", h.name, name_at[h.name]));
    }
    if (!h.address.empty() && !address_at.emplace(h.address, i).second) {
      c.problem(h.line, at + ".address", fmt::format("{} is also the address of hosts[{}]", h.address, address_at[h.address]));
    }
    worlds += h.world ? 1 : 0;
    observers += h.observer ? 1 : 0;
    if (!h.security.empty()) ++secured;
    std::set<std::uint32_t> twice;
    for (const auto id : h.agents) {
      const auto [it, fresh] = agent_at.emplace(id, i);
      if (!fresh && !twice.contains(id)) {
        twice.insert(id);
        c.problem(h.agents_line, at + ".agents",
                  it->second == i ? fmt::format("agent {} is given twice", id)
                                  : fmt::format("agent {} is also on hosts[{}] ({})", id, it->second,
                                                m.hosts[it->second].name));
      }
    }
    const int participants = static_cast<int>(h.agents.size()) + (h.world ? 1 : 0) + (h.observer ? 1 : 0);
    if (participants > kMaxParticipantsPerHost) {
      c.problem(h.agents_line, at + ".agents",
                fmt::format("{} participants on one host (world, observer, agents) need ports beyond the domain's "
                            "250 (Fast DDS's default port mapping fits {} per host and domain): split them over hosts",
                            participants, kMaxParticipantsPerHost));
    }
  }
  if (!m.hosts.empty()) {
    if (worlds != 1) c.problem(m.hosts_line, "hosts", fmt::format("{} hosts have the world role, exactly one must", worlds));
    if (observers > 1) c.problem(m.hosts_line, "hosts", fmt::format("{} hosts have the observer role, at most one may", observers));
    if (secured != 0 && secured != m.hosts.size()) {
      c.problem(m.hosts_line, "hosts",
                fmt::format("security is given for {} of {} hosts: a secure participant never talks to a plain one",
                            secured, m.hosts.size()));
    }
  }
  if (m.discovery == Discovery::Server && !m.server_host.empty() && find_host(m, m.server_host) == nullptr) {
    std::string names;
    for (const auto& h : m.hosts) names += (names.empty() ? "" : ", ") + h.name;
    c.problem(server_line, "discovery.server", fmt::format("unknown host '{}' (hosts: {})", cli::escaped(m.server_host), names));
  }
  if (m.discovery == Discovery::Server && secured != 0) {
    c.problem(server_line, "discovery.server",
              "the discovery server has no DDS-Security identity, and secure participants refuse it: use multicast or peers");
  }
  out.problems = c.take();
  std::stable_sort(out.problems.begin(), out.problems.end(),
                   [](const Problem& a, const Problem& b) { return a.line < b.line; });
  return out;
}

ReadResult read_manifest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ManifestError(file.string() + ":0: (file): cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse_manifest(text.str(), file);
}

std::vector<Problem> check_against_scenario(const Manifest& manifest, const std::vector<std::uint32_t>& scenario_ids) {
  std::vector<Problem> problems;
  const std::set<std::uint32_t> robots(scenario_ids.begin(), scenario_ids.end());
  std::set<std::uint32_t> placed;
  for (std::size_t i = 0; i < manifest.hosts.size(); ++i) {
    const Host& h = manifest.hosts[i];
    std::vector<std::uint32_t> unknown;
    for (const auto id : h.agents) {
      placed.insert(id);
      if (!robots.contains(id) && std::find(unknown.begin(), unknown.end(), id) == unknown.end()) unknown.push_back(id);
    }
    if (!unknown.empty()) {
      problems.push_back({h.agents_line, fmt::format("hosts[{}].agents", i),
                          fmt::format("the scenario has no robot {}", fmt::join(unknown, ", "))});
    }
  }
  std::vector<std::uint32_t> missing;
  for (const auto id : robots) {
    if (!placed.contains(id)) missing.push_back(id);
  }
  if (!missing.empty()) {
    problems.push_back({manifest.hosts_line, "hosts",
                        fmt::format("robot(s) {} of the scenario run on no host", fmt::join(missing, ", "))});
  }
  return problems;
}

}  // namespace shoal::manifest
