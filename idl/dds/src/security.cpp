#include "shoal/dds/security.hpp"

#include "shoal/contract/topics.hpp"
#include "shoal/dds/dds_error.hpp"
#include "shoal/dds/participant_names.hpp"
#include "shoal/security/security_diagnosis.hpp"
#include "shoal/security/security_files.hpp"

namespace shoal::dds {
namespace {

std::string uri(const std::filesystem::path& p) { return "file://" + std::filesystem::absolute(p).string(); }

void require_file(const std::filesystem::path& p, std::string_view identity) {
  if (!std::filesystem::is_regular_file(p)) {
    throw DdsError("--secure: " + p.string() + " (needed by identity " + std::string(identity) + ") does not exist");
  }
}

}  // namespace

std::string security_identity(std::string_view name) {
  if (name == topics::kWorldParticipant) return security::kWorldIdentity;
  if (name == topics::kObserverParticipant) return security::kObserverIdentity;
  if (const auto id = agent_id_of_participant(name)) return security::agent_identity(*id);
  throw DdsError("--secure: participant " + std::string(name) + " has no identity in a shoal credentials directory");
}

std::vector<Property> plugin_properties(const security::SecurityFiles& files, bool access_control) {
  std::vector<Property> props{
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(files.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(files.identity_certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(files.private_key)},
  };
  if (files.identity_crl) props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", uri(*files.identity_crl));
  if (access_control) {
    props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(files.permissions_ca));
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(files.governance));
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(files.permissions));
  }
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  return props;
}

std::vector<Property> security_properties(const SecurityOptions& options, std::string_view participant_name) {
  if (!options.enabled()) return {};
  const std::string identity = security_identity(participant_name);
  const security::SecurityFiles f = security::files_for_identity(options.directory, identity);
  for (const auto& p : {f.identity_ca, f.identity_certificate, f.private_key, f.permissions_ca, f.governance,
                        f.permissions}) {
    require_file(p, identity);
  }
  security::SecurityFiles present = f;
  if (present.identity_crl && !std::filesystem::is_regular_file(*present.identity_crl)) present.identity_crl.reset();
  return plugin_properties(present);
}

std::string diagnose_security(const SecurityOptions& options, std::string_view participant_name,
                              std::uint32_t domain_id) {
  const auto files = security::files_for_identity(options.directory, security_identity(participant_name));
  return security::format_findings(security::diagnose_security_files(files, domain_id));
}

}  // namespace shoal::dds
