#include "fault_node.hpp"

#include <chrono>

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <shoal/wire/commandPubSubTypes.h>
#include <shoal/wire/debug_framePubSubTypes.h>
#include <shoal/wire/sensor_viewPubSubTypes.h>
#include <spdlog/spdlog.h>

#include "shoal/agent/params_io.hpp"
#include "shoal/agent_app/convert.hpp"
#include "shoal/dds/writer_match.hpp"
#include "shoal/contract/topics.hpp"
#include "shoal/dds/exit_codes.hpp"
#include "shoal/dds/qos_profiles.hpp"

namespace shoal::fault_agent {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr auto kHelloPeriod = std::chrono::milliseconds(200);

}  // namespace

FaultNode::FaultNode(FaultConfig config, const dds::ParticipantOptions& participant)
    : config_(std::move(config)),
      controller_(agent::make_controller(agent::Method::Shoal, config_.params)) {
  participant_ = std::make_unique<dds::Participant>(participant);
  auto* sensor = participant_->topic<wire::SensorViewPubSubType>(topics::sensor(config_.id));
  auto* cmd = participant_->topic<wire::CommandPubSubType>(topics::command(config_.id));
  cmd_writer_ = participant_->create_writer(cmd, dds::profiles::kControlWriter);
  sensor_reader_ = participant_->create_reader(sensor, dds::profiles::kControlReader, this);
  if (config_.forged_frames) {
    auto* debug = participant_->topic<wire::DebugFramePubSubType>(topics::debug(config_.id));
    debug_writer_ = participant_->create_writer(debug, dds::profiles::kRecordWriter);
  }
}

void FaultNode::write_forged_frames(std::int64_t step) {
  const agent::DebugSnapshot snapshot = controller_->debug();
  if (snapshot.width > 0) {
    wire::DebugFrame honest = agent_app::to_wire(config_.id, step, snapshot);
    debug_writer_->write(&honest);
  }
  wire::DebugFrame forged;  // another robot's landscape, marker values
  forged.robot_id(config_.other_robot);
  forged.step(step);
  forged.width(4);
  forged.height(4);
  forged.cell_size(1.0);
  forged.activity(std::vector<double>(16, 777.0));
  debug_writer_->write(&forged);
  wire::DebugFrame huge = forged;  // its own id, a map far beyond any arena, 16 values
  huge.robot_id(config_.id);
  huge.width(65536);
  huge.height(65536);
  debug_writer_->write(&huge);
}

FaultNode::~FaultNode() {
  if (sensor_reader_) sensor_reader_->set_listener(nullptr);
  participant_.reset();
}

void FaultNode::stop() { session_.interrupt(); }

int FaultNode::run() {
  // The hello of shoal-agent with the proposed method and these parameters,
  // so the world sees nothing unusual before the first view.
  wire::Command announce = agent_app::hello(config_.id, "shoal", agent::params_sha256(config_.params),
                                            config_.params.sensing_range, config_.params.max_speed);
  session_.wait_for_first_view(std::chrono::duration<double>(config_.start_timeout_s), kHelloPeriod,
                               [&] { cmd_writer_->write(&announce); });
  if (session_.state() == dds::AgentSession::State::StartTimedOut) {
    spdlog::error("no view within {:.1f} s{}", config_.start_timeout_s,
                  session_.world_seen() ? " (the world is there)" : " (no world on this robot's sensor topic)");
  }
  const int code = session_.wait_until_over();
  // as shoal-agent: a short run can end before the observer's debug reader matched
  if (debug_writer_ && !dds::wait_for_reader(*debug_writer_, std::chrono::seconds(5))) {
    spdlog::warn("no observer ever matched this robot's debug topic");
  }
  if (debug_writer_ && debug_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0)) !=
                           ReturnCode_t::RETCODE_OK) {
    spdlog::warn("not every debug frame was acknowledged");
  }
  std::lock_guard step_lock(step_mutex_);
  spdlog::info("fault agent {} done after {} views, {} answered with a fault (exit {})", config_.id, views_, faulty_,
               code);
  return code;
}

void FaultNode::on_data_available(fdds::DataReader* reader) {
  std::lock_guard step_lock(step_mutex_);
  wire::SensorView sample;
  fdds::SampleInfo info;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (sample.kind() == wire::VIEW_END) {
      spdlog::info("end of run at step {}: {}", sample.step(), sample.end_reason());
      session_.end_marker_arrived();
      return;
    }
    if (answered_step_ >= 0 && sample.step() == answered_step_) {
      for (wire::Command& c : last_answers_) cmd_writer_->write(&c);
      continue;
    }
    if (sample.step() < answered_step_) continue;  // older than the one answered
    const SensorView view = agent_app::from_wire(sample);
    ++views_;
    if (session_.view_arrived()) {
      spdlog::info("first view: step {}, at ({:.3f}, {:.3f})", view.step, view.self.x, view.self.y);
    }
    answered_step_ = view.step;
    if (config_.impostor) {
      last_answers_ = {impostor_answer(config_.id, view.step, config_.params.max_speed)};
      cmd_writer_->write(&last_answers_.front());
      continue;
    }
    // The controller runs on every view, so its state is the honest agent's.
    const Command honest = controller_->step(view);
    if (debug_writer_ && view.step % config_.forged_every == 0) write_forged_frames(view.step);
    const std::optional<Fault> fault = fault_at(view.step, config_.faults, config_.every, config_.from_step);
    if (fault) {
      ++faulty_;
      spdlog::debug("step {}: {}", view.step, to_string(*fault));
    }
    last_answers_ = answers(honest, fault, config_.params.max_speed, config_.other_robot);
    for (wire::Command& c : last_answers_) {
      if (!cmd_writer_->write(&c)) {
        spdlog::warn("step {}: the writer refused a {} command", view.step, fault ? to_string(*fault) : "honest");
      }
    }
  }
}

void FaultNode::on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) {
  if (status.current_count > 0) {
    session_.world_matched();
    return;
  }
  if (session_.world_left() && session_.world_lost()) spdlog::error("the world vanished before the end of the run");
}

}  // namespace shoal::fault_agent
