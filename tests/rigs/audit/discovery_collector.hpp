#pragma once
// Builds the discovery graph of a domain from Fast DDS's built-in discovery
// callbacks (participants, readers, writers). Creates no endpoint itself.

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "discovered.hpp"

namespace shoal::audit {

class DiscoveryCollector : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  using Clock = std::chrono::steady_clock;

  std::vector<DiscoveredParticipant> snapshot() const;
  Clock::time_point last_change() const;
  /// Blocks until something is discovered or `deadline`.
  void wait_for_change(Clock::time_point deadline);
  /// Wakes wait_for_change for good.
  void interrupt();

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

 private:
  DiscoveredParticipant& participant_locked(const std::string& prefix);
  void changed_locked();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, DiscoveredParticipant> participants_;  ///< by GUID prefix
  Clock::time_point last_change_ = Clock::now();
  std::uint64_t changes_ = 0;
  bool interrupted_ = false;
};

}  // namespace shoal::audit
