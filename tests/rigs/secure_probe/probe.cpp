#include "probe.hpp"

#include "security_properties.hpp"
#include "topic_typing.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

namespace shoal::probe {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using Clock = std::chrono::steady_clock;

namespace {

// Every participant this process made (with --retry-after there are several): they discover each
// other, and what they see of each other is not "remote".
class LocalParticipants {
 public:
  static LocalParticipants& instance() {
    static LocalParticipants registry;
    return registry;
  }
  void add(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
    const std::lock_guard lock(mutex_);
    prefixes_.push_back(prefix);
  }
  bool contains(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const {
    const std::lock_guard lock(mutex_);
    return std::find(prefixes_.begin(), prefixes_.end(), prefix) != prefixes_.end();
  }

 private:
  mutable std::mutex mutex_;
  std::vector<eprosima::fastrtps::rtps::GuidPrefix_t> prefixes_;
};

class ParticipantWatch : public dds::DomainParticipantListener {
 public:
  void on_participant_discovery(dds::DomainParticipant*, ParticipantDiscoveryInfo&& info) override {
    if (info.status != ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    const std::lock_guard lock(mutex_);
    peers_.emplace_back(info.info.m_guid.guidPrefix, info.info.m_participantName.to_string());
  }

  void onParticipantAuthentication(dds::DomainParticipant*, ParticipantAuthenticationInfo&& info) override {
    const std::lock_guard lock(mutex_);
    if (info.status == ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
      ++authorized_;
    } else {
      ++unauthorized_;
    }
  }

  // Fast DDS reports the participant's own endpoints here too: only other processes' count.
  void on_publisher_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    const std::lock_guard lock(mutex_);
    remote_writers_.emplace_back(info.info.guid().guidPrefix, info.info.topicName().to_string());
  }

  void on_subscriber_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
    const std::lock_guard lock(mutex_);
    remote_readers_.emplace_back(info.info.guid().guidPrefix, info.info.topicName().to_string());
  }

  void fill(ProbeReport& report) const {
    const std::lock_guard lock(mutex_);
    // Filtered here, not when discovered: a participant's final GUID (derived from its
    // certificate under DDS-Security) is known only once it exists.
    const auto& local = LocalParticipants::instance();
    report.peers.clear();
    for (const auto& [prefix, name] : peers_) {
      if (!local.contains(prefix)) report.peers.push_back(name);
    }
    report.participants_discovered = static_cast<int>(report.peers.size());
    report.authorized = authorized_;
    report.unauthorized = unauthorized_;
    auto remote_topics = [&](const std::vector<std::pair<GuidPrefix, std::string>>& seen) {
      std::set<std::string> topics;
      for (const auto& [prefix, topic] : seen) {
        if (!local.contains(prefix)) topics.insert(topic);
      }
      return std::vector<std::string>(topics.begin(), topics.end());
    };
    report.remote_writer_topics = remote_topics(remote_writers_);
    report.remote_reader_topics = remote_topics(remote_readers_);
  }

 private:
  mutable std::mutex mutex_;
  using GuidPrefix = eprosima::fastrtps::rtps::GuidPrefix_t;
  std::vector<std::pair<GuidPrefix, std::string>> peers_;
  int authorized_ = 0;
  int unauthorized_ = 0;
  std::vector<std::pair<GuidPrefix, std::string>> remote_writers_;
  std::vector<std::pair<GuidPrefix, std::string>> remote_readers_;
};

// Counters shared by reader and writer watches; written from Fast DDS threads.
struct EndpointCounters {
  std::atomic<int> matched_now{0};
  std::atomic<int> matched_max{0};
  std::atomic<int> incompatible_qos{0};
  std::atomic<std::uint64_t> samples{0};
  std::atomic<std::uint64_t> marker_samples{0};

  void matched(int current) {
    matched_now = current;
    int prev = matched_max.load();
    while (current > prev && !matched_max.compare_exchange_weak(prev, current)) {
    }
  }
};

class ReaderWatch : public dds::DataReaderListener {
 public:
  explicit ReaderWatch(std::string marker) : marker_(std::move(marker)) {}

  void on_data_available(dds::DataReader* reader) override {
    RawSample sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++counters.samples;
      if (marker_.empty() || std::search(sample.begin(), sample.end(), marker_.begin(), marker_.end()) != sample.end()) {
        ++counters.marker_samples;
      }
    }
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& status) override {
    counters.matched(status.current_count);
  }
  void on_requested_incompatible_qos(dds::DataReader*, const dds::RequestedIncompatibleQosStatus& status) override {
    counters.incompatible_qos = status.total_count;
  }

  EndpointCounters counters;

 private:
  std::string marker_;
};

class WriterWatch : public dds::DataWriterListener {
 public:
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& status) override {
    counters.matched(status.current_count);
  }
  void on_offered_incompatible_qos(dds::DataWriter*, const dds::OfferedIncompatibleQosStatus& status) override {
    counters.incompatible_qos = status.total_count;
  }

  EndpointCounters counters;
};

