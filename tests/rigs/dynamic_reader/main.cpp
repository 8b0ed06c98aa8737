// shoal-dynamic-reader: a DDS subscriber with no compiled shoal types. It
// joins a domain, learns the type of each wanted topic from discovery
// (TypeInformation, then the type lookup service), subscribes with a
// DynamicPubSubType and prints every decoded sample as one JSON line:
//   {"topic": ..., "type": ..., "type_objects": N, "members": [...]}  once per topic
//   {"topic": ..., "sample": {...}}                    each decoded sample
//   {"summary": {"TOPIC": {"writer_seen": B, "announced_type": T, "type_resolved": B,
//                          "samples": N}, ...}}       at the end
// Exit 0: at least --count samples decoded on every topic; 1: not within
// --timeout (the summary says which topic lacked a type or samples); 2: bad
// command line.

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <nlohmann/json.hpp>

#include "dynamic_json.hpp"
#include "type_builder.hpp"
#include "shoal/cli/usage.hpp"
#include "type_discovery.hpp"

namespace shoal::rigs {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace types = eprosima::fastrtps::types;
using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

struct Subscription {
  std::string topic;
  std::string type_name;
  types::DynamicType_ptr type;
  fdds::DataReader* reader = nullptr;
  types::DynamicData* data = nullptr;  ///< reused for every sample
  long samples = 0;
};

fdds::DataReaderQos reader_qos(const OfferedQos& offered) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  // Ask for what the writer offers: more would not match, less would miss
  // the history a transient-local writer keeps for late readers.
  qos.reliability().kind = offered.reliability;
  qos.durability().kind = offered.durability;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 100;
  return qos;
}

class DynamicReader {
 public:
  DynamicReader(int domain, const std::vector<std::string>& topics)
      : discovery_(std::set<std::string>(topics.begin(), topics.end())), topics_(topics) {
    fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
    qos.name("shoal-dynamic-reader");
    // The client side of the type lookup service: ask writers for type objects.
    qos.wire_protocol().builtin.typelookup_config.use_client = true;
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(domain, qos, &discovery_,
                                                                                      fdds::StatusMask::none());
    if (!participant_) throw std::runtime_error("cannot create a participant on domain " + std::to_string(domain));
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (!subscriber_) throw std::runtime_error("cannot create a subscriber");
  }
  ~DynamicReader() {
    for (auto& s : subscriptions_) {
      if (s.data) types::DynamicDataFactory::get_instance()->delete_data(s.data);
    }
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  DynamicReader(const DynamicReader&) = delete;
  DynamicReader& operator=(const DynamicReader&) = delete;

  /// Until every topic has `count` samples, the deadline or a signal.
  bool run(long count, Clock::time_point deadline) {
    auto next_retry = Clock::now() + std::chrono::seconds(1);
    while (!g_stop && Clock::now() < deadline && !done(count)) {
      if (auto found = discovery_.next(Clock::now() + std::chrono::milliseconds(5))) subscribe(*found);
      for (auto& s : subscriptions_) take(s, count);
      if (Clock::now() >= next_retry) {
        discovery_.request_missing(participant_);
        next_retry = Clock::now() + std::chrono::seconds(1);
      }
    }
    return done(count);
  }

  Json summary() const {
    Json j = Json::object();
    const auto announced = discovery_.announced();
    for (const auto& topic : topics_) {
      Json t = {{"writer_seen", discovery_.writer_seen(topic)}, {"announced_type", nullptr}, {"type_resolved", false},
                {"samples", 0}};
      if (auto it = announced.find(topic); it != announced.end()) t["announced_type"] = it->second;
      for (const auto& s : subscriptions_) {
        if (s.topic == topic) t["type_resolved"] = true, t["samples"] = s.samples;
      }
      j[topic] = t;
    }
    return j;
  }

 private:
  bool done(long count) const {
    if (subscriptions_.size() < topics_.size()) return false;
    for (const auto& s : subscriptions_) {
      if (s.samples < count) return false;
    }
    return true;
  }

  void subscribe(const ResolvedTopic& found) {
    const types::DynamicType_ptr type = build_dynamic_type(found);
    if (!type) {
      std::cerr << "dynamic-reader: Fast DDS could not build a DynamicType for " << found.type_name << '\n';
      return;
    }
    // Announce no type information for it: this DynamicType's own TypeObject
    // (rebuilt under the DDS name) need not hash like the writer's, and with
    // both announced Fast DDS matches by those hashes. By name it matches.
    fdds::TypeSupport support(new types::DynamicPubSubType(type));
    support->auto_fill_type_information(false);
    support->auto_fill_type_object(false);
    if (participant_->find_type(found.type_name).empty() && support.register_type(participant_) != types::ReturnCode_t::RETCODE_OK) {
      std::cerr << "dynamic-reader: cannot register type " << found.type_name << '\n';
      return;
    }
    fdds::Topic* topic = participant_->create_topic(found.topic, found.type_name, fdds::TOPIC_QOS_DEFAULT);
    if (!topic) {
      std::cerr << "dynamic-reader: cannot create topic " << found.topic << '\n';
      return;
    }
    Subscription s{found.topic, found.type_name, type};
    s.reader = subscriber_->create_datareader(topic, reader_qos(found.offered));
    s.data = types::DynamicDataFactory::get_instance()->create_data(type);
    if (!s.reader || !s.data) {
      std::cerr << "dynamic-reader: cannot create a reader on " << found.topic << '\n';
      return;
    }
    std::cout << Json{{"topic", found.topic}, {"type", found.type_name}, {"type_objects", found.objects.size()},
                      {"members", describe(type)}}
                     .dump()
              << std::endl;
    subscriptions_.push_back(s);
  }

  void take(Subscription& s, long count) {
    fdds::SampleInfo info;
    while (s.samples < count && s.reader->take_next_sample(s.data, &info) == types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++s.samples;
      std::cout << Json{{"topic", s.topic}, {"sample", to_json(*s.data, s.type)}}.dump() << std::endl;
    }
  }

  TypeDiscovery discovery_;  ///< before participant_: outlives it
  std::vector<std::string> topics_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::vector<Subscription> subscriptions_;
};

int run(int argc, char** argv) {
  CLI::App app{"shoal-dynamic-reader: decode live topics with types learnt from discovery (no compiled types)"};
  int domain = 0;
  std::vector<std::string> topics{"rt/shoal/agent_1/sensor", "rt/shoal/world/state"};
  long count = 3;
  double timeout_s = 60.0;
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 232))->capture_default_str();
  app.add_option("--topic", topics, "DDS topic to decode (repeat for more; replaces the defaults)")
      ->capture_default_str();
  app.add_option("--count", count, "stop once this many samples were decoded on every topic")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  app.add_option("--timeout", timeout_s, "give up after this many seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  if (auto rc = cli::parse(app, argc, argv)) return *rc;

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    DynamicReader reader(domain, topics);
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
    const bool ok = reader.run(count, deadline);
    std::cout << Json{{"summary", reader.summary()}}.dump() << std::endl;
    if (!ok) std::cerr << "dynamic-reader: not every topic decoded " << count << " sample(s) within " << timeout_s << " s\n";
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "dynamic-reader: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace
}  // namespace shoal::rigs

int main(int argc, char** argv) { return shoal::rigs::run(argc, argv); }
