#pragma once
// One named DomainParticipant with one publisher and one subscriber, created
// from the QoS profiles. Owns every entity it creates and deletes them all in
// its destructor, so listeners given to it must outlive it.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "shoal/dds/discovery_log.hpp"
#include "shoal/dds/security.hpp"
#include "shoal/dds/transport.hpp"

namespace shoal::dds {

/// Highest domain id the default port mapping allows (7400 + 250 * id + ... < 65536).
inline constexpr int kMaxDomainId = 232;
/// Highest explicit participant id accepted (its ports: 7400 + 250 d + 11 + 2 id).
inline constexpr int kMaxParticipantId = 4095;

struct ParticipantOptions {
  std::string name;  ///< the role: shoal-world, shoal-agent-<id>, ...; picks the credentials
  /// What discovery shows (--participant-name); empty: `name`.
  std::string announced_name;
  int domain_id = 0;
  Transport transport = Transport::Default;
  double udp_loss_percent = 0.0;  ///< fault tests: random loss of UDP datagrams (Transport::Udp only)
  /// RTPS participant id (-1: automatic). Its unicast ports are
  /// 7400 + 250 domain + 10 (+1) + 2 id, so ids above 119 reach into the port
  /// range of the next domains: launch-local.sh reserves those too.
  int participant_id = -1;
  SecurityOptions security;
  /// Discovery callbacks (default: DiscoveryLog); it must outlive the Participant.
  eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr;
};

class Participant {
 public:
  /// Expects the QoS profiles to be loaded (load_qos_profiles).
  /// @throws DdsError when the participant cannot be created
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The topic `name` of the generated type PubSubType (registered once).
  template <class PubSubType>
  eprosima::fastdds::dds::Topic* topic(const std::string& name) {
    eprosima::fastdds::dds::TypeSupport type(new PubSubType());
    return topic(name, type);
  }

  /// @throws DdsError when the profile is unknown or the entity is refused
  eprosima::fastdds::dds::DataWriter* create_writer(eprosima::fastdds::dds::Topic* topic,
                                                    const std::string& profile,
                                                    eprosima::fastdds::dds::DataWriterListener* listener = nullptr);
  eprosima::fastdds::dds::DataReader* create_reader(eprosima::fastdds::dds::Topic* topic,
                                                    const std::string& profile,
                                                    eprosima::fastdds::dds::DataReaderListener* listener = nullptr);

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  const std::string& name() const { return name_; }
  /// With DDS-Security: true once the handshake with the peer named
  /// `peer_name` has been pending for `stall` (stall_backoff.hpp). Fast DDS
  /// 2.9.1 may then never complete it; only a new participant (new GUID) gets
  /// a new handshake. Always false without security or with a custom listener.
  bool handshake_stalled_with(std::string_view peer_name, std::chrono::steady_clock::duration stall) const;
  /// With DDS-Security: true when no authenticated peer named `peer_name`
  /// has appeared within `wait` of this participant's creation. Fast DDS
  /// 2.9.1 can also leave a new participant without ever discovering a peer.
  /// Always false without security or with a custom listener.
  bool secure_peer_missing_after(std::string_view peer_name, std::chrono::steady_clock::duration wait) const;

 private:
  eprosima::fastdds::dds::Topic* topic(const std::string& name, eprosima::fastdds::dds::TypeSupport type);

  std::string name_;
  bool secure_ = false;
  bool anonymous_ = false;       ///< it announces a random name (peers' roles are then unknown too)
  bool logs_discovery_ = false;  ///< discovery_ is the listener (not a custom one)
  std::chrono::steady_clock::time_point created_ = std::chrono::steady_clock::now();
  DiscoveryLog discovery_;  ///< before participant_: outlives it
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace shoal::dds
