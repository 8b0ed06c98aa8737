// The XTypes type objects shoal registers (shoal/wire/type_objects.hpp)
// describe exactly what goes on the wire: a DynamicType built from them alone
// reads a sample the generated type support serialized, field by field, and
// writes back the same bytes. And every topic type has the TypeInformation
// its endpoints announce, under the DDS type name discovery looks up.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/TypeObjectFactory.h>
#include <gtest/gtest.h>
#include <shoal/wire/commandPubSubTypes.h>
#include <shoal/wire/debug_framePubSubTypes.h>
#include <shoal/wire/runPubSubTypes.h>
#include <shoal/wire/sensor_viewPubSubTypes.h>
#include <shoal/wire/world_statePubSubTypes.h>

#include "shoal/wire/type_objects.hpp"

namespace shoal {
namespace {

namespace types = eprosima::fastrtps::types;
using eprosima::fastrtps::rtps::SerializedPayload_t;

template <class PubSubType, class Wire>
std::vector<std::uint8_t> compiled_bytes(Wire& sample) {
  PubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

/// The DynamicType of a DDS type name, from the registered complete type object only.
types::DynamicType_ptr dynamic_type(const std::string& dds_name) {
  wire_types::register_type_objects();
  auto* factory = types::TypeObjectFactory::get_instance();
  const types::TypeIdentifier* id = factory->get_type_identifier(dds_name, true);
  const types::TypeObject* object = factory->get_type_object(dds_name, true);
  if (id == nullptr || object == nullptr) return types::DynamicType_ptr(nullptr);
  return factory->build_dynamic_type(dds_name, id, object);
}

/// Deserializes `bytes` with the DynamicType and serializes the result again.
struct DynamicRoundTrip {
  types::DynamicType_ptr type;
  types::DynamicData* data = nullptr;
  std::vector<std::uint8_t> bytes_again;

  DynamicRoundTrip(const std::string& dds_name, const std::vector<std::uint8_t>& bytes) : type(dynamic_type(dds_name)) {
    if (!type) return;
    types::DynamicPubSubType support(type);
    data = types::DynamicDataFactory::get_instance()->create_data(type);
    SerializedPayload_t in(static_cast<std::uint32_t>(bytes.size()));
    std::copy(bytes.begin(), bytes.end(), in.data);
    in.length = static_cast<std::uint32_t>(bytes.size());
    if (!support.deserialize(&in, data)) return;
    SerializedPayload_t out(support.getSerializedSizeProvider(data)());
    if (support.serialize(data, &out)) bytes_again.assign(out.data, out.data + out.length);
  }
  ~DynamicRoundTrip() {
    if (data) types::DynamicDataFactory::get_instance()->delete_data(data);
  }
  DynamicRoundTrip(const DynamicRoundTrip&) = delete;
  DynamicRoundTrip& operator=(const DynamicRoundTrip&) = delete;

  types::MemberId id(types::DynamicData* d, const char* name) const { return d->get_member_id_by_name(name); }
};

TEST(TypeObjects, EveryTopicTypeHasTheTypeInformationItsEndpointsAnnounce) {
  wire_types::register_type_objects();
  const std::set<std::string> names = {
      wire::SensorViewPubSubType().getName(), wire::CommandPubSubType().getName(),
      wire::WorldStatePubSubType().getName(), wire::RunInfoPubSubType().getName(),
      wire::RunEndPubSubType().getName(),     wire::DebugFramePubSubType().getName()};
  const auto described = wire_types::described_type_names();
  EXPECT_EQ(std::set<std::string>(described.begin(), described.end()), names);
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    EXPECT_EQ(name.rfind("shoal_msgs::msg::dds_::", 0), 0U);
    const types::TypeInformation* info = wire_types::type_information(name);
    ASSERT_NE(info, nullptr);
    EXPECT_EQ(info->complete().typeid_with_size().type_id()._d(), types::EK_COMPLETE);
    EXPECT_EQ(info->minimal().typeid_with_size().type_id()._d(), types::EK_MINIMAL);
    // The factory answers type lookup requests by that identifier.
    EXPECT_NE(types::TypeObjectFactory::get_instance()->get_type_object(&info->complete().typeid_with_size().type_id()),
              nullptr);
  }
  EXPECT_EQ(wire_types::type_information("shoal::probe::Blob"), nullptr);
}

TEST(TypeObjects, GivenASensorViewThenItsTypeObjectReadsAndWritesTheWireBytes) {
  wire::SensorView v;
  v.kind(wire::VIEW_END);
  v.robot_id(4000000000U);
  v.step(-1234567890123LL);
  v.time_s(1.0 / 3.0);
  v.arena().width(70.0);
  v.arena().height(55.5);
  v.self().x(19.25);
  v.self().y(-0.5);
  wire::SensedRobot r;
  r.id(7);
  r.x(1e300);
  r.mode(wire::MODE_FOLLOW);
  r.hierarchy(-3);
  v.robots({r, r});
  v.threats().resize(1);
  v.end_reason("escaped");
  const auto bytes = compiled_bytes<wire::SensorViewPubSubType>(v);

  DynamicRoundTrip d(wire::SensorViewPubSubType().getName(), bytes);
  ASSERT_TRUE(d.type);
  ASSERT_FALSE(d.bytes_again.empty());
  EXPECT_EQ(d.bytes_again, bytes);
  EXPECT_EQ(d.data->get_uint32_value(d.id(d.data, "robot_id")), 4000000000U);
  EXPECT_EQ(d.data->get_int64_value(d.id(d.data, "step")), -1234567890123LL);
  std::string kind;
  EXPECT_EQ(d.data->get_enum_value(kind, d.id(d.data, "kind")), types::ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(kind, "VIEW_END");
  EXPECT_EQ(d.data->get_string_value(d.id(d.data, "end_reason")), "escaped");
  types::DynamicData* arena = d.data->loan_value(d.id(d.data, "arena"));
  ASSERT_NE(arena, nullptr);
  EXPECT_EQ(arena->get_float64_value(d.id(arena, "height")), 55.5);
  d.data->return_loaned_value(arena);
  types::DynamicData* robots = d.data->loan_value(d.id(d.data, "robots"));
  ASSERT_NE(robots, nullptr);
  EXPECT_EQ(robots->get_item_count(), 2U);
  types::DynamicData* second = robots->loan_value(1);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(second->get_float64_value(d.id(second, "x")), 1e300);
  EXPECT_EQ(second->get_int32_value(d.id(second, "hierarchy")), -3);
  robots->return_loaned_value(second);
  d.data->return_loaned_value(robots);
}

TEST(TypeObjects, GivenAWorldStateThenItsTypeObjectWritesTheWireBytes) {
  wire::WorldState s;
  s.step(42);
  s.time_s(4.2);
  wire::RobotState r;
  r.id(3);
  r.x(12.5);
  r.y(13.75);
  r.status(wire::ROBOT_LOST);
  s.robots({r});
  wire::WorldEvent e;
  e.kind(wire::EVENT_MODE_CHANGED);
  e.other(1LL << 40);
  e.detail("seven!!");
  s.events({e, e});
  s.escaped(true);
  const auto bytes = compiled_bytes<wire::WorldStatePubSubType>(s);
  DynamicRoundTrip d(wire::WorldStatePubSubType().getName(), bytes);
  ASSERT_TRUE(d.type);
  EXPECT_EQ(d.bytes_again, bytes);
  EXPECT_EQ(d.data->get_bool_value(d.id(d.data, "escaped")), true);
}

TEST(TypeObjects, GivenARunInfoWithAScenarioLongerThan255CharactersThenItsTypeObjectKeepsItWhole) {
  // fastddsgen 2.3 writes an unbounded IDL string as string<255> in the type
  // objects; a DynamicTypes reader must still get a longer text whole.
  wire::RunInfo info;
  info.scenario_name("static");
  info.scenario_text(std::string(4000, 'y'));
  info.robot_ids({1, 2, 3});
  info.obstacles().resize(2);
  info.obstacles()[1].points().resize(3);
  const auto bytes = compiled_bytes<wire::RunInfoPubSubType>(info);
  DynamicRoundTrip d(wire::RunInfoPubSubType().getName(), bytes);
  ASSERT_TRUE(d.type);
  EXPECT_EQ(d.data->get_string_value(d.id(d.data, "scenario_text")).size(), 4000U);
  EXPECT_EQ(d.bytes_again, bytes);
}

}  // namespace
}  // namespace shoal
