#pragma once
// The DDS side of the observer: readers of the world's state, run and end
// topics and of every robot's debug topic (created once RunInfo names the
// robots). Samples are converted on the DDS threads and written to the run
// directory on the main thread, in arrival order per topic.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "debug_frame_tally.hpp"
#include "record_continuity.hpp"
#include "shoal/dds/participant.hpp"
#include "shoal/observer/run_writer.hpp"
#include "shoal/observer_app/convert.hpp"

namespace shoal::observer_app {

class ObserverNode {
 public:
  /// With `write_mcap`, the run directory also gets run.mcap at the end (what
  /// shoal-plot --mcap writes), from what was recorded. `world_grace_s`: how
  /// long the world's writer may stay unmatched (a partition past the DDS
  /// lease) before the world counts as lost; 0: at once.
  /// @throws dds::DdsError at set-up
  ObserverNode(std::filesystem::path out_dir, const dds::ParticipantOptions& participant, bool write_mcap = false,
               double world_grace_s = 0.0);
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
  /// The world's state writer matched again (up) or unmatched within the grace (down).
  struct LinkChange {
    bool up = false;
  };
  using Item = std::variant<RunInfo, WorldState, EndMarker, Landscape, RefusedFrame, LinkChange>;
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
  void handle_link(const LinkChange& change);
  /// world_link.json when the link was down, a step is missing or repeats came.
  void report_world_link();
  void start_recording(const RunInfo& info);
  /// Waits (bounded) until the agents closed their debug writers, so their
  /// last frames are in.
  void drain_debug_frames();
  int finish(const std::string& reason, bool complete, int exit_code);

  std::filesystem::path out_dir_;
  dds::ParticipantOptions participant_options_;
  bool write_mcap_ = false;
  std::optional<observer::RunWriter> writer_;
  std::vector<WorldState> early_states_;     ///< arrived before RunInfo
  std::vector<Landscape> early_landscapes_;
  std::optional<EndMarker> end_;
  std::int64_t states_written_ = 0;
  std::optional<DebugFrameTally> debug_tally_;
  std::int64_t refused_frames_ = 0;
  RecordContinuity continuity_;
  std::map<std::uint32_t, std::int64_t> last_frame_step_;  ///< per robot: repeats after a partition are dropped
  double world_grace_s_ = 0.0;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> queue_;
  bool stop_requested_ = false;
  bool world_seen_ = false;
  bool world_gone_ = false;
  std::optional<std::chrono::steady_clock::time_point> world_absent_since_;  ///< within the grace
  int debug_writers_ = 0;
  int rejoins_ = 0;  ///< because the handshake with the world stalled
  std::vector<std::uint32_t> debug_matched_;  ///< robots whose debug writer was ever matched

  std::vector<std::unique_ptr<Feed>> feeds_;  ///< listeners: outlive the participant
  std::unique_ptr<dds::Participant> participant_;
};

}  // namespace shoal::observer_app
