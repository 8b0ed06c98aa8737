#include "world_bus.hpp"

#include <algorithm>
#include <thread>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <shoal/wire/commandPubSubTypes.h>
#include <shoal/wire/runPubSubTypes.h>
#include <shoal/wire/sensor_viewPubSubTypes.h>
#include <shoal/wire/world_statePubSubTypes.h>
#include <spdlog/spdlog.h>

#include "shoal/contract/topics.hpp"
#include "shoal/dds/qos_profiles.hpp"
#include "shoal/world_app/convert.hpp"

namespace shoal::world_app {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::types::ReturnCode_t;
using Seconds = std::chrono::duration<double>;

Duration_t to_duration(Seconds s) {
  const double clamped = std::max(0.0, s.count());
  const auto sec = static_cast<int32_t>(clamped);
  return Duration_t(sec, static_cast<uint32_t>((clamped - sec) * 1e9));
}

WriterId writer_id(const eprosima::fastrtps::rtps::InstanceHandle_t& handle) {
  WriterId w{};
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = handle.value[static_cast<unsigned>(i)];
  return w;
}

}  // namespace

/// Listens to one robot's cmd reader and sensor writer.
class WorldBus::AgentLink : public fdds::DataReaderListener, public fdds::DataWriterListener {
 public:
  AgentLink(std::size_t index, std::uint32_t id, AgentInbox& inbox, const RevocationWatch* identities)
      : index_(index), id_(id), inbox_(inbox), identities_(identities) {}

  void on_data_available(fdds::DataReader* reader) override {
    // Local sample: receive threads of different transports may call in at once.
    wire::Command sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const WriterId writer = writer_id(info.publication_handle);
      if (identities_ && !identities_->writer_has_subject(index_, writer)) {
        inbox_.refuse_identity(index_, writer);
        continue;
      }
      Admission admission;
      if (sample.kind() == wire::COMMAND_HELLO) {
        if (sample.robot_id() != id_) {
          spdlog::warn("hello on {} names robot {}: ignored", topics::command(id_), sample.robot_id());
          continue;
        }
        spdlog::debug("hello from agent {} ({}, params {})", id_, sample.method(), sample.params_sha256());
        admission = inbox_.post_hello(index_, writer, Hello{sample.method(), sample.params_sha256(), sample.sensing_range(), sample.max_speed()});
      } else {
        admission = inbox_.post_command(index_, writer, from_wire(sample));
      }
      report(admission, writer);
    }
  }

  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) override {
    if (status.current_count_change >= 0) return;
    const WriterId writer = writer_id(status.last_publication_handle);
    const bool owner = inbox_.post_writer_gone(index_, writer);
    spdlog::info("agent {}: its cmd writer {} is gone{}", id_, to_string(writer), owner ? " (it drove the robot)" : "");
  }

  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) override {
    spdlog::debug("sensor topic of agent {}: {} reader(s)", id_, status.current_count);
    inbox_.post_sensor_matched(index_, status.current_count > 0);
  }

 private:
  void report(Admission admission, const WriterId& writer) {
    if (admission == Admission::Claimed) {
      spdlog::debug("agent {}: cmd writer {} owns robot {}", id_, to_string(writer), id_);
    } else if (admission == Admission::FirstRefusal) {
      spdlog::warn("agent {}: refusing cmd writer {}: another writer drives robot {} (one writer per robot id)", id_,
                   to_string(writer), id_);
    }
  }

  std::size_t index_;
  std::uint32_t id_;
  AgentInbox& inbox_;
  const RevocationWatch* identities_;
};

WorldBus::WorldBus(const std::vector<std::uint32_t>& robot_ids, const EnforcedLimits& limits,
                   const dds::ParticipantOptions& participant, AgentInbox& inbox,
                   const RevocationWatch* identities)
    : robot_ids_(robot_ids) {
  // Every view carries them; to_wire() fills every other field of the buffer.
  view_buffer_.sensing_range(limits.sensing_range);
  view_buffer_.max_speed(limits.max_speed);
  participant_ = std::make_unique<dds::Participant>(participant);
  auto* state = participant_->topic<wire::WorldStatePubSubType>(topics::kWorldState);
  auto* run = participant_->topic<wire::RunInfoPubSubType>(topics::kRunInfo);
  auto* end = participant_->topic<wire::RunEndPubSubType>(topics::kRunEnd);
  state_writer_ = participant_->create_writer(state, dds::profiles::kRecordWriter);
  run_writer_ = participant_->create_writer(run, dds::profiles::kRecordWriter);
  end_writer_ = participant_->create_writer(end, dds::profiles::kRecordWriter);
  for (std::size_t i = 0; i < robot_ids_.size(); ++i) {
    const std::uint32_t id = robot_ids_[i];
    links_.push_back(std::make_unique<AgentLink>(i, id, inbox, identities));
    auto* sensor = participant_->topic<wire::SensorViewPubSubType>(topics::sensor(id));
    auto* cmd = participant_->topic<wire::CommandPubSubType>(topics::command(id));
    sensor_writers_.push_back(participant_->create_writer(sensor, dds::profiles::kControlWriter, links_.back().get()));
    participant_->create_reader(cmd, dds::profiles::kControlReader, links_.back().get());
  }
}

