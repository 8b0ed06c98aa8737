#include "agent_node.hpp"

#include <atomic>
#include <chrono>
#include <thread>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <shoal/wire/commandPubSubTypes.h>
#include <shoal/wire/debug_framePubSubTypes.h>
#include <shoal/wire/sensor_viewPubSubTypes.h>
#include <spdlog/spdlog.h>

#include "shoal/agent/params_io.hpp"
#include "shoal/agent/world_agreement.hpp"
#include "shoal/agent_app/convert.hpp"
#include "shoal/contract/topics.hpp"
#include "shoal/contract/wire_limits.hpp"
#include "shoal/dds/exit_codes.hpp"
#include "shoal/dds/qos_profiles.hpp"
#include "shoal/dds/stall_backoff.hpp"
#include "shoal/dds/writer_match.hpp"

namespace shoal::agent_app {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr auto kHelloPeriod = std::chrono::milliseconds(200);
// A secure agent with no authenticated world this long after joining joins again, at most
// this often. The secure start barrier of 13 agents takes 5-6 s on an idle 2-core machine.
constexpr auto kWorldMissingRejoinAfter = std::chrono::seconds(15);
constexpr int kMaxWorldMissingRejoins = 3;
constexpr auto kAckWait = std::chrono::seconds(5);

std::atomic<bool> left_behind{false};

}  // namespace

bool AgentNode::participants_left_behind() { return left_behind; }

AgentNode::AgentNode(AgentConfig config, const dds::ParticipantOptions& participant)
    : config_(std::move(config)),
      participant_options_(participant),
      method_name_(agent::to_string(config_.method)),
      params_digest_(agent::params_sha256(config_.params)),
      controller_(agent::make_controller(config_.method, config_.params)) {
  if (config_.record_views) recorder_.emplace(*config_.record_views);
  session_.set_world_grace(std::chrono::duration<double>(config_.world_grace_s));
  join();
}

void AgentNode::join() {
  participant_ = std::make_unique<dds::Participant>(participant_options_);
  auto* sensor = participant_->topic<wire::SensorViewPubSubType>(topics::sensor(config_.id));
  auto* cmd = participant_->topic<wire::CommandPubSubType>(topics::command(config_.id));
  cmd_writer_ = participant_->create_writer(cmd, dds::profiles::kControlWriter);
  if (config_.debug) {
    auto* debug = participant_->topic<wire::DebugFramePubSubType>(topics::debug(config_.id));
    debug_writer_ = participant_->create_writer(debug, dds::profiles::kRecordWriter);
  }
  // Last: from here on views may arrive.
  sensor_reader_ = participant_->create_reader(sensor, dds::profiles::kControlReader, this);
}

AgentNode::~AgentNode() {
  leave();
  for (auto& p : retired_) static_cast<void>(p.release());  // see retire()
}

void AgentNode::retire() {
  // Deleting a secure participant while its peers are mid-handshake can
  // deadlock inside Fast DDS 2.9.1: seen under load (gdb), the event thread in
  // SecurityManager::remove_participant (a lease ran out) against the deleting
  // thread in ~TimedEvent, each waiting for the other; the agent then hung and
  // never started. The old participant stays, its listener detached: it sends
  // nothing more and its views are ignored.
  if (!participant_) return;
  sensor_reader_->set_listener(nullptr);
  retired_.push_back(std::move(participant_));
  sensor_reader_ = nullptr;
  cmd_writer_ = nullptr;
  debug_writer_ = nullptr;
  left_behind = true;
}

void AgentNode::leave() {
  if (participant_) sensor_reader_->set_listener(nullptr);
  participant_.reset();
  sensor_reader_ = nullptr;
  cmd_writer_ = nullptr;
  debug_writer_ = nullptr;
}

void AgentNode::rejoin_if_handshake_stalled() {
  // Fast DDS 2.9.1 can stall a secure handshake, or leave a new participant
  // without the world for good; a new participant (new GUID) starts afresh.
  // The second case is retried a few times only: a slow start on a loaded
  // machine looks the same, and every new participant adds handshakes.
  const bool stalled =
      participant_->handshake_stalled_with(topics::kWorldParticipant, dds::stall_wait_after(stall_rejoins_));
  const bool missing =
      !stalled && rejoins_ < kMaxWorldMissingRejoins &&
      participant_->secure_peer_missing_after(topics::kWorldParticipant, kWorldMissingRejoinAfter);
  if (!stalled && !missing) return;
  if (missing) ++rejoins_;
  if (stalled) ++stall_rejoins_;
  spdlog::warn("joining again as a new participant");
  retire();
  join();
}

void AgentNode::stop() { session_.interrupt(); }

