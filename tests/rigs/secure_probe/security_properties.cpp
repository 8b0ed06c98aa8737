#include "security_properties.hpp"

#include "shoal/dds/security.hpp"

namespace shoal::probe {

eprosima::fastrtps::rtps::PropertyPolicy security_properties(const security::SecurityFiles& files,
                                                             bool access_control) {
  eprosima::fastrtps::rtps::PropertyPolicy policy;
  for (auto& [name, value] : dds::plugin_properties(files, access_control)) {
    policy.properties().emplace_back(name, value);
  }
  return policy;
}

}  // namespace shoal::probe
