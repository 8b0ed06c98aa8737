#include "observer_node.hpp"

#include <chrono>
#include <ctime>
#include <fstream>
#include <functional>

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <shoal/wire/debug_framePubSubTypes.h>
#include <shoal/wire/runPubSubTypes.h>
#include <shoal/wire/world_statePubSubTypes.h>
#include <fmt/chrono.h>
#include <spdlog/spdlog.h>

#include "debug_frame_check.hpp"
#include "shoal/contract/topics.hpp"
#include "shoal/dds/exit_codes.hpp"
#include "shoal/dds/qos_profiles.hpp"
#include "shoal/dds/stall_backoff.hpp"
#include "shoal/observer/run_mcap.hpp"

namespace shoal::observer_app {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr auto kDebugGrace = std::chrono::seconds(5);
constexpr std::int64_t kLoggedRefusals = 10;
// How often to look for a stalled secure handshake before the run arrives.
constexpr auto kStallCheck = std::chrono::milliseconds(500);

}  // namespace

/// One reader's listener: takes every sample, hands each valid one on.
class ObserverNode::Feed : public fdds::DataReaderListener {
 public:
  using TakeAll = std::function<void(fdds::DataReader*)>;
  using Matched = std::function<void(const fdds::SubscriptionMatchedStatus&)>;
  Feed(TakeAll take_all, Matched matched) : take_all_(std::move(take_all)), matched_(std::move(matched)) {}
  void on_data_available(fdds::DataReader* reader) override { take_all_(reader); }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    if (matched_) matched_(s);
  }

 private:
  TakeAll take_all_;
  Matched matched_;
};

namespace {

/// Takes every sample of wire type W and posts its domain conversion.
template <class W, class Post>
std::function<void(fdds::DataReader*)> take_all(Post post) {
  return [post](fdds::DataReader* reader) {
    W sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) post(sample);
    }
  };
}

}  // namespace

ObserverNode::ObserverNode(std::filesystem::path out_dir, const dds::ParticipantOptions& participant, bool write_mcap,
                           double world_grace_s)
    : out_dir_(std::move(out_dir)),
      participant_options_(participant),
      write_mcap_(write_mcap),
      world_grace_s_(world_grace_s) {
  feeds_.push_back(std::make_unique<Feed>(
      take_all<wire::RunInfo>([this](const wire::RunInfo& w) { post(from_wire(w)); }), nullptr));
  feeds_.push_back(std::make_unique<Feed>(
      take_all<wire::WorldState>([this](const wire::WorldState& w) { post(from_wire(w)); }),
      [this](const fdds::SubscriptionMatchedStatus& s) { on_state_matched(s.current_count); }));
  feeds_.push_back(std::make_unique<Feed>(
      take_all<wire::RunEnd>([this](const wire::RunEnd& w) { post(from_wire(w)); }), nullptr));
  join();
}

ObserverNode::~ObserverNode() { participant_.reset(); }

void ObserverNode::join() {
  participant_ = std::make_unique<dds::Participant>(participant_options_);
  auto* run = participant_->topic<wire::RunInfoPubSubType>(topics::kRunInfo);
  auto* state = participant_->topic<wire::WorldStatePubSubType>(topics::kWorldState);
  auto* end = participant_->topic<wire::RunEndPubSubType>(topics::kRunEnd);
  participant_->create_reader(run, dds::profiles::kRecordReader, feeds_[0].get());
  participant_->create_reader(state, dds::profiles::kRecordReader, feeds_[1].get());
  participant_->create_reader(end, dds::profiles::kRecordReader, feeds_[2].get());
}

void ObserverNode::rejoin_if_handshake_stalled() {
  // Only before anything was recorded.
  if (writer_ || !participant_->handshake_stalled_with(topics::kWorldParticipant, dds::stall_wait_after(rejoins_))) {
    return;
  }
  ++rejoins_;
  spdlog::warn("joining again as a new participant");
  participant_.reset();
  join();
}

void ObserverNode::post(Item item) {
  std::lock_guard lock(mutex_);
  queue_.push_back(std::move(item));
  changed_.notify_all();
}

void ObserverNode::stop() {
  std::lock_guard lock(mutex_);
  stop_requested_ = true;
  changed_.notify_all();
}

void ObserverNode::on_state_matched(int current_count) {
  std::lock_guard lock(mutex_);
  if (current_count > 0) {
    if (world_absent_since_) {
      world_absent_since_.reset();
      queue_.push_back(LinkChange{true});
    }
    world_seen_ = true;
  } else if (world_seen_ && world_grace_s_ > 0.0) {
    // A partition looks like a dead world once the lease runs out: wait for it.
    if (!world_absent_since_) {
      world_absent_since_ = std::chrono::steady_clock::now();
      queue_.push_back(LinkChange{false});
    }
  } else if (world_seen_) {
    world_gone_ = true;
  }
  changed_.notify_all();
}

