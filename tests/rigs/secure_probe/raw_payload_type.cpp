#include "raw_payload_type.hpp"

#include <cstring>

namespace shoal::probe {

using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;

RawPayloadType::RawPayloadType(const std::string& type_name, bool keyed, std::uint32_t max_bytes) {
  setName(type_name.c_str());
  m_typeSize = max_bytes;
  m_isGetKeyDefined = keyed;
  // No type object: the remote side then matches on the type name alone.
  auto_fill_type_object(false);
  auto_fill_type_information(false);
}

bool RawPayloadType::serialize(void* data, SerializedPayload_t* payload) {
  const auto& bytes = *static_cast<RawSample*>(data);
  if (bytes.size() < 4 || bytes.size() > payload->max_size) return false;
  std::memcpy(payload->data, bytes.data(), bytes.size());
  payload->length = static_cast<std::uint32_t>(bytes.size());
  payload->encapsulation = bytes[1] == 0 ? CDR_BE : CDR_LE;
  return true;
}

bool RawPayloadType::deserialize(SerializedPayload_t* payload, void* data) {
  auto& bytes = *static_cast<RawSample*>(data);
  bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawPayloadType::getSerializedSizeProvider(void* data) {
  return [data] { return static_cast<std::uint32_t>(static_cast<RawSample*>(data)->size()); };
}

void* RawPayloadType::createData() { return new RawSample(); }

void RawPayloadType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawPayloadType::getKey(void*, InstanceHandle_t* handle, bool) {
  // The probe writes one instance per keyed topic; its key is all zeros but one byte, so it is
  // never the nil handle.
  for (std::size_t i = 0; i < 16; ++i) handle->value[i] = 0;
  handle->value[15] = 1;
  return m_isGetKeyDefined;
}

RawSample cdr_string_payload(const std::string& text) {
  RawSample bytes = {0x00, 0x01, 0x00, 0x00};  // CDR_LE, no options
  const auto len = static_cast<std::uint32_t>(text.size() + 1);
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<std::uint8_t>(len >> (8 * i)));
  bytes.insert(bytes.end(), text.begin(), text.end());
  bytes.push_back(0);
  while (bytes.size() % 4 != 0) bytes.push_back(0);
  return bytes;
}

}  // namespace shoal::probe
