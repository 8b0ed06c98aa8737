#include "harness_world.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "harness.h"

namespace shoal_harness {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;
using Seconds = std::chrono::duration<double>;

constexpr std::size_t kSampleHeader = 20;  // id, padding, step, sequence length (CDR)

/// What the world has heard from its agents (filled on DDS threads).
class Inbox {
 public:
  explicit Inbox(std::size_t n) : hello_(n, false), matched_(n, false), answered_(n, -1) {}

  void hello(std::size_t i) {
    std::lock_guard lock(mutex_);
    hello_[i] = true;
    changed_.notify_all();
  }
  void matched(std::size_t i, bool m) {
    std::lock_guard lock(mutex_);
    matched_[i] = m;
    changed_.notify_all();
  }
  void answer(std::size_t i, std::int64_t step) {
    std::lock_guard lock(mutex_);
    if (step != expected_ || answered_[i] == step) return;
    answered_[i] = step;
    if (--missing_ == 0) changed_.notify_all();
  }
  bool wait_ready(Clock::time_point deadline, const std::atomic<bool>& stop) {
    std::unique_lock lock(mutex_);
    const auto ready = [&] {
      for (std::size_t i = 0; i < hello_.size(); ++i)
        if (!hello_[i] || !matched_[i]) return false;
      return true;
    };
    while (!ready() && !stop && Clock::now() < deadline) {
      changed_.wait_until(lock, std::min(deadline, Clock::now() + std::chrono::milliseconds(100)));
    }
    return ready();
  }
  /// "agent I: no hello / sensor reader not matched" for every agent not ready.
  std::string not_ready(std::uint32_t first_id) const {
    std::lock_guard lock(mutex_);
    std::string out;
    std::size_t count = 0;
    for (std::size_t i = 0; i < hello_.size(); ++i) {
      if (hello_[i] && matched_[i]) continue;
      ++count;
      if (count <= 20) {
        out += ' ';
        out += std::to_string(first_id + i);
        out += hello_[i] ? "(unmatched)" : matched_[i] ? "(no hello)" : "(neither)";
      }
    }
    return std::to_string(count) + " agent(s) not ready:" + out;
  }
  void expect(std::int64_t step) {
    std::lock_guard lock(mutex_);
    expected_ = step;
    missing_ = answered_.size();
  }
  bool wait_answers(Clock::time_point deadline) {
    std::unique_lock lock(mutex_);
    return changed_.wait_until(lock, deadline, [&] { return missing_ == 0; });
  }
  std::vector<std::size_t> missing() const {
    std::lock_guard lock(mutex_);
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < answered_.size(); ++i)
      if (answered_[i] != expected_) out.push_back(i);
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<bool> hello_, matched_;
  std::vector<std::int64_t> answered_;
  std::int64_t expected_ = -1;
  std::size_t missing_ = 0;
};

class AgentLink : public fdds::DataReaderListener, public fdds::DataWriterListener {
 public:
  AgentLink(std::size_t index, Inbox& inbox) : index_(index), inbox_(inbox) {}
  void on_data_available(fdds::DataReader* reader) override {
    Sample s;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (s.step() == -1) {
        inbox_.hello(index_);
      } else {
        inbox_.answer(index_, s.step());
      }
    }
  }
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    inbox_.matched(index_, s.current_count > 0);
  }

 private:
  std::size_t index_;
  Inbox& inbox_;
};

double epoch_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

