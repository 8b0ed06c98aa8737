#include "shoal/dds/participant.hpp"

#include <chrono>

#include <spdlog/spdlog.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "shoal/dds/announced_name.hpp"
#include "shoal/dds/dds_error.hpp"
#include "shoal/dds/discovery_log.hpp"
#include "shoal/dds/qos_profiles.hpp"
#include "shoal/wire/type_objects.hpp"

namespace shoal::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

}  // namespace

Participant::Participant(const ParticipantOptions& options)
    : name_(options.name), secure_(options.security.enabled()), anonymous_(is_anonymous_name(options.announced_name)) {
  // Before the participant's threads exist: they read the type objects.
  wire_types::register_type_objects();
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profiles::kParticipant, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(std::string("QoS profile '") + profiles::kParticipant + "' is not loaded");
  }
  qos.name(options.announced_name.empty() ? options.name : options.announced_name);
  // Answer type lookup requests, so a DynamicTypes tool that read a writer's
  // TypeInformation can fetch the type objects it names. Set here, not in the
  // profile: Fast DDS 2.9.1's XML parser has no element for typelookup_config.
  qos.wire_protocol().builtin.typelookup_config.use_server = true;
  // A secure run keeps off shared memory unless told otherwise: the handshake's
  // certificates and permissions documents (which name every robot's topics)
  // would lie in plaintext in /dev/shm segments any local user can read, and
  // UDP only is faster here anyway (deploy/bench.sh). A profile with its own
  // transports (deploy/hosts/make-profile.sh: UDPv4 only) is left as it is.
  Transport transport = options.transport;
  if (secure_ && transport == Transport::Default && qos.transport().use_builtin_transports) transport = Transport::Udp;
  apply_transport(transport, qos, options.udp_loss_percent);
  if (options.participant_id >= 0) qos.wire_protocol().participant_id = options.participant_id;
  for (const auto& [key, value] : security_properties(options.security, options.name)) {
    qos.properties().properties().emplace_back(key, value);
  }
  // Mask none: data callbacks stay with each entity's own listener; discovery
  // callbacks reach a participant listener regardless of the mask.
  auto* listener = options.listener ? options.listener : &discovery_;
  logs_discovery_ = listener == &discovery_;
  participant_ = factory->create_participant(options.domain_id, qos, listener, fdds::StatusMask::none());
  if (!participant_) {
    std::string why = "cannot create DDS participant " + options.name + " on domain " +
                      std::to_string(options.domain_id);
    // Fast DDS says only "initialization error" for any security mistake.
    if (options.security.enabled()) {
      why += " with DDS-Security from " + options.security.directory.string() + ":\n" +
             diagnose_security(options.security, options.name, static_cast<std::uint32_t>(options.domain_id));
    }
    throw DdsError(why);
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create the publisher/subscriber of " + options.name);
  }
}

bool Participant::handshake_stalled_with(std::string_view peer_name,
                                         std::chrono::steady_clock::duration stall) const {
  if (!secure_) return false;
  auto waited = discovery_.unauthenticated_for(peer_name);
  // Anonymous, this process cannot tell which peer is `peer_name` before it
  // authenticates: a stall with any peer of random name counts (only ever
  // asked before the run starts, so a needless rejoin loses nothing).
  if (!waited && anonymous_ && !discovery_.present(peer_name)) waited = discovery_.anonymous_unauthenticated_for();
  if (!waited || *waited < stall) return false;
  spdlog::warn("the secure handshake with {} stalled for {:.1f} s", peer_name,
               std::chrono::duration<double>(*waited).count());
  return true;
}

bool Participant::secure_peer_missing_after(std::string_view peer_name,
                                            std::chrono::steady_clock::duration wait) const {
  if (!secure_ || !logs_discovery_ || std::chrono::steady_clock::now() - created_ < wait) return false;
  if (discovery_.authenticated(peer_name)) return false;
  if (anonymous_ && !discovery_.present(peer_name)) return false;  // cannot tell which peer it would be
  spdlog::warn("no authenticated {} {:.1f} s after joining", peer_name,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - created_).count());
  return true;
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(const std::string& name, fdds::TypeSupport type) {
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  const std::string type_name = type.get_type_name();
  // Announce TypeInformation (XTypes 1.3: type identifiers, objects served by
  // type lookup), not the complete TypeObject of the pre-1.3 discovery: that
  // one carries no dependent types, and Fast DDS 2.9.1 makes every receiving
  // participant build a DynamicType from it for each endpoint it discovers
  // (PDP::check_and_notify_type_discovery), on its discovery thread. Given
  // explicitly, so no endpoint creation reads the factory (see type_objects.cpp).
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(false);
  if (const auto* info = wire_types::type_information(type_name)) {
    type->type_information(eprosima::fastdds::dds::xtypes::TypeInformation(*info));
  }
  if (!participant_->find_type(type_name).empty()) {
    // already registered by another topic of the same type
  } else if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot register type " + type_name);
  }
  fdds::Topic* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("cannot create topic " + name);
  topics_.emplace(name, t);
  return t;
}

fdds::DataWriter* Participant::create_writer(fdds::Topic* topic, const std::string& profile,
                                             fdds::DataWriterListener* listener) {
  fdds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("QoS profile '" + profile + "' is not loaded");
  }
  fdds::DataWriter* w = publisher_->create_datawriter(topic, qos, listener);
  if (!w) throw DdsError("cannot create a writer on " + topic->get_name() + " with profile " + profile);
  return w;
}

fdds::DataReader* Participant::create_reader(fdds::Topic* topic, const std::string& profile,
                                             fdds::DataReaderListener* listener) {
  fdds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("QoS profile '" + profile + "' is not loaded");
  }
  fdds::DataReader* r = subscriber_->create_datareader(topic, qos, listener);
  if (!r) throw DdsError("cannot create a reader on " + topic->get_name() + " with profile " + profile);
  return r;
}

}  // namespace shoal::dds
