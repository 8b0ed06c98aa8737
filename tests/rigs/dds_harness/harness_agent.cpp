#include "harness_agent.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <spdlog/spdlog.h>

#include "harness.h"

namespace shoal_harness {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr std::size_t kSampleHeader = 20;

class Agent : public fdds::DataReaderListener {
 public:
  Agent(std::uint32_t id, std::size_t cmd_bytes) {
    answer_.id(id);
    answer_.payload().resize(cmd_bytes > kSampleHeader ? cmd_bytes - kSampleHeader : 0);
  }
  void attach(fdds::DataWriter* cmd) { cmd_ = cmd; }

  void on_data_available(fdds::DataReader* reader) override {
    std::lock_guard step_lock(step_mutex_);
    Sample s;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (s.step() == -2) {
        finish(0);
        return;
      }
      if (s.step() < answer_.step()) continue;  // older than what was answered
      if (s.step() > answer_.step() || !answered_) {
        answer_.step(s.step());
        answered_ = true;
        mark_started();
      }
      cmd_->write(&answer_);  // a repeated view gets the same answer again
    }
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    std::lock_guard lock(mutex_);
    if (s.current_count > 0) {
      world_seen_ = true;
    } else if (world_seen_ && !code_) {
      code_ = 1;
      changed_.notify_all();
    }
  }

  int run(const std::atomic<bool>& stop) {
    Sample hello;
    hello.id(answer_.id());
    hello.step(-1);
    std::unique_lock lock(mutex_);
    while (!code_ && !stop) {
      if (!started_) {
        lock.unlock();
        cmd_->write(&hello);
        lock.lock();
      }
      changed_.wait_for(lock, std::chrono::milliseconds(200));
    }
    return code_.value_or(130);
  }

 private:
  void finish(int code) {
    std::lock_guard lock(mutex_);
    if (!code_) code_ = code;
    changed_.notify_all();
  }
  void mark_started() {
    std::lock_guard lock(mutex_);
    started_ = true;
  }

  std::mutex step_mutex_;
  Sample answer_;
  bool answered_ = false;
  fdds::DataWriter* cmd_ = nullptr;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool started_ = false;
  bool world_seen_ = false;
  std::optional<int> code_;
};

}  // namespace

int run_agent(const AgentConfig& c, const std::atomic<bool>& stop) {
  Agent agent(c.id, c.cmd_bytes);
  int code = 0;
  {
    HarnessParticipant p(c.participant);
    agent.attach(p.writer(p.topic(command_topic(c.id)), kControlWriter));
    p.reader(p.topic(sensor_topic(c.id)), kControlReader, &agent);
    code = agent.run(stop);
  }
  spdlog::info("agent {} exits with {}", c.id, code);
  return code;
}

}  // namespace shoal_harness
