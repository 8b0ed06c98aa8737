#pragma once
// The XTypes type objects of the wire types (fastddsgen -typeobject), so that
// every shoal endpoint announces its TypeInformation in discovery and a
// DynamicTypes tool with no compiled shoal types can fetch the types through
// the type lookup service and decode the samples. Discovery information only:
// the CDR payloads are what they were without type objects.

#include <string>
#include <vector>

#include <fastrtps/types/TypeObject.h>

namespace shoal::wire_types {

/// Registers the type objects in Fast DDS's process-wide TypeObjectFactory,
/// under fastddsgen's names and under the DDS type names the topics use
/// (shoal_msgs::msg::dds_::<Name>_), which is where discovery looks them up.
/// Call before the first participant exists (the Participant constructor
/// does): the factory is not safe to write while DDS threads read it.
/// Idempotent and thread-safe.
void register_type_objects();

/// The TypeInformation (type identifiers, dependencies) of a DDS type name
/// register_type_objects() covers, to give an endpoint explicitly; nullptr for
/// any other name. Registers first if that has not happened.
const eprosima::fastrtps::types::TypeInformation* type_information(const std::string& dds_type_name);

/// The DDS type names of the topic types register_type_objects() covers.
std::vector<std::string> described_type_names();

}  // namespace shoal::wire_types
