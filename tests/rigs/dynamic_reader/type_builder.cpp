#include "type_builder.hpp"

#include <algorithm>
#include <string>

#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/TypeObjectFactory.h>

namespace shoal::rigs {
namespace {

namespace types = eprosima::fastrtps::types;

/// The name a complete TypeObject gives its type (fastddsgen: the IDL name without modules).
std::string declared_name(const types::TypeObject& object) {
  const auto& c = object.complete();
  switch (c._d()) {
    case types::TK_STRUCTURE: return c.struct_type().header().detail().type_name();
    case types::TK_ENUM: return c.enumerated_type().header().detail().type_name();
    case types::TK_ALIAS: return c.alias_type().header().detail().type_name();
    default: return {};
  }
}

types::TypeIdentifier identifier(types::EquivalenceKind kind, const TypeHash& hash) {
  types::TypeIdentifier id;
  id._d(kind);
  std::copy(hash.begin(), hash.end(), id.equivalence_hash());
  return id;
}

}  // namespace

types::DynamicType_ptr build_dynamic_type(const ResolvedTopic& resolved) {
  auto* factory = types::TypeObjectFactory::get_instance();
  for (const auto& [hash, object] : resolved.objects) {
    const std::string name = declared_name(object);
    if (name.empty()) return types::DynamicType_ptr(nullptr);
    const types::TypeIdentifier complete = identifier(types::EK_COMPLETE, hash);
    factory->add_type_object(name, &complete, &object);
    // Fast DDS 2.9.1 names a sequence by its element's name and, doing so,
    // also makes the minimal sequence identifier from the element's minimal
    // identifier (TypeNamesGenerator::get_sequence_type_name); with none it
    // dereferences a null one. The minimal objects are never needed here (this
    // process announces no type information), so a stand-in with the complete
    // hash serves as the element's minimal identifier.
    const types::TypeIdentifier minimal = identifier(types::EK_MINIMAL, hash);
    factory->add_type_identifier(name, &minimal);
  }
  const auto root = resolved.objects.find(hash_of(resolved.root));
  if (root == resolved.objects.end()) return types::DynamicType_ptr(nullptr);
  const types::TypeIdentifier* stored = factory->get_type_identifier(declared_name(root->second), true);
  if (stored == nullptr) return types::DynamicType_ptr(nullptr);
  return factory->build_dynamic_type(resolved.type_name, stored, &root->second);
}

}  // namespace shoal::rigs
