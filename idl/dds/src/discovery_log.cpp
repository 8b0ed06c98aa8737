#include "shoal/dds/discovery_log.hpp"

#include "shoal/dds/announced_name.hpp"

#include <sstream>

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <spdlog/spdlog.h>

namespace shoal::dds {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

const char* to_string(rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS s) {
  switch (s) {
    case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT: return "discovered";
    case rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT: return "changed";
    case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT: return "removed";
    case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT: return "dropped (lease expired)";
  }
  return "?";
}

std::string text(const rtps::GuidPrefix_t& prefix) {
  std::ostringstream s;
  s << prefix;
  return s.str();
}

}  // namespace

void DiscoveryLog::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                            rtps::ParticipantDiscoveryInfo&& info) {
  const std::string prefix = text(info.info.m_guid.guidPrefix);
  const std::string name = info.info.m_participantName.to_string();
  spdlog::debug("participant {} [{}] {}", name, prefix, to_string(info.status));
  std::lock_guard lock(mutex_);
  switch (info.status) {
    case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT: {
      // Authentication may already have been reported (it precedes discovery with security).
      auto [it, inserted] = peers_.try_emplace(prefix, Peer{name, Clock::now(), false});
      it->second.name = name;
      if (inserted) it->second.discovered = Clock::now();
      break;
    }
    case rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT:
      break;
    case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
      peers_.erase(prefix);
      break;
  }
}

#if HAVE_SECURITY
void DiscoveryLog::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                               rtps::ParticipantAuthenticationInfo&& info) {
  const std::string prefix = text(info.guid.guidPrefix);
  if (info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
    spdlog::debug("participant [{}] authenticated", prefix);
    std::lock_guard lock(mutex_);
    auto [it, inserted] = peers_.try_emplace(prefix, Peer{"", Clock::now(), true});
    it->second.authenticated = true;
  } else {
    spdlog::warn("participant [{}] failed authentication", prefix);
  }
}
#endif

template <class NameMatches>
std::optional<DiscoveryLog::Clock::duration> DiscoveryLog::longest_unauthenticated(NameMatches matches) const {
  std::lock_guard lock(mutex_);
  std::optional<Clock::duration> longest;
  const auto now = Clock::now();
  for (const auto& [prefix, peer] : peers_) {
    if (peer.authenticated || !matches(peer.name)) continue;
    const auto waited = now - peer.discovered;
    if (!longest || waited > *longest) longest = waited;
  }
  return longest;
}

std::optional<DiscoveryLog::Clock::duration> DiscoveryLog::unauthenticated_for(std::string_view name) const {
  return longest_unauthenticated([name](const std::string& peer) { return peer == name; });
}

std::optional<DiscoveryLog::Clock::duration> DiscoveryLog::anonymous_unauthenticated_for() const {
  return longest_unauthenticated([](const std::string& peer) { return is_anonymous_name(peer); });
}

bool DiscoveryLog::present(std::string_view name) const {
  std::lock_guard lock(mutex_);
  for (const auto& [prefix, peer] : peers_) {
    if (peer.name == name) return true;
  }
  return false;
}

bool DiscoveryLog::authenticated(std::string_view name) const {
  std::lock_guard lock(mutex_);
  for (const auto& [prefix, peer] : peers_) {
    if (peer.name == name && peer.authenticated) return true;
  }
  return false;
}

}  // namespace shoal::dds
