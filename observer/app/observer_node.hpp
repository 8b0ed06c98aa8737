#pragma once
// The DDS side of the observer: readers of the world's state, run and end
// topics and of every robot's debug topic (created once RunInfo names the
// robots). Samples are converted on the DDS threads and written to the run
// directory on the main thread, in arrival order per topic.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "debug_frame_tally.hpp"
#include "shoal/dds/participant.hpp"
#include "shoal/observer/run_writer.hpp"
#include "shoal/observer_app/convert.hpp"

namespace shoal::observer_app {

class ObserverNode {
 public:
  /// @throws dds::DdsError at set-up
  ObserverNode(std::filesystem::path out_dir, const dds::ParticipantOptions& participant);
  ~ObserverNode();
  ObserverNode(const ObserverNode&) = delete;
  ObserverNode& operator=(const ObserverNode&) = delete;

  /// Records one run. @return 0 when the world ended it, 1 when the world
  /// vanished or never started, 130 after stop(); the run directory holds
  /// what arrived in every case (summary.json complete=false when cut short).
  int run();
  /// Safe from any thread.
  void stop();

 private:
  using Landscape = std::pair<std::uint32_t, observer::LandscapeFrame>;
  /// A debug frame refused on receipt: the robot of its topic and why.
  struct RefusedFrame {
    std::uint32_t topic_robot = 0;
    std::string why;
  };
  using Item = std::variant<RunInfo, WorldState, EndMarker, Landscape, RefusedFrame>;
  class Feed;

  /// Creates the participant and the readers of the world's topics.
  void join();
  void rejoin_if_handshake_stalled();
  void post(Item item);
  void on_state_matched(int current_count);
  void on_debug_matched(std::uint32_t robot, int change);
  /// debug_frames.json and a warning per robot whose frames are not all in.
  void report_debug_frames();
  void handle(Item& item);
  void start_recording(const RunInfo& info);
  /// Waits (bounded) until the agents closed their debug writers, so their
  /// last frames are in.
  void drain_debug_frames();
  int finish(const std::string& reason, bool complete, int exit_code);

  std::filesystem::path out_dir_;
  dds::ParticipantOptions participant_options_;
  std::optional<observer::RunWriter> writer_;
  std::vector<WorldState> early_states_;     ///< arrived before RunInfo
  std::vector<Landscape> early_landscapes_;
  std::optional<EndMarker> end_;
  std::int64_t states_written_ = 0;
  std::optional<DebugFrameTally> debug_tally_;
  std::int64_t refused_frames_ = 0;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> queue_;
  bool stop_requested_ = false;
  bool world_seen_ = false;
  bool world_gone_ = false;
  int debug_writers_ = 0;
  std::vector<std::uint32_t> debug_matched_;  ///< robots whose debug writer was ever matched

  std::vector<std::unique_ptr<Feed>> feeds_;  ///< listeners: outlive the participant
  std::unique_ptr<dds::Participant> participant_;
};

}  // namespace shoal::observer_app