// A reader that accepts whatever any writer offers (every requested QoS at its weakest).
dds::DataReaderQos accepting_reader_qos(dds::Subscriber* subscriber) {
  dds::DataReaderQos qos = subscriber->get_default_datareader_qos();
  qos.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  return qos;
}

// A writer that satisfies whatever any reader requests (every offered QoS at its strongest).
dds::DataWriterQos offering_writer_qos(dds::Publisher* publisher, std::chrono::milliseconds write_period) {
  dds::DataWriterQos qos = publisher->get_default_datawriter_qos();
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.deadline().period = eprosima::fastrtps::Duration_t(0, 1000000);  // 1 ms: shorter than any request
  qos.liveliness().kind = dds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = eprosima::fastrtps::Duration_t(0.1 + 4.0 * write_period.count() / 1000.0);
  qos.liveliness().announcement_period = eprosima::fastrtps::Duration_t(write_period.count() / 1000.0);
  return qos;
}

struct Endpoints {
  struct Reader {
    std::string topic;
    std::string type_name;
    std::unique_ptr<ReaderWatch> watch;
    dds::DataReader* reader = nullptr;
  };
  struct Writer {
    std::string topic;
    TopicTyping typing;
    std::unique_ptr<WriterWatch> watch;
    dds::DataWriter* writer = nullptr;
  };
  std::vector<Reader> readers;
  std::vector<Writer> writers;
};

// One participant's lifetime: create it and the endpoints, exercise them, count.
class Session {
 public:
  Session(const ProbeOptions& options, const std::atomic<bool>& stop) : options_(options), stop_(stop) {}
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  ~Session() {
    if (participant_ != nullptr) {
      participant_->delete_contained_entities();
      dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    }
  }

  /// Creates the participant and the endpoints; false when the participant is refused.
  bool start(ProbeReport& report) {
    if (!create_participant(report)) return false;
    create_endpoints();
    return true;
  }

  /// Writes and watches until `until`, or until the stop condition has held for the linger time
  /// (then true), or `stop`.
  bool exercise(Clock::time_point until) {
    auto deadline = until;
    auto next_write = Clock::now();
    bool lingering = false;
    while (!stop_ && Clock::now() < deadline) {
      if (Clock::now() >= next_write) {
        for (auto& w : endpoints_.writers) {
          if (w.writer != nullptr && w.writer->write(&w.typing.sample)) ++w.watch->counters.samples;
        }
        next_write += options_.write_period;
      }
      if (!lingering && stop_condition_holds()) {
        // Keep writing a little longer, so the peers see this side's samples too.
        lingering = true;
        deadline = std::min(deadline, Clock::now() + options_.linger);
      }
      std::this_thread::sleep_for(std::min<Clock::duration>(std::chrono::milliseconds(5), next_write - Clock::now()));
    }
    return lingering;
  }

  /// Adds this session's observations to `report` (the first session fills the endpoint list).
  void add_to(ProbeReport& report) const {
    participant_watch_.fill(report);
    const bool first = report.readers.empty() && report.writers.empty();
    for (std::size_t i = 0; i < endpoints_.readers.size(); ++i) {
      const auto& r = endpoints_.readers[i];
      if (first) report.readers.push_back({r.topic, r.type_name, r.reader != nullptr, 0, 0, 0, 0});
      add(report.readers[i], r.reader != nullptr, r.watch->counters);
    }
    for (std::size_t i = 0; i < endpoints_.writers.size(); ++i) {
      const auto& w = endpoints_.writers[i];
      if (first) report.writers.push_back({w.topic, w.typing.type_name, w.writer != nullptr, 0, 0, 0, 0});
      add(report.writers[i], w.writer != nullptr, w.watch->counters);
    }
  }

 private:
  bool create_participant(ProbeReport& report) {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    dds::DomainParticipantQos qos = factory->get_default_participant_qos();
    qos.name(options_.participant_name);
    if (options_.security) {
      qos.properties(security_properties(*options_.security, options_.access_control));
    }
    // Mask none: with data_on_readers enabled here, on_data_on_readers would replace the readers'
    // on_data_available. Discovery and authentication callbacks arrive regardless of the mask.
    participant_ = factory->create_participant(options_.domain, qos, &participant_watch_, dds::StatusMask::none());
    if (participant_ != nullptr) LocalParticipants::instance().add(participant_->guid().guidPrefix);
    report.participant_created = participant_ != nullptr;
    if (participant_ == nullptr) {
      report.error = "Fast DDS could not create the participant";
      if (options_.security) {
        report.diagnosis = security::diagnose_security_files(*options_.security, options_.domain);
        spdlog::error("{}: {}\n{}", options_.participant_name, report.error, security::format_findings(report.diagnosis));
      } else {
        spdlog::error("{}: {}", options_.participant_name, report.error);
      }
      return false;
    }
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    return true;
  }

