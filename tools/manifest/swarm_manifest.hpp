#pragma once
// A swarm manifest: one YAML file describing a run across machines (which
// host runs which shoal processes, at which address, how they discover each
// other, with which security bundle). read_manifest() checks everything that
// can be checked from the file and the scenario alone; each problem reads
// "file:line: field: reason".

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shoal::manifest {

/// Participants one host may run in one domain: the default port mapping
/// gives a domain 250 ports, a participant the unicast pair 10 + 2 id and
/// 11 + 2 id, so ids 0..119 stay inside their domain's range.
inline constexpr int kMaxParticipantsPerHost = 120;
/// Highest domain id of the default port mapping (7400 + 250 id + 249 < 65536).
inline constexpr int kMaxDomainId = 232;

enum class Discovery { Multicast, Server, Peers };

struct Host {
  std::string name;
  std::string address;              ///< IPv4, dotted
  bool world = false;
  bool observer = false;
  std::vector<std::uint32_t> agents;  ///< in the order given
  std::filesystem::path security;     ///< empty: plain DDS; else absolute
  int line = 0;         ///< of the host's entry
  int agents_line = 0;  ///< of its agents field (the entry's when absent)
};

struct Manifest {
  std::filesystem::path file;
  int domain = 0;
  Discovery discovery = Discovery::Multicast;
  std::string server_host;  ///< Discovery::Server: the host running the discovery server
  int server_port = 11811;
  std::filesystem::path scenario;  ///< empty when not given; else absolute
  int scenario_line = 0;
  std::vector<Host> hosts;
  int hosts_line = 0;  ///< of the hosts key
};

/// One problem of a manifest.
struct Problem {
  int line = 0;
  std::string field;
  std::string reason;
};

/// A manifest that cannot be read at all (missing file, YAML syntax).
class ManifestError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReadResult {
  Manifest manifest;
  std::vector<Problem> problems;  ///< empty: the manifest is good
};

/// Parses and checks `text` (named `file`; relative paths in it are relative
/// to file's directory): fields, roles, addresses, agent ids given twice,
/// participants per host.
/// @throws ManifestError on YAML syntax errors, or (read_manifest) a file
///         that cannot be read
ReadResult parse_manifest(const std::string& text, const std::filesystem::path& file);
ReadResult read_manifest(const std::filesystem::path& file);

/// The agent ids against the scenario's robots: every robot on a host, no
/// host running an id the scenario does not have.
std::vector<Problem> check_against_scenario(const Manifest& manifest, const std::vector<std::uint32_t>& scenario_ids);

/// "file:line: field: reason".
std::string format_problem(const std::filesystem::path& file, const Problem& p);

/// The host named `name`, if any.
const Host* find_host(const Manifest& manifest, const std::string& name);

std::string to_string(Discovery d);

}  // namespace shoal::manifest
