#pragma once
// Why a secure participant could not be created. Fast DDS 2.9.1 says only "Cannot create participant
// due to initialization error"; this re-checks the participant's files with OpenSSL the way the
// builtin plugins use them and names the likely causes. Middleware-free: any process can call it.

#include "shoal/security/security_files.hpp"

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace shoal::security {

/// One likely cause of a refused secure participant, phrased for an operator.
struct Finding {
  std::string file;    ///< the file concerned (may be empty)
  std::string cause;   ///< what is wrong, e.g. "wrong subject order: ..."
  std::string remedy;  ///< what to do about it
};

/// Checks one participant's files: each exists and parses; the certificate chains to the Identity
/// CA, is within its validity at `now`, is not revoked by the CRL, is CA:false and matches the
/// private key; governance and permissions are S/MIME documents signed by the Permissions CA; the
/// permissions grant the certificate's subject name (and in RFC 2253 order), are within their
/// validity, and both documents allow `domain_id`; the Identity CA and Permissions CA differ
/// (CVE-2023-24010). Returns the problems found, empty when it found none.
std::vector<Finding> diagnose_security_files(
    const SecurityFiles& files, std::uint32_t domain_id,
    std::chrono::system_clock::time_point now = std::chrono::system_clock::now());

/// The findings as log lines: "likely cause: <cause> [<file>]; fix: <remedy>", one per line.
/// When there are none, says so and points at Fast DDS's own log.
std::string format_findings(const std::vector<Finding>& findings);

}  // namespace shoal::security