int run_world(const WorldConfig& c, const std::atomic<bool>& stop) {
  const double started_epoch = epoch_s();
  const std::size_t n = c.agents;
  Inbox inbox(n);
  std::vector<std::unique_ptr<AgentLink>> links;
  for (std::size_t i = 0; i < n; ++i) links.push_back(std::make_unique<AgentLink>(i, inbox));
  std::vector<fdds::DataWriter*> sensors;
  fdds::DataWriter* state = nullptr;
  int code = 0;
  nlohmann::ordered_json report;
  {
    HarnessParticipant p(c.participant);
    if (c.state_bytes > 0) state = p.writer(p.topic(kStateTopic), kRecordWriter);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t id = c.first_id + static_cast<std::uint32_t>(i);
      sensors.push_back(p.writer(p.topic(sensor_topic(id)), kControlWriter, links[i].get()));
      p.reader(p.topic(command_topic(id)), kControlReader, links[i].get());
    }
    const auto begin = Clock::now();
    const bool ready = inbox.wait_ready(begin + std::chrono::duration_cast<Clock::duration>(Seconds(c.start_timeout_s)), stop);
    const double ready_epoch = epoch_s();
    const double start_wait = Seconds(Clock::now() - begin).count();
    spdlog::info("{} agents ready: {} after {:.2f} s", n, ready, start_wait);
    if (!ready) spdlog::error("start timeout: {}", inbox.not_ready(c.first_id));

    Sample view;
    view.payload().resize(c.view_bytes > kSampleHeader ? c.view_bytes - kSampleHeader : 0);
    Sample st;
    st.payload().resize(c.state_bytes > kSampleHeader ? c.state_bytes - kSampleHeader : 0);
    std::int64_t steps = 0, resends = 0;
    const auto run_begin = Clock::now();
    if (!ready) code = stop ? 130 : 1;
    // shoal's resend policy (world_loop.cpp, c06b5a0): resend every twice the
    // last step that needed no resend, within [--resend-after, 0.5 s].
    const auto first_resend = std::chrono::duration_cast<Clock::duration>(Seconds(c.resend_after_s));
    const auto max_resend = std::max(first_resend, std::chrono::duration_cast<Clock::duration>(Seconds(0.5)));
    Clock::duration clean_step{};
    const auto step_timeout = std::chrono::duration_cast<Clock::duration>(Seconds(c.step_timeout_s));
    for (std::int64_t k = 0; code == 0 && k < c.steps; ++k) {
      if (stop) {
        code = 130;
        break;
      }
      const auto step_begin = Clock::now();
      inbox.expect(k);
      view.step(k);
      for (std::size_t i = 0; i < n; ++i) {
        view.id(c.first_id + static_cast<std::uint32_t>(i));
        sensors[i]->write(&view);
      }
      const auto deadline = step_begin + step_timeout;
      const auto resend_after = std::clamp(2 * clean_step, first_resend, max_resend);
      const std::int64_t resends_before = resends;
      for (;;) {
        const auto wake = c.resend_after_s > 0 ? std::min(deadline, Clock::now() + resend_after) : deadline;
        if (inbox.wait_answers(wake)) break;
        if (Clock::now() >= deadline || stop) {
          spdlog::error("step {}: {} agent(s) did not answer", k, inbox.missing().size());
          code = stop ? 130 : 1;
          break;
        }
        for (std::size_t i : inbox.missing()) {
          view.id(c.first_id + static_cast<std::uint32_t>(i));
          sensors[i]->write(&view);
          ++resends;
        }
      }
      if (code != 0) break;
      if (state) {
        st.step(k);
        state->write(&st);
      }
      ++steps;
      if (resends == resends_before) clean_step = Clock::now() - step_begin;
    }
    const double wall = Seconds(Clock::now() - run_begin).count();
    // End markers, sent a few times: with best-effort samples one may be lost.
    Sample end;
    end.step(-2);
    for (int round = 0; round < 3; ++round) {
      for (std::size_t i = 0; i < n; ++i) {
        end.id(c.first_id + static_cast<std::uint32_t>(i));
        sensors[i]->write(&end);
      }
      if (state && round == 0) state->write(&end);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (state) state->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
    report["agents"] = n;
    report["transport"] = c.participant.transport;
    report["view_bytes"] = c.view_bytes;
    report["state_bytes"] = c.state_bytes;
    report["resend_after_s"] = c.resend_after_s;
    report["started"] = ready;
    report["started_epoch_s"] = started_epoch;
    report["ready_epoch_s"] = ready_epoch;
    report["start_wait_s"] = start_wait;
    report["steps"] = steps;
    report["run_wall_s"] = wall;
    report["steps_per_s"] = wall > 0 ? static_cast<double>(steps) / wall : 0.0;
    report["resends"] = resends;
    report["exit"] = code;
    spdlog::info("{} steps in {:.3f} s = {:.0f} steps/s ({} resends)", steps, wall,
                 wall > 0 ? static_cast<double>(steps) / wall : 0.0, resends);
  }  // participant deleted before the listeners
  if (c.out_json.empty()) {
    std::cout << report.dump() << '\n';
  } else {
    std::ofstream out(c.out_json);
    out << report.dump(2) << '\n';
    if (!out) {
      spdlog::error("cannot write {}", c.out_json);
      return 1;
    }
  }
  return code;
}

}  // namespace shoal_harness
