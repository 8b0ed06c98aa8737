#pragma once
// DDS-Security from a credentials directory (deploy/security/make-credentials.sh
// layout): the participant's name selects its identity, and the directory's
// files become the dds.sec.* properties of Fast DDS 2.9.1 (docs/security.md).
// Security never degrades silently: a bad directory fails the process.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shoal/security/security_files.hpp"

namespace shoal::dds {

struct SecurityOptions {
  /// Empty: security off (plain DDS).
  std::filesystem::path directory;
  bool enabled() const { return !directory.empty(); }
};

using Property = std::pair<std::string, std::string>;

/// The identity of a participant in a credentials directory: shoal-world ->
/// world, shoal-observer -> observer, shoal-agent-<id> -> agent_<id>.
/// @throws DdsError for any other name
std::string security_identity(std::string_view participant_name);

/// The dds.sec.* properties of Fast DDS's builtin plugins (PKI-DH,
/// Access-Permissions, AES-GCM-GMAC) for `files`, as file:// URIs (absolute):
/// the CRL when `files.identity_crl` is set, and the local access-control
/// plugin unless `access_control` is false (the secure probe leaves it out to
/// play an attacker). Checks no file.
std::vector<Property> plugin_properties(const security::SecurityFiles& files, bool access_control = true);

/// The dds.sec.* properties for `participant_name` (plugin_properties of its
/// identity's files; the CRL only when the file exists); none when security
/// is off.
/// @throws DdsError when a file the identity needs is missing
std::vector<Property> security_properties(const SecurityOptions& options, std::string_view participant_name);

/// Why a secure participant could not be created, one likely cause per line
/// (checks the certificates, keys, signatures and grants offline).
std::string diagnose_security(const SecurityOptions& options, std::string_view participant_name,
                              std::uint32_t domain_id);

}  // namespace shoal::dds
