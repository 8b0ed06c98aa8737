#pragma once
// The DDS side of one robot: exactly one reader (its own sensor topic), one
// writer (its own cmd topic) and, with --debug, one debug writer. Each view
// is answered on the DDS receive thread (no thread hop in the lock-step path).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <shoal/wire/command.h>

#include "shoal/agent/controller.hpp"
#include "shoal/agent/params.hpp"
#include "shoal/dds/agent_session.hpp"
#include "shoal/dds/participant.hpp"
#include "view_recorder.hpp"

namespace shoal::agent_app {

struct AgentConfig {
  std::uint32_t id = 0;
  agent::Method method = agent::Method::Shoal;
  agent::AgentParams params;
  bool debug = false;
  int debug_every = 10;  ///< publish the landscape every this many steps
  std::optional<std::filesystem::path> record_views;
  double start_timeout_s = 120.0;  ///< give up (exit 1) when no view came within this; 0: wait forever
  /// How long the world may stay unheard (its writer gone, e.g. a cut link
  /// past the lease) before the agent gives up (exit 1); 0: at once.
  double world_grace_s = 0.0;
};

class AgentNode : public eprosima::fastdds::dds::DataReaderListener {
 public:
  /// @throws dds::DdsError, std::runtime_error at set-up
  AgentNode(AgentConfig config, const dds::ParticipantOptions& participant);
  ~AgentNode() override;

  /// Announces itself until the first view arrives (exit 1 after the start
  /// timeout), then answers views until the end marker (exit 0), the world
  /// vanishes (1) or stop() (130).
  int run();
  /// Safe from any thread.
  void stop();
  /// Whether some agent of this process replaced a participant and left the
  /// old one undeleted (see retire()): then the process must end with
  /// std::_Exit, since destroying Fast DDS's factory would delete them.
  static bool participants_left_behind();

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;
  /// Takes and answers every waiting view; the caller holds step_mutex_.
  void answer_views(eprosima::fastdds::dds::DataReader* reader);
  /// Creates the participant and the agent's endpoints.
  void join();
  void leave();
  /// Replaces nothing itself: detaches the current participant and keeps it,
  /// silent and undeleted, until the process ends (a rejoin).
  void retire();
  void rejoin_if_handshake_stalled();

  AgentConfig config_;
  dds::ParticipantOptions participant_options_;
  std::string method_name_;
  std::string params_digest_;
  std::unique_ptr<agent::Controller> controller_;
  SensorView view_;  ///< the current view, its storage reused from step to step
  std::optional<ViewRecorder> recorder_;

  std::mutex step_mutex_;  ///< serialises views (receive threads may differ per transport)
  dds::AgentSession session_;
  std::int64_t views_ = 0;
  std::int64_t refused_views_ = 0;
  std::int64_t frames_written_ = 0;  ///< not for this robot or beyond the limits
  bool frame_too_large_logged_ = false;
  int rejoins_ = 0;        ///< rejoins because no authenticated world appeared (not stalls)
  int stall_rejoins_ = 0;  ///< rejoins because the handshake with the world stalled
  /// The answer to the latest view. The world sends a view again when its
  /// answer is late (best-effort samples); the repeat gets this answer, so the
  /// controller steps exactly once per world step.
  std::optional<wire::Command> last_answer_;

  /// Replaced participants: never deleted (deleting one mid-handshake can
  /// deadlock inside Fast DDS 2.9.1); released, not destroyed, with the node.
  std::vector<std::unique_ptr<dds::Participant>> retired_;
  // Declared last: destroyed first, so no callback outlives the members above.
  std::unique_ptr<dds::Participant> participant_;
  eprosima::fastdds::dds::DataReader* sensor_reader_ = nullptr;
  eprosima::fastdds::dds::DataWriter* cmd_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* debug_writer_ = nullptr;
};

}  // namespace shoal::agent_app
