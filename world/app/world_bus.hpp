#pragma once
// The DDS side of the world: per robot a sensor writer and a cmd reader,
// plus the observer's writers (state, run, end). Received commands and
// hellos go to the AgentInbox; nothing here knows the loop.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <shoal/wire/sensor_view.h>

#include "agent_inbox.hpp"
#include "revocation_watch.hpp"
#include "shoal/contract/sensor_view.hpp"
#include "shoal/contract/world_state.hpp"
#include "shoal/dds/participant.hpp"

namespace shoal::world_app {

/// R_s and V_max as the world enforces them (the scenario's); every view
/// carries them so an agent can refuse parameters that say otherwise.
struct EnforcedLimits {
  double sensing_range = 0.0;  ///< [m]
  double max_speed = 0.0;      ///< [m/s]
};

class WorldBus {
 public:
  /// `identities` (secure runs with the agents' certificates, else null):
  /// commands from a writer not authenticated with the robot's subject are
  /// refused. It must outlive the bus.
  /// @throws dds::DdsError at set-up
  WorldBus(const std::vector<std::uint32_t>& robot_ids, const EnforcedLimits& limits,
           const dds::ParticipantOptions& participant, AgentInbox& inbox,
           const RevocationWatch* identities = nullptr);
  ~WorldBus();
  WorldBus(const WorldBus&) = delete;
  WorldBus& operator=(const WorldBus&) = delete;

  void publish_view(std::size_t index, const SensorView& view);
  /// The end marker on every agent's sensor topic.
  void publish_end_views(std::int64_t step, const std::string& reason);
  void publish_run_info(const RunInfo& info);
  void publish_state(const WorldState& state);
  void publish_run_end(const RunEnd& end, std::int64_t stale_commands, const std::vector<std::uint32_t>& lost,
                       bool started);

  /// Before exiting: waits (at most `linger` in all) for an observer to be
  /// matched if none is and `wait_for_observer`, for every observer to
  /// acknowledge the whole run, then for the agents to acknowledge their end
  /// markers. Returns early once `abort` is set.
  /// @return true when an observer and every agent acknowledged everything
  bool linger(std::chrono::duration<double> linger, bool wait_for_observer, const std::atomic<bool>& abort);

 private:
  class AgentLink;

  std::vector<std::uint32_t> robot_ids_;
  std::vector<std::unique_ptr<AgentLink>> links_;  ///< listeners: outlive the participant
  wire::SensorView view_buffer_;
  std::int64_t end_step_ = 0;  ///< the end marker, kept to send it again
  std::string end_reason_;
  std::unique_ptr<dds::Participant> participant_;
  std::vector<eprosima::fastdds::dds::DataWriter*> sensor_writers_;
  eprosima::fastdds::dds::DataWriter* state_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* run_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* end_writer_ = nullptr;
};

}  // namespace shoal::world_app
