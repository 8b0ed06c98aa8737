#include "harness_observer.hpp"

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

class Observer : public fdds::DataReaderListener {
 public:
  void on_data_available(fdds::DataReader* reader) override {
    Sample s;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (s.step() == -2) {
        finish(0);
      } else {
        ++states_;
      }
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
    std::unique_lock lock(mutex_);
    while (!code_ && !stop) changed_.wait_for(lock, std::chrono::milliseconds(200));
    return code_.value_or(130);
  }
  long states() const { return states_; }

 private:
  void finish(int code) {
    std::lock_guard lock(mutex_);
    if (!code_) code_ = code;
    changed_.notify_all();
  }
  long states_ = 0;  // written on the one receive thread of the one reader
  std::mutex mutex_;
  std::condition_variable changed_;
  bool world_seen_ = false;
  std::optional<int> code_;
};

}  // namespace

int run_observer(const ParticipantConfig& config, const std::atomic<bool>& stop) {
  Observer observer;
  int code = 0;
  {
    HarnessParticipant p(config);
    p.reader(p.topic(kStateTopic), kRecordReader, &observer);
    code = observer.run(stop);
  }
  spdlog::info("observer: {} states, exit {}", observer.states(), code);
  return code;
}

}  // namespace shoal_harness
