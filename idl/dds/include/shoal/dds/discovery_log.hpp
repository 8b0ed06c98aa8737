#pragma once
// Logs (at debug level) which participants a process discovers, loses and,
// with DDS-Security, authenticates: who is who when a peer does not show up.
// It also remembers peers whose authentication has not completed, because
// Fast DDS 2.9.1 can leave a PKI-DH handshake stalled for good.

#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace shoal::dds {

class DiscoveryLog : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  using Clock = std::chrono::steady_clock;

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
#if HAVE_SECURITY
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* participant,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
#endif

  /// How long a present peer named `name` has been discovered without being
  /// authenticated (the longest, if several); nullopt when none waits.
  /// Meaningful only with DDS-Security on.
  std::optional<Clock::duration> unauthenticated_for(std::string_view name) const;
  /// Whether a present peer named `name` is discovered and authenticated.
  bool authenticated(std::string_view name) const;
  /// Whether a peer named `name` is present (discovered), authenticated or not.
  bool present(std::string_view name) const;
  /// unauthenticated_for over every present peer with a random name
  /// (is_anonymous_name): with anonymous names the role of a peer that has
  /// not authenticated cannot be told.
  std::optional<Clock::duration> anonymous_unauthenticated_for() const;

 private:
  struct Peer {
    std::string name;
    Clock::time_point discovered;
    bool authenticated = false;
  };
  /// The longest wait of the present, unauthenticated peers whose name
  /// `matches`; nullopt when none waits.
  template <class NameMatches>
  std::optional<Clock::duration> longest_unauthenticated(NameMatches matches) const;

  mutable std::mutex mutex_;
  std::map<std::string, Peer> peers_;  ///< present peers by GUID prefix
};

}  // namespace shoal::dds
