#pragma once
// The harness's DDS participant, set up the way shoal sets up its own (same
// XML profile names, same transport choices, same participant-id option) but
// without any shoal code. Owns every entity it creates.

#include <cstdint>
#include <stdexcept>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

namespace shoal_harness {

/// Profile names of deploy/qos/shoal.xml.
inline constexpr const char* kParticipantProfile = "shoal_participant";
inline constexpr const char* kControlWriter = "shoal_control_writer";
inline constexpr const char* kControlReader = "shoal_control_reader";
inline constexpr const char* kRecordWriter = "shoal_record_writer";
inline constexpr const char* kRecordReader = "shoal_record_reader";

class HarnessError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParticipantConfig {
  std::string name;
  int domain_id = 0;
  std::string qos_file;             ///< Fast DDS XML profiles (deploy/qos/shoal.xml)
  std::string transport = "default";  ///< default, udp, shm
  int participant_id = -1;          ///< -1: Fast DDS picks
};

/// Topic names, mirroring shoal's per-agent topics.
std::string sensor_topic(std::uint32_t id);
std::string command_topic(std::uint32_t id);
inline constexpr const char* kStateTopic = "harness/world/state";

class HarnessParticipant {
 public:
  /// @throws HarnessError when the profiles or the participant cannot be set up
  explicit HarnessParticipant(const ParticipantConfig& config);
  ~HarnessParticipant();
  HarnessParticipant(const HarnessParticipant&) = delete;
  HarnessParticipant& operator=(const HarnessParticipant&) = delete;

  eprosima::fastdds::dds::Topic* topic(const std::string& name);
  eprosima::fastdds::dds::DataWriter* writer(eprosima::fastdds::dds::Topic* topic, const char* profile,
                                             eprosima::fastdds::dds::DataWriterListener* listener = nullptr);
  eprosima::fastdds::dds::DataReader* reader(eprosima::fastdds::dds::Topic* topic, const char* profile,
                                             eprosima::fastdds::dds::DataReaderListener* listener = nullptr);

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::string type_name_;
};

}  // namespace shoal_harness
