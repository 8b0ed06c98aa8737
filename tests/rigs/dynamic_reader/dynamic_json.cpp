#include "dynamic_json.hpp"

#include <cstdint>
#include <map>
#include <string>

#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>
#include <fastrtps/types/TypesBase.h>

namespace shoal::rigs {
namespace {

namespace types = eprosima::fastrtps::types;
using Json = nlohmann::ordered_json;

std::string kind_name(types::TypeKind kind) {
  switch (kind) {
    case types::TK_BOOLEAN: return "boolean";
    case types::TK_BYTE: return "octet";
    case types::TK_INT16: return "int16";
    case types::TK_INT32: return "int32";
    case types::TK_INT64: return "int64";
    case types::TK_UINT16: return "uint16";
    case types::TK_UINT32: return "uint32";
    case types::TK_UINT64: return "uint64";
    case types::TK_FLOAT32: return "float32";
    case types::TK_FLOAT64: return "float64";
    case types::TK_CHAR8: return "char8";
    case types::TK_STRING8: return "string";
    case types::TK_ENUM: return "enum";
    case types::TK_STRUCTURE: return "struct";
    case types::TK_SEQUENCE: return "sequence";
    case types::TK_ARRAY: return "array";
    default: return "kind " + std::to_string(static_cast<int>(kind));
  }
}

/// Member `id` of `data` (a struct's member or a collection's element), of type `type`.
Json value_of(types::DynamicData& data, types::MemberId id, const types::DynamicType_ptr& type) {
  switch (type->get_kind()) {
    case types::TK_BOOLEAN: return data.get_bool_value(id);
    case types::TK_BYTE: return data.get_byte_value(id);
    case types::TK_INT16: return data.get_int16_value(id);
    case types::TK_INT32: return data.get_int32_value(id);
    case types::TK_INT64: return data.get_int64_value(id);
    case types::TK_UINT16: return data.get_uint16_value(id);
    case types::TK_UINT32: return data.get_uint32_value(id);
    case types::TK_UINT64: return data.get_uint64_value(id);
    case types::TK_FLOAT32: return data.get_float32_value(id);
    case types::TK_FLOAT64: return data.get_float64_value(id);
    case types::TK_CHAR8: return std::string(1, data.get_char8_value(id));
    case types::TK_STRING8: return data.get_string_value(id);
    case types::TK_ENUM: {
      std::string name;  // the enumerator's name
      if (data.get_enum_value(name, id) != types::ReturnCode_t::RETCODE_OK) return Json{{"unreadable_enum", id}};
      return name;
    }
    case types::TK_STRUCTURE:
    case types::TK_SEQUENCE:
    case types::TK_ARRAY: {
      types::DynamicData* inner = data.loan_value(id);
      if (inner == nullptr) return Json{{"unreadable_member", id}};
      Json j = to_json(*inner, type);
      data.return_loaned_value(inner);
      return j;
    }
    default: return Json{{"unsupported_kind", kind_name(type->get_kind())}};
  }
}

}  // namespace

Json to_json(types::DynamicData& data, const types::DynamicType_ptr& type) {
  if (type->get_kind() == types::TK_STRUCTURE) {
    Json j = Json::object();
    std::map<types::MemberId, types::DynamicTypeMember*> members;
    type->get_all_members(members);
    for (const auto& [id, member] : members) {
      j[member->get_name()] = value_of(data, id, member->get_descriptor()->get_type());
    }
    return j;
  }
  if (type->get_kind() == types::TK_SEQUENCE || type->get_kind() == types::TK_ARRAY) {
    const types::DynamicType_ptr element = type->get_descriptor()->get_element_type();
    Json j = Json::array();
    const std::uint32_t n = data.get_item_count();
    for (std::uint32_t i = 0; i < n; ++i) j.push_back(value_of(data, i, element));
    return j;
  }
  return Json{{"unsupported_kind", kind_name(type->get_kind())}};
}

Json describe(const types::DynamicType_ptr& type) {
  Json j = Json::array();
  std::map<types::MemberId, types::DynamicTypeMember*> members;
  type->get_all_members(members);
  for (const auto& [id, member] : members) {
    const auto t = member->get_descriptor()->get_type();
    std::string kind = kind_name(t->get_kind());
    if (t->get_kind() == types::TK_SEQUENCE) {
      kind.append("<").append(kind_name(t->get_descriptor()->get_element_type()->get_kind())).append(">");
    }
    j.push_back({{"name", member->get_name()}, {"kind", kind}});
  }
  return j;
}

}  // namespace shoal::rigs
