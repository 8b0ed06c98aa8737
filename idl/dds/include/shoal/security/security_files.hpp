#pragma once
// The files one secure participant needs, as laid out by deploy/security/make-credentials.sh.
// Plain paths (no file:// prefix); no middleware types, so any process can use it.

#include <filesystem>
#include <optional>
#include <string>

namespace shoal::security {

struct SecurityFiles {
  std::filesystem::path identity_ca;           ///< certificate of the Identity CA
  std::filesystem::path identity_certificate;  ///< this participant's certificate (CA:false)
  std::filesystem::path private_key;           ///< its private key (unencrypted PEM)
  std::optional<std::filesystem::path> identity_crl;  ///< revocation list of the Identity CA
  std::filesystem::path permissions_ca;        ///< certificate of the Permissions CA
  std::filesystem::path governance;            ///< governance document, S/MIME-signed
  std::filesystem::path permissions;           ///< this participant's permissions, S/MIME-signed
};

/// Identity name of each participant in a credentials directory: "world", "observer", "agent_<id>".
inline std::string agent_identity(unsigned id) { return "agent_" + std::to_string(id); }
inline constexpr const char* kWorldIdentity = "world";
inline constexpr const char* kObserverIdentity = "observer";

/// The files of `identity` in credentials directory `dir` (make-credentials.sh layout):
///   dir/identity_ca.cert.pem, dir/identity_ca.crl.pem (used when present),
///   dir/permissions_ca.cert.pem, dir/governance.p7s,
///   dir/<identity>/cert.pem, key.pem, permissions.p7s.
/// Does not check that the files exist: diagnose_security_files() does.
SecurityFiles files_for_identity(const std::filesystem::path& dir, const std::string& identity);

}  // namespace shoal::security
