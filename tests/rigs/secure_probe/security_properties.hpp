#pragma once
// The DDS runtime's security properties (shoal/dds/security.hpp) as the PropertyPolicy the
// probe's participant takes.

#include "shoal/security/security_files.hpp"

#include <fastdds/rtps/attributes/PropertyPolicy.h>

namespace shoal::probe {

/// Properties that turn on authentication and encryption for `files`, and the local
/// access-control plugin unless `access_control` is false (an attacker may leave it out).
eprosima::fastrtps::rtps::PropertyPolicy security_properties(const security::SecurityFiles& files,
                                                             bool access_control);

}  // namespace shoal::probe