void ObserverNode::on_debug_matched(std::uint32_t robot, int change) {
  std::lock_guard lock(mutex_);
  debug_writers_ += change;
  if (change > 0) debug_matched_.push_back(robot);
  changed_.notify_all();
}

void ObserverNode::start_recording(const RunInfo& info) {
  writer_.emplace(out_dir_, info);
  spdlog::info("recording {} ({} robots, method {}) into {}", info.scenario_name, info.robot_ids.size(),
               info.method.empty() ? "?" : info.method, out_dir_.string());
  debug_tally_.emplace(info.robot_ids);
  for (std::uint32_t id : info.robot_ids) {
    auto* debug = participant_->topic<wire::DebugFramePubSubType>(topics::debug(id));
    // Recorded under the id of the topic it came on, and only if the frame names that robot.
    feeds_.push_back(std::make_unique<Feed>(
        take_all<wire::DebugFrame>([this, id](const wire::DebugFrame& w) {
          if (auto why = refuse_debug_frame(w, id)) {
            post(RefusedFrame{id, std::move(*why)});
          } else {
            post(Landscape{id, from_wire(w)});
          }
        }),
        [this, id](const fdds::SubscriptionMatchedStatus& s) { on_debug_matched(id, s.current_count_change); }));
    participant_->create_reader(debug, dds::profiles::kRecordReader, feeds_.back().get());
  }
  for (const WorldState& s : early_states_) {
    writer_->add(s);
    ++states_written_;
  }
  for (auto& [id, frame] : early_landscapes_) writer_->add_landscape(id, std::move(frame));
  early_states_.clear();
  early_landscapes_.clear();
}

void ObserverNode::handle(Item& item) {
  if (auto* info = std::get_if<RunInfo>(&item)) {
    if (writer_ && info->scenario_name == writer_->record().info.scenario_name &&
        info->robot_ids == writer_->record().info.robot_ids) {
      spdlog::info("RunInfo sent again (the world's history after a link came back): ignored");
    } else if (writer_) {
      spdlog::warn("a second RunInfo ({}) arrived: ignored", info->scenario_name);
    } else {
      start_recording(*info);
    }
  } else if (auto* state = std::get_if<WorldState>(&item)) {
    // After a partition the world's writer may send its whole history again.
    if (!continuity_.accept(state->step)) return;
    if (!writer_) {
      early_states_.push_back(std::move(*state));
    } else {
      writer_->add(*state);
      ++states_written_;
    }
  } else if (auto* end = std::get_if<EndMarker>(&item)) {
    end_ = std::move(*end);
    spdlog::info("end marker: {} after {} steps ({} stale commands, {} robots lost)", end_->end.reason,
                 end_->end.steps, end_->stale_commands, end_->lost_robots.size());
  } else if (auto* landscape = std::get_if<Landscape>(&item)) {
    auto [last, first] = last_frame_step_.try_emplace(landscape->first, -1);
    if (landscape->second.step <= last->second) return;  // sent again after a partition
    last->second = landscape->second.step;
    if (debug_tally_) debug_tally_->recorded(landscape->first, landscape->second.step);
    if (!writer_) {
      early_landscapes_.push_back(std::move(*landscape));
    } else {
      writer_->add_landscape(landscape->first, std::move(landscape->second));
    }
  } else if (auto* link = std::get_if<LinkChange>(&item)) {
    handle_link(*link);
  } else if (auto* refused = std::get_if<RefusedFrame>(&item)) {
    ++refused_frames_;
    if (debug_tally_) debug_tally_->refused(refused->topic_robot);
    // A forging or flooding writer must not flood the log: the first few, then every 1000th.
    if (refused_frames_ <= kLoggedRefusals || refused_frames_ % 1000 == 0) {
      spdlog::warn("debug frame on robot {}'s topic refused: {} ({} refused so far)", refused->topic_robot,
                   refused->why, refused_frames_);
    }
  }
}

int ObserverNode::run() {
  std::deque<Item> batch;
  for (;;) {
    bool stop = false;
    bool gone = false;
    {
      std::unique_lock lock(mutex_);
      const auto ready = [&] { return !queue_.empty() || stop_requested_ || world_gone_; };
      const auto grace = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(world_grace_s_));
      if (world_absent_since_) {
        changed_.wait_until(lock, *world_absent_since_ + grace, ready);
      } else if (writer_ || !participant_options_.security.enabled()) {
        changed_.wait(lock, ready);
      } else {
        changed_.wait_for(lock, kStallCheck, ready);
      }
      batch.swap(queue_);
      stop = stop_requested_;
      gone = world_gone_ || (world_absent_since_ && std::chrono::steady_clock::now() >= *world_absent_since_ + grace);
    }
    for (Item& item : batch) handle(item);
    batch.clear();
    rejoin_if_handshake_stalled();
    // Topics arrive independently: a late observer may get RunEnd before RunInfo.
    if (end_ && !end_->started) {
      spdlog::error("the world ended the run before it started: {}", end_->end.reason);
      return dds::kExitFailure;
    }
    if (end_ && writer_ && continuity_.last_step() + 1 >= end_->end.steps) {
      drain_debug_frames();
      continuity_.run_ended_at(end_->end.steps);
      const std::string& reason = end_->end.reason;
      const bool complete = reason != "interrupted" && continuity_.complete();
      return finish(reason, complete, dds::kExitOk);
    }
    if (stop) return finish("interrupted", false, dds::kExitInterrupted);
    if (gone) {
      spdlog::error("the world vanished after {} steps without an end marker{}", states_written_,
                    world_grace_s_ > 0.0 ? fmt::format(" (unheard for the whole grace of {:.1f} s)", world_grace_s_) : "");
      continuity_.world_not_heard_again();
      return finish("world_lost", false, dds::kExitFailure);
    }
  }
}

