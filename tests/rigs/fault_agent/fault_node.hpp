#pragma once
// A test agent over DDS: it joins as shoal-agent-<id> with the same two
// endpoints as shoal-agent, runs the real controller, and answers each view
// with the messages of its fault plan. As an impostor it ignores what it
// senses and drives the robot at full speed.

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "fault_plan.hpp"
#include "shoal/agent/controller.hpp"
#include "shoal/agent/params.hpp"
#include "shoal/dds/agent_session.hpp"
#include "shoal/dds/participant.hpp"

namespace shoal::fault_agent {

struct FaultConfig {
  std::uint32_t id = 0;
  std::uint32_t other_robot = 0;  ///< for Fault::OtherRobotId
  agent::AgentParams params;
  std::vector<Fault> faults;
  std::int64_t every = 1;
  std::int64_t from_step = 0;
  bool impostor = false;
  /// On every forged_every-th step: its honest debug frame, one naming other_robot
  /// (activity 777) and one claiming a 65536 x 65536 map, all on its own debug topic.
  bool forged_frames = false;
  std::int64_t forged_every = 10;
  double start_timeout_s = 60.0;
};

class FaultNode : public eprosima::fastdds::dds::DataReaderListener {
 public:
  /// @throws dds::DdsError at set-up
  FaultNode(FaultConfig config, const dds::ParticipantOptions& participant);
  ~FaultNode() override;

  /// Like shoal-agent: 0 at the end marker, 1 when the world vanished or never
  /// sent a view, 130 after stop().
  int run();
  void stop();

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;
  void write_forged_frames(std::int64_t step);

  FaultConfig config_;
  std::unique_ptr<agent::Controller> controller_;
  std::mutex step_mutex_;
  dds::AgentSession session_;  ///< the same session as shoal-agent's
  std::int64_t views_ = 0;
  std::int64_t faulty_ = 0;  ///< views answered with a fault
  /// What the latest view was answered with. The world sends a view again
  /// when its answer is late; like shoal-agent, the repeat gets the same
  /// messages, so the controller steps once per world step.
  std::int64_t answered_step_ = -1;
  std::vector<wire::Command> last_answers_;

  std::unique_ptr<dds::Participant> participant_;  ///< last: destroyed first
  eprosima::fastdds::dds::DataReader* sensor_reader_ = nullptr;
  eprosima::fastdds::dds::DataWriter* cmd_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* debug_writer_ = nullptr;
};

}  // namespace shoal::fault_agent
