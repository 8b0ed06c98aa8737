#include "shoal/security/security_files.hpp"

namespace shoal::security {

SecurityFiles files_for_identity(const std::filesystem::path& dir, const std::string& identity) {
  SecurityFiles files;
  files.identity_ca = dir / "identity_ca.cert.pem";
  files.identity_certificate = dir / identity / "cert.pem";
  files.private_key = dir / identity / "key.pem";
  if (const auto crl = dir / "identity_ca.crl.pem"; std::filesystem::exists(crl)) {
    files.identity_crl = crl;
  }
  files.permissions_ca = dir / "permissions_ca.cert.pem";
  files.governance = dir / "governance.p7s";
  files.permissions = dir / identity / "permissions.p7s";
  return files;
}

}  // namespace shoal::security
