#include "harness_participant.hpp"

#include <memory>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include "harnessPubSubTypes.h"

namespace shoal_harness {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

void apply_transport(const std::string& t, fdds::DomainParticipantQos& qos) {
  using namespace eprosima::fastdds::rtps;
  if (t == "default") return;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.clear();
  if (t == "udp") {
    // As shoal does: the profile's socket buffer sizes reach only Fast DDS's
    // built-in UDP transport unless they are copied to a user transport.
    auto udp = std::make_shared<UDPv4TransportDescriptor>();
    udp->sendBufferSize = qos.transport().send_socket_buffer_size;
    udp->receiveBufferSize = qos.transport().listen_socket_buffer_size;
    qos.transport().user_transports.push_back(udp);
  } else if (t == "shm") {
    qos.transport().user_transports.push_back(std::make_shared<SharedMemTransportDescriptor>());
  } else {
    throw HarnessError("unknown transport " + t);
  }
}

}  // namespace

std::string sensor_topic(std::uint32_t id) { return "harness/agent/" + std::to_string(id) + "/sensor"; }
std::string command_topic(std::uint32_t id) { return "harness/agent/" + std::to_string(id) + "/cmd"; }

HarnessParticipant::HarnessParticipant(const ParticipantConfig& config) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(config.qos_file) != ReturnCode_t::RETCODE_OK) {
    throw HarnessError("cannot load QoS profiles from " + config.qos_file);
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) != ReturnCode_t::RETCODE_OK) {
    throw HarnessError(std::string("no participant profile ") + kParticipantProfile + " in " + config.qos_file);
  }
  qos.name(config.name);
  apply_transport(config.transport, qos);
  if (config.participant_id >= 0) qos.wire_protocol().participant_id = config.participant_id;
  participant_ = factory->create_participant(config.domain_id, qos, nullptr, fdds::StatusMask::none());
  if (!participant_) throw HarnessError("cannot create participant " + config.name);
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  fdds::TypeSupport type(new SamplePubSubType());
  type_name_ = type.get_type_name();
  if (!publisher_ || !subscriber_ || type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw HarnessError("cannot set up participant " + config.name);
  }
}

HarnessParticipant::~HarnessParticipant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* HarnessParticipant::topic(const std::string& name) {
  fdds::Topic* t = participant_->create_topic(name, type_name_, fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw HarnessError("cannot create topic " + name);
  return t;
}

fdds::DataWriter* HarnessParticipant::writer(fdds::Topic* topic, const char* profile, fdds::DataWriterListener* l) {
  fdds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw HarnessError(std::string("no writer profile ") + profile);
  }
  fdds::DataWriter* w = publisher_->create_datawriter(topic, qos, l);
  if (!w) throw HarnessError("cannot create a writer on " + topic->get_name());
  return w;
}

fdds::DataReader* HarnessParticipant::reader(fdds::Topic* topic, const char* profile, fdds::DataReaderListener* l) {
  fdds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw HarnessError(std::string("no reader profile ") + profile);
  }
  fdds::DataReader* r = subscriber_->create_datareader(topic, qos, l);
  if (!r) throw HarnessError("cannot create a reader on " + topic->get_name());
  return r;
}

}  // namespace shoal_harness
