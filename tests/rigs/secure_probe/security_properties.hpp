#pragma once
// The Fast DDS 2.9 property names of the builtin security plugins (PKI-DH, Access-Permissions,
// AES-GCM-GMAC), filled from a participant's security files.

#include "shoal/security/security_files.hpp"

#include <fastdds/rtps/attributes/PropertyPolicy.h>

namespace shoal::probe {

/// Properties that turn on authentication and encryption for `files`, and the local
/// access-control plugin unless `access_control` is false (an attacker may leave it out).
eprosima::fastrtps::rtps::PropertyPolicy security_properties(const security::SecurityFiles& files,
                                                             bool access_control);

}  // namespace shoal::probe
