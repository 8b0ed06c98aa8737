#include "discovery_collector.hpp"

#include <sstream>

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <spdlog/spdlog.h>

namespace shoal::audit {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

template <class T>
std::string text(const T& guid_or_prefix) {
  std::ostringstream s;
  s << guid_or_prefix;
  return s.str();
}

}  // namespace

std::vector<DiscoveredParticipant> DiscoveryCollector::snapshot() const {
  std::lock_guard lock(mutex_);
  std::vector<DiscoveredParticipant> out;
  for (const auto& [prefix, p] : participants_) out.push_back(p);
  return out;
}

DiscoveryCollector::Clock::time_point DiscoveryCollector::last_change() const {
  std::lock_guard lock(mutex_);
  return last_change_;
}

void DiscoveryCollector::wait_for_change(Clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  const auto seen = changes_;
  changed_.wait_until(lock, deadline, [&] { return interrupted_ || changes_ != seen; });
}

void DiscoveryCollector::interrupt() {
  std::lock_guard lock(mutex_);
  interrupted_ = true;
  changed_.notify_all();
}

DiscoveredParticipant& DiscoveryCollector::participant_locked(const std::string& prefix) {
  auto& p = participants_[prefix];
  p.guid_prefix = prefix;
  return p;
}

void DiscoveryCollector::changed_locked() {
  last_change_ = Clock::now();
  ++changes_;
  changed_.notify_all();
}

void DiscoveryCollector::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                                  rtps::ParticipantDiscoveryInfo&& info) {
  std::lock_guard lock(mutex_);
  auto& p = participant_locked(text(info.info.m_guid.guidPrefix));
  p.name = info.info.m_participantName.to_string();
  const bool gone = info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
                    info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT;
  if (gone) p.removed = true;
  spdlog::debug("participant {} {} ({})", p.name, p.guid_prefix, gone ? "gone" : "seen");
  changed_locked();
}

void DiscoveryCollector::on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                                 rtps::ReaderDiscoveryInfo&& info) {
  std::lock_guard lock(mutex_);
  const auto& guid = info.info.guid();
  auto& e = participant_locked(text(guid.guidPrefix)).readers[text(guid)];
  e.topic = info.info.topicName().to_string();
  e.type = info.info.typeName().to_string();
  if (info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER) e.removed = true;
  spdlog::debug("reader {} on {}", text(guid), e.topic);
  changed_locked();
}

void DiscoveryCollector::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                                rtps::WriterDiscoveryInfo&& info) {
  std::lock_guard lock(mutex_);
  const auto& guid = info.info.guid();
  auto& e = participant_locked(text(guid.guidPrefix)).writers[text(guid)];
  e.topic = info.info.topicName().to_string();
  e.type = info.info.typeName().to_string();
  if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) e.removed = true;
  spdlog::debug("writer {} on {}", text(guid), e.topic);
  changed_locked();
}

}  // namespace shoal::audit
