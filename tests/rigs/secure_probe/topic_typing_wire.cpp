// Topic typing with the wire contract: on the shoal topics the probe speaks the real type (name,
// key kind, well-formed sample), so a refusal is the security plugins' doing, never a type mismatch.
// The payload text goes into a string field, so a reader can find it byte by byte.
#include "topic_typing.hpp"

#include <shoal/contract/topics.hpp>
#include <shoal/wire/commandPubSubTypes.h>
#include <shoal/wire/debug_framePubSubTypes.h>
#include <shoal/wire/runPubSubTypes.h>
#include <shoal/wire/sensor_viewPubSubTypes.h>
#include <shoal/wire/world_statePubSubTypes.h>

#include <charconv>
#include <optional>

namespace shoal::probe {

namespace {

template <class PubSubType, class Sample>
TopicTyping serialize(Sample sample) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload)) throw std::runtime_error(std::string("cannot serialize ") + type.getName());
  return {type.getName(), type.m_isGetKeyDefined, RawSample(payload.data, payload.data + payload.length)};
}

// "rt/shoal/agent_<id>/<leaf>" -> id, when the topic has that form.
std::optional<std::uint32_t> agent_id(const std::string& topic, const std::string& leaf) {
  const std::string prefix = "rt/shoal/agent_";
  const std::string suffix = "/" + leaf;
  if (topic.size() <= prefix.size() + suffix.size() || topic.rfind(prefix, 0) != 0 ||
      topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return std::nullopt;
  }
  const char* first = topic.data() + prefix.size();
  const char* last = topic.data() + topic.size() - suffix.size();
  std::uint32_t id = 0;
  const auto [end, ec] = std::from_chars(first, last, id);
  if (ec != std::errc{} || end != last) return std::nullopt;
  return id;
}

}  // namespace

TopicTyping typing_for(const std::string& topic, const ProbeOptions& options) {
  if (const auto id = agent_id(topic, "sensor")) {
    wire::SensorView view;
    view.kind(wire::VIEW_STEP);
    view.robot_id(*id);
    view.dt_s(0.1);
    view.end_reason(options.payload);
    return serialize<wire::SensorViewPubSubType>(view);
  }
  if (const auto id = agent_id(topic, "cmd")) {
    wire::Command cmd;
    cmd.kind(wire::COMMAND_STEP);
    cmd.robot_id(*id);
    cmd.heading(0.0);
    cmd.speed(1.0);
    cmd.method(options.payload);
    return serialize<wire::CommandPubSubType>(cmd);
  }
  if (const auto id = agent_id(topic, "debug")) {
    wire::DebugFrame frame;
    frame.robot_id(*id);
    return serialize<wire::DebugFramePubSubType>(frame);
  }
  if (topic == topics::kWorldState) {
    wire::WorldState state;
    wire::WorldEvent event;
    event.detail(options.payload);
    state.events().push_back(event);
    return serialize<wire::WorldStatePubSubType>(state);
  }
  if (topic == topics::kRunInfo) {
    wire::RunInfo info;
    info.scenario_name(options.payload);
    return serialize<wire::RunInfoPubSubType>(info);
  }
  if (topic == topics::kRunEnd) {
    wire::RunEnd end;
    end.reason(options.payload);
    return serialize<wire::RunEndPubSubType>(end);
  }
  return {options.type_name, options.keyed, cdr_string_payload(options.payload)};
}

bool has_wire_types() { return true; }

}  // namespace shoal::probe