WorldBus::~WorldBus() { participant_.reset(); }

void WorldBus::publish_view(std::size_t index, const SensorView& view) {
  to_wire(view, view_buffer_);
  sensor_writers_[index]->write(&view_buffer_);
}

void WorldBus::publish_end_views(std::int64_t step, const std::string& reason) {
  end_step_ = step;
  end_reason_ = reason;
  for (std::size_t i = 0; i < robot_ids_.size(); ++i) {
    wire::SensorView marker = end_view(robot_ids_[i], step, reason);
    sensor_writers_[i]->write(&marker);
  }
}

void WorldBus::publish_run_info(const RunInfo& info) {
  wire::RunInfo w = to_wire(info);
  run_writer_->write(&w);
}

void WorldBus::publish_state(const WorldState& state) {
  wire::WorldState w = to_wire(state);
  state_writer_->write(&w);
}

void WorldBus::publish_run_end(const RunEnd& end, std::int64_t stale_commands, const std::vector<std::uint32_t>& lost,
                               bool started) {
  wire::RunEnd w = to_wire(end, stale_commands, lost, started);
  end_writer_->write(&w);
}

bool WorldBus::linger(std::chrono::duration<double> linger, bool wait_for_observer, const std::atomic<bool>& abort) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(linger);
  // Waits in short slices so that a second signal ends the linger at once.
  const auto acknowledged = [&](fdds::DataWriter* w) {
    for (;;) {
      const Seconds left(deadline - Clock::now());
      if (abort.load() || left.count() <= 0) return false;
      if (w->wait_for_acknowledgments(to_duration(std::min(left, Seconds(0.1)))) == ReturnCode_t::RETCODE_OK) {
        return true;
      }
    }
  };
  bool complete = true;
  // A late observer still gets the run from our history while we linger.
  fdds::PublicationMatchedStatus matched;
  end_writer_->get_publication_matched_status(matched);
  if (matched.current_count == 0 && wait_for_observer) {
    spdlog::info("no observer yet: waiting up to {:.1f} s for one", linger.count());
    while (matched.current_count == 0 && Clock::now() < deadline && !abort.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));  // shutdown only, not the step loop
      end_writer_->get_publication_matched_status(matched);
    }
  }
  if (matched.current_count == 0) {
    spdlog::warn("no observer matched: the run was not recorded");
    complete = false;
  }
  for (auto* w : {run_writer_, state_writer_, end_writer_}) {
    if (matched.current_count > 0 && !acknowledged(w)) {
      spdlog::warn("the observer did not acknowledge all of {}", w->get_topic()->get_name());
      complete = false;
    }
  }
  // Then the agents' end markers (a frozen agent must not cost the observer its
  // wait). Sensor samples may be best-effort, whose acknowledgement means
  // nothing: an agent has its marker once it has left (its reader unmatched),
  // and until then it gets the marker again.
  const auto still_there = [&] {
    std::vector<std::size_t> there;
    for (std::size_t i = 0; i < sensor_writers_.size(); ++i) {
      fdds::PublicationMatchedStatus s;
      sensor_writers_[i]->get_publication_matched_status(s);
      if (s.current_count > 0) there.push_back(i);
    }
    return there;
  };
  std::vector<std::size_t> waiting = still_there();
  while (!waiting.empty() && Clock::now() < deadline && !abort.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // shutdown only, not the step loop
    waiting = still_there();
    for (std::size_t i : waiting) {
      wire::SensorView marker = end_view(robot_ids_[i], end_step_, end_reason_);
      sensor_writers_[i]->write(&marker);
    }
  }
  for (std::size_t i : waiting) {
    spdlog::warn("agent {} did not leave after its end marker", robot_ids_[i]);
    complete = false;
  }
  return complete;
}

}  // namespace shoal::world_app