void ObserverNode::drain_debug_frames() {
  const auto deadline = std::chrono::steady_clock::now() + kDebugGrace;
  std::deque<Item> batch;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait_until(lock, deadline, [&] { return !queue_.empty() || debug_writers_ <= 0 || stop_requested_; });
      batch.swap(queue_);
    }
    for (Item& item : batch) handle(item);
    const bool more = !batch.empty();
    batch.clear();
    std::lock_guard lock(mutex_);
    if ((!more && debug_writers_ <= 0) || stop_requested_ || std::chrono::steady_clock::now() >= deadline) return;
  }
}

int ObserverNode::finish(const std::string& reason, bool complete, int exit_code) {
  if (!writer_) {
    spdlog::warn("no run was received: nothing written");
    return exit_code == dds::kExitOk ? dds::kExitFailure : exit_code;
  }
  report_debug_frames();
  report_world_link();
  const observer::Summary summary = writer_->finish(reason, complete);
  spdlog::info("run recorded: {} steps, {} ({}), success {}", states_written_, reason,
               complete ? "complete" : "cut short", summary.success);
  if (write_mcap_) {
    const auto path = out_dir_ / "run.mcap";
    try {
      const auto counts = observer::write_run_mcap(writer_->record(), path);
      spdlog::info("wrote {} ({} messages on {} channels)", path.string(), counts.messages, counts.channels);
    } catch (const std::exception& e) {
      // asked for and not written: the run is not fully kept
      spdlog::error("cannot write {}: {}", path.string(), e.what());
      return exit_code == dds::kExitOk ? dds::kExitFailure : exit_code;
    }
  }
  return exit_code;
}

}  // namespace shoal::observer_app

namespace shoal::observer_app {

void ObserverNode::report_debug_frames() {
  if (!debug_tally_) return;
  {
    std::lock_guard lock(mutex_);
    for (const auto id : debug_matched_) debug_tally_->writer_matched(id);
  }
  const DebugFrameTally::Report r = debug_tally_->report(states_written_);
  if (!r.any) return;  // no agent published debug frames
  for (const auto& f : r.robots) {
    if (!f.writer_matched && f.frames == 0) {
      spdlog::warn("robot {}: no debug frame and no debug writer ever matched", f.robot);
    } else if (f.missing > 0) {
      spdlog::warn("robot {}: {} of {} debug frames recorded ({} missing)", f.robot, f.frames, *f.expected, f.missing);
    }
  }
  spdlog::info("debug frames: {} missing over {} robots (every {} steps){}", r.missing, r.robots.size(),
               r.period ? std::to_string(*r.period) : "?", refused_frames_ > 0 ? fmt::format(", {} refused", refused_frames_) : "");
  const auto file = out_dir_ / "debug_frames.json";
  std::ofstream out(file);
  out << to_json(r);
  if (!out) spdlog::error("cannot write {}", file.string());
}

}  // namespace shoal::observer_app

namespace shoal::observer_app {

void ObserverNode::handle_link(const LinkChange& change) {
  const double since_start = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (change.up) {
    continuity_.link_up(since_start);
    const auto& o = continuity_.outages();
    if (!o.empty() && o.back().away_s) {
      spdlog::warn("the world is back after {:.1f} s unheard (last step recorded {}): catching up", *o.back().away_s,
                   continuity_.last_step());
    }
    return;
  }
  if (end_) return;  // the world leaving after its end marker is no outage
  continuity_.link_down(fmt::format("{:%Y-%m-%dT%H:%M:%S}Z", fmt::gmtime(std::time(nullptr))), since_start);
  spdlog::warn("the world is unheard after step {}: waiting up to {:.1f} s for it to come back", continuity_.last_step(),
               world_grace_s_);
}

void ObserverNode::report_world_link() {
  if (!continuity_.anything_to_report()) return;
  for (const auto& g : continuity_.gaps()) {
    spdlog::warn("record gap: steps {} to {} missing", g.from_step, g.to_step ? std::to_string(*g.to_step) : "the end");
  }
  const auto file = out_dir_ / "world_link.json";
  std::ofstream out(file);
  out << to_json(continuity_, writer_ ? writer_->record().info.dt_s : 0.0);
  if (!out) spdlog::error("cannot write {}", file.string());
}

}  // namespace shoal::observer_app
