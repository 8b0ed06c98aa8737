#pragma once
// A DDS type that carries a serialized payload as raw bytes under any type name. The probe uses it
// to meet the real apps on their topics (same type name and key kind) without their generated code,
// and to look at what it receives byte by byte (marker search).

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace shoal::probe {

/// A sample: the whole serialized payload, encapsulation header included.
using RawSample = std::vector<std::uint8_t>;

class RawPayloadType : public eprosima::fastdds::dds::TopicDataType {
 public:
  /// @param type_name the name the remote endpoints register (matching compares it)
  /// @param keyed whether the topic is keyed (matching compares the key kind too)
  /// @param max_bytes largest payload written or received
  RawPayloadType(const std::string& type_name, bool keyed, std::uint32_t max_bytes);

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override;
};

/// CDR little-endian encapsulation of a struct holding one string: a payload any probe can read.
RawSample cdr_string_payload(const std::string& text);

}  // namespace shoal::probe