int AgentNode::run() {
  wire::Command announce =
      hello(config_.id, method_name_, params_digest_, config_.params.sensing_range, config_.params.max_speed);
  session_.wait_for_first_view(std::chrono::duration<double>(config_.start_timeout_s), kHelloPeriod, [&] {
    rejoin_if_handshake_stalled();  // before the first view only: nothing is lost
    cmd_writer_->write(&announce);
  });
  if (session_.state() == dds::AgentSession::State::StartTimedOut) {
    spdlog::error("no view from the world within {:.1f} s (start timeout{})", config_.start_timeout_s,
                  session_.world_seen() ? "; the world is there but sends nothing to this id" : "; no world found");
  }
  const int code = session_.wait_until_over();
  if (session_.state() == dds::AgentSession::State::WorldLost && config_.world_grace_s > 0.0) {
    spdlog::error("the world did not come back within {:.1f} s", config_.world_grace_s);
  }

  std::int64_t frames_written = 0;
  {
    std::lock_guard step_lock(step_mutex_);
    if (recorder_) recorder_->flush();
    frames_written = frames_written_;
  }
  // Without step_mutex_: a receive thread blocked on it could not process the acknowledgements.
  if (debug_writer_ && frames_written > 0) {
    // wait_for_acknowledgments succeeds at once with no reader at all. The
    // observer creates its debug readers only once the run's RunInfo names
    // the robots, and in a secure run matching them can take seconds: a short
    // run's agents could leave before, taking their frames with them. So wait
    // (bounded) for a reader first, and say so when none came.
    if (!dds::wait_for_reader(*debug_writer_, kAckWait)) {
      spdlog::warn("no observer ever matched this robot's debug topic: its {} debug frame(s) were not recorded",
                   frames_written);
    }
  }
  if (debug_writer_ && debug_writer_->wait_for_acknowledgments(
                           eprosima::fastrtps::Duration_t(static_cast<int32_t>(kAckWait.count()), 0)) !=
                           ReturnCode_t::RETCODE_OK) {
    spdlog::warn("not every debug frame was acknowledged by the observer");
  }
  spdlog::info("agent {} done after {} views (exit {})", config_.id, views_, code);
  // A secure agent that never got a view is, as a rule, still being refused
  // or mid-handshake: deleting its participant then deadlocked (gdb, after
  // 90 s of refusals: the deleting thread in MessageReceiver::removeEndpoint,
  // receive threads in SecurityManager::process_participant_volatile_message_secure).
  // It has nothing to flush, so it leaves the participant as a rejoin does.
  if (participant_options_.security.enabled() && views_ == 0) retire();
  return code;
}

void AgentNode::on_data_available(fdds::DataReader* reader) {
  std::lock_guard step_lock(step_mutex_);
  answer_views(reader);
}

void AgentNode::answer_views(fdds::DataReader* reader) {
  wire::SensorView sample;
  fdds::SampleInfo info;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (sample.kind() == wire::VIEW_END) {
      spdlog::info("end of run at step {}: {}", sample.step(), sample.end_reason());
      session_.end_marker_arrived();
      return;
    }
    if (last_answer_ && sample.step() == last_answer_->step()) {
      cmd_writer_->write(&*last_answer_);
      continue;
    }
    if (last_answer_ && sample.step() < last_answer_->step()) continue;  // older than the one answered
    if (sample.robot_id() != config_.id || sample.robots().size() > limits::kMaxViewRobots ||
        sample.obstacles().size() > limits::kMaxViewObstacles || sample.threats().size() > limits::kMaxViewThreats) {
      if (refused_views_++ < 10) {
        spdlog::warn("view for robot {} at step {} ({} robots, {} obstacles, {} threats) refused: not this robot's "
                     "or beyond the accepted sizes", sample.robot_id(), sample.step(), sample.robots().size(),
                     sample.obstacles().size(), sample.threats().size());
      }
      continue;
    }
    if (session_.state() == dds::AgentSession::State::Refused) return;
    from_wire_into(sample, view_);
    const SensorView& view = view_;
    ++views_;
    if (session_.view_arrived()) {
      spdlog::info("first view: step {}, at ({:.3f}, {:.3f})", view.step, view.self.x, view.self.y);
      // The controller plans with its own R_s and V_max, the world senses and
      // clamps with the scenario's: with two values of one quantity, refuse.
      const std::string why = agent::disagreement_with_world(config_.params, sample.sensing_range(), sample.max_speed());
      if (!why.empty()) {
        spdlog::error("refusing to run: the parameters and the world disagree: {}; make them equal", why);
        session_.refuse();
        return;
      }
      if (const std::string big = agent::arena_map_too_large(config_.params, config_.method, view.arena.width, view.arena.height);
          !big.empty()) {
        spdlog::error("refusing to run: {}", big);
        session_.refuse();
        return;
      }
    }
    if (recorder_) recorder_->record(view);
    wire::Command answer = to_wire(controller_->step(view));
    cmd_writer_->write(&answer);
    last_answer_ = answer;
    if (debug_writer_ && view.step % config_.debug_every == 0) {
      const agent::DebugSnapshot snapshot = controller_->debug();
      const auto cells = static_cast<std::size_t>(snapshot.width) * static_cast<std::size_t>(snapshot.height);
      if (cells > limits::kMaxMapCells && !frame_too_large_logged_) {
        spdlog::warn("map of {} cells: larger than a debug frame may be ({}), not published", cells,
                     limits::kMaxMapCells);
        frame_too_large_logged_ = true;
      }
      if (snapshot.width > 0 && cells <= limits::kMaxMapCells) {
        wire::DebugFrame frame = to_wire(config_.id, view.step, snapshot);
        debug_writer_->write(&frame);
        ++frames_written_;
      }
    }
  }
}

void AgentNode::on_subscription_matched(fdds::DataReader* reader, const fdds::SubscriptionMatchedStatus& status) {
  if (status.current_count > 0) {
    if (const auto away = session_.world_matched()) {
      spdlog::warn("the world is back after {:.1f} s away", away->count());
    }
    spdlog::debug("sensor topic matched the world");
    return;
  }
  if (!session_.world_left()) return;
  // The world is gone. An end marker it sent may still wait in the reader
  // (discovery runs on another thread than data): answer what is left first.
  {
    std::lock_guard step_lock(step_mutex_);
    answer_views(reader);
  }
  if (config_.world_grace_s > 0.0 && session_.world_left()) {
    // A cut link looks like a dead world once the lease runs out: wait for it.
    spdlog::warn("the world is unheard: waiting up to {:.1f} s for it to come back", config_.world_grace_s);
    session_.world_absent();
    return;
  }
  if (session_.world_lost()) spdlog::error("the world vanished before the end of the run");
}

}  // namespace shoal::agent_app
