#pragma once
// A DynamicType from type objects fetched through type lookup, built by Fast
// DDS's own TypeObjectFactory once every object is registered in it.

#include <fastrtps/types/DynamicTypePtr.h>

#include "type_discovery.hpp"

namespace shoal::rigs {

/// Registers `resolved`'s objects in the process-wide TypeObjectFactory and
/// builds the DynamicType of its root, named as the topic's type. Null when
/// Fast DDS cannot build it. Call from one thread.
eprosima::fastrtps::types::DynamicType_ptr build_dynamic_type(const ResolvedTopic& resolved);

}  // namespace shoal::rigs
