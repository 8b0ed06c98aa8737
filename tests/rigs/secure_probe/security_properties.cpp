#include "security_properties.hpp"

namespace shoal::probe {

namespace {
std::string uri(const std::filesystem::path& p) { return "file://" + std::filesystem::absolute(p).string(); }
}  // namespace

eprosima::fastrtps::rtps::PropertyPolicy security_properties(const security::SecurityFiles& files,
                                                             bool access_control) {
  eprosima::fastrtps::rtps::PropertyPolicy policy;
  auto& props = policy.properties();
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(files.identity_ca));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(files.identity_certificate));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(files.private_key));
  if (files.identity_crl) {
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", uri(*files.identity_crl));
  }
  if (access_control) {
    props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(files.permissions_ca));
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(files.governance));
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(files.permissions));
  }
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  return policy;
}

}  // namespace shoal::probe
