#pragma once
// A DynamicData sample as JSON, walked through its DynamicType alone: no
// compiled type is needed, only what type discovery delivered.

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicType.h>
#include <nlohmann/json.hpp>

namespace shoal::rigs {

/// Structs become objects (member names as keys), sequences and arrays
/// arrays, enums their enumerator's name, strings strings, numbers numbers.
/// Kinds shoal's wire types do not use (unions, maps, bitsets) become
/// {"unsupported_kind": K}, so the output says what it could not decode.
nlohmann::ordered_json to_json(eprosima::fastrtps::types::DynamicData& data,
                               const eprosima::fastrtps::types::DynamicType_ptr& type);

/// The members of a struct type, with their kinds: [{"name": ..., "kind": ...}].
nlohmann::ordered_json describe(const eprosima::fastrtps::types::DynamicType_ptr& type);

}  // namespace shoal::rigs