  dds::Topic* topic(const std::string& name, const TopicTyping& typing) {
    if (auto it = topics_.find(name); it != topics_.end()) return it->second;
    if (!types_.contains(typing.type_name)) {
      dds::TypeSupport type(new RawPayloadType(typing.type_name, typing.keyed, kMaxPayload));
      if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
        spdlog::warn("cannot register type {}", typing.type_name);
      }
      types_.emplace(typing.type_name, type);
    }
    dds::Topic* t = participant_->create_topic(name, typing.type_name, dds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) spdlog::warn("cannot create topic {}", name);
    topics_.emplace(name, t);
    return t;
  }

  void create_endpoints() {
    const std::string marker = options_.marker ? *options_.marker : options_.payload;
    for (const auto& name : options_.read_topics) {
      const TopicTyping typing = typing_for(name, options_);
      Endpoints::Reader r{name, typing.type_name, std::make_unique<ReaderWatch>(marker), nullptr};
      if (dds::Topic* t = topic(name, typing)) {
        r.reader = subscriber_->create_datareader(t, accepting_reader_qos(subscriber_), r.watch.get(),
                                                  dds::StatusMask::all());
      }
      spdlog::info("reader on {} ({}): {}", name, typing.type_name, r.reader != nullptr ? "created" : "refused");
      endpoints_.readers.push_back(std::move(r));
    }
    for (const auto& name : options_.write_topics) {
      Endpoints::Writer w{name, typing_for(name, options_), std::make_unique<WriterWatch>(), nullptr};
      if (dds::Topic* t = topic(name, w.typing)) {
        w.writer = publisher_->create_datawriter(t, offering_writer_qos(publisher_, options_.write_period),
                                                 w.watch.get(), dds::StatusMask::all());
      }
      spdlog::info("writer on {} ({}): {}", name, w.typing.type_name, w.writer != nullptr ? "created" : "refused");
      endpoints_.writers.push_back(std::move(w));
    }
  }

  bool stop_condition_holds() const {
    if (options_.stop_when == StopWhen::never) return false;
    bool any = false;
    for (const auto& r : endpoints_.readers) {
      if (r.reader == nullptr) continue;
      any = true;
      if (r.watch->counters.matched_max == 0) return false;
      if (options_.stop_when == StopWhen::received && r.watch->counters.marker_samples == 0) return false;
    }
    for (const auto& w : endpoints_.writers) {
      if (w.writer == nullptr) continue;
      any = true;
      if (w.watch->counters.matched_max == 0) return false;
    }
    return any;
  }

  static void add(EndpointReport& e, bool created, const EndpointCounters& c) {
    e.created = created;
    e.matched_max = std::max(e.matched_max, c.matched_max.load());
    e.incompatible_qos += c.incompatible_qos;
    e.samples += c.samples;
    e.marker_samples += c.marker_samples;
  }

  static constexpr std::uint32_t kMaxPayload = 64 * 1024;

  const ProbeOptions& options_;
  const std::atomic<bool>& stop_;
  ParticipantWatch participant_watch_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, dds::TypeSupport> types_;
  std::map<std::string, dds::Topic*> topics_;
  Endpoints endpoints_;
};

}  // namespace

struct ProbeRun::Sessions {
  std::vector<std::unique_ptr<Session>> all;  // oldest first; none deleted before the end
};

ProbeRun::ProbeRun(const ProbeOptions& options, const std::atomic<bool>& stop)
    : options_(options), stop_(stop), sessions_(std::make_unique<Sessions>()) {}

ProbeRun::~ProbeRun() {
  // Newest first: the participants that matched last are the likeliest to be busy.
  while (!sessions_->all.empty()) sessions_->all.pop_back();
}

ProbeReport ProbeRun::run() {
  const auto start = Clock::now();
  const auto end = start + options_.duration;
  ProbeReport report;
  report.participant_name = options_.participant_name;
  report.domain = options_.domain;
  report.secure = options_.security.has_value();
  report.access_control = report.secure && options_.access_control;
  const bool retry = options_.retry_after.count() > 0 && options_.stop_when != StopWhen::never;
  while (true) {
    ++report.attempts;
    auto& session = *sessions_->all.emplace_back(std::make_unique<Session>(options_, stop_));
    if (!session.start(report)) break;  // refused: a new participant would be refused too
    const bool last = !retry || (options_.max_participants > 0 && report.attempts >= options_.max_participants);
    const auto until = last ? end : std::min(end, Clock::now() + options_.retry_after);
    if (session.exercise(until) || stop_ || Clock::now() >= end || last) break;
    // Fast DDS 2.9.1 can leave one pair of secure participants unauthenticated for good when many
    // start together (a discovery data race fixed upstream in 2.10+, eProsima/Fast-DDS#4188). A
    // new participant has a new GUID and handshakes afresh. The old one is kept, not deleted:
    // deleting a secure participant mid-handshake can deadlock 2.9.1, and whatever it still
    // receives is counted at the end.
    spdlog::warn("{}: stop condition not met after {:.1f} s: adding a new participant (attempt {})",
                 options_.participant_name, std::chrono::duration<double>(options_.retry_after).count(),
                 report.attempts + 1);
  }
  for (const auto& session : sessions_->all) session->add_to(report);
  report.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace shoal::probe
