#include "shoal/wire/type_objects.hpp"

#include <map>
#include <mutex>

#include <fastrtps/types/TypeObjectFactory.h>

#include <shoal_msgs/msg/commandPubSubTypes.h>
#include <shoal_msgs/msg/commandTypeObject.h>
#include <shoal_msgs/msg/commonTypeObject.h>
#include <shoal_msgs/msg/debug_framePubSubTypes.h>
#include <shoal_msgs/msg/debug_frameTypeObject.h>
#include <shoal_msgs/msg/runPubSubTypes.h>
#include <shoal_msgs/msg/runTypeObject.h>
#include <shoal_msgs/msg/sensor_viewPubSubTypes.h>
#include <shoal_msgs/msg/sensor_viewTypeObject.h>
#include <shoal_msgs/msg/world_statePubSubTypes.h>
#include <shoal_msgs/msg/world_stateTypeObject.h>

namespace shoal::wire_types {
namespace {

namespace types = eprosima::fastrtps::types;
namespace msg = ::shoal_msgs::msg;

using IdentifierOf = const types::TypeIdentifier* (*)(bool complete);
using ObjectOf = const types::TypeObject* (*)(bool complete);

struct TopicType {
  std::string dds_name;  ///< what the PubSubType registers, e.g. shoal_msgs::msg::dds_::SensorView_
  IdentifierOf identifier;
  ObjectOf object;
};

template <class PubSubType>
TopicType topic_type(IdentifierOf identifier, ObjectOf object) {
  return {PubSubType().getName(), identifier, object};
}

std::vector<TopicType> topic_types() {
  return {
      topic_type<msg::SensorViewPubSubType>(msg::GetSensorViewIdentifier, msg::GetSensorViewObject),
      topic_type<msg::CommandPubSubType>(msg::GetCommandIdentifier, msg::GetCommandObject),
      topic_type<msg::WorldStatePubSubType>(msg::GetWorldStateIdentifier, msg::GetWorldStateObject),
      topic_type<msg::RunInfoPubSubType>(msg::GetRunInfoIdentifier, msg::GetRunInfoObject),
      topic_type<msg::RunEndPubSubType>(msg::GetRunEndIdentifier, msg::GetRunEndObject),
      topic_type<msg::DebugFramePubSubType>(msg::GetDebugFrameIdentifier, msg::GetDebugFrameObject),
  };
}

/// Copies taken once, in register_once: Fast DDS 2.9.1's
/// TypeObjectFactory::get_type_information refills the entry it returns on
/// every call, so two threads creating endpoints at once could copy one while
/// the other rewrites it. An endpoint given its TypeInformation never asks.
std::map<std::string, types::TypeInformation>& informations() {
  static std::map<std::string, types::TypeInformation> by_name;
  return by_name;
}

void register_once() {
  // fastddsgen's functions register every struct and enum of one IDL file
  // under its short and its scoped IDL name; common first, as the others use it.
  registercommonTypes();
  registersensor_viewTypes();
  registercommandTypes();
  registerworld_stateTypes();
  registerrunTypes();
  registerdebug_frameTypes();
  // Discovery (EDP) looks the TypeInformation up by the name the topic's type
  // registered with, which -typeros2 made shoal_msgs::msg::dds_::<Name>_.
  auto* factory = types::TypeObjectFactory::get_instance();
  for (const auto& t : topic_types()) {
    for (const bool complete : {false, true}) {
      factory->add_type_object(t.dds_name, t.identifier(complete), t.object(complete));
    }
    if (const types::TypeInformation* info = factory->get_type_information(t.dds_name)) {
      informations().emplace(t.dds_name, *info);
    }
  }
}

}  // namespace

void register_type_objects() {
  static std::once_flag once;
  std::call_once(once, register_once);
}

const types::TypeInformation* type_information(const std::string& dds_type_name) {
  register_type_objects();
  const auto it = informations().find(dds_type_name);
  return it == informations().end() ? nullptr : &it->second;
}

std::vector<std::string> described_type_names() {
  std::vector<std::string> names;
  for (const auto& t : topic_types()) names.push_back(t.dds_name);
  return names;
}

}  // namespace shoal::wire_types
