#pragma once
// Finds the types of the wanted topics in discovery: each remote endpoint's
// TypeInformation (XTypes 1.3) names its complete type identifier; the type
// lookup service (getTypes) delivers the TypeObject of it and, asked again
// for what each object refers to, of every type it depends on. Also keeps
// what the first writer of each topic offers, so a reader asks for no more.
//
// It walks the dependencies itself rather than through
// DomainParticipant::register_remote_type: in Fast DDS 2.9.1 that one builds
// the DynamicType once the first level of requests is answered, while deeper
// ones (a sequence's struct element, that struct's enums) are still under way
// (DomainParticipantImpl::check_get_dependencies_request adds them with
// parent_requests_.emplace, a no-op for a parent already there), and the
// build dereferences the missing element's null identifier
// (TypeObjectFactory::get_sequence_identifier): the process dies with SIGSEGV.

#include <array>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastrtps/types/DynamicTypePtr.h>
#include <fastrtps/types/TypeIdentifier.h>
#include <fastrtps/types/TypeObject.h>

namespace shoal::rigs {

/// The 14-byte equivalence hash of a complete type identifier.
using TypeHash = std::array<unsigned char, 14>;

struct OfferedQos {
  eprosima::fastdds::dds::ReliabilityQosPolicyKind reliability = eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
  eprosima::fastdds::dds::DurabilityQosPolicyKind durability = eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS;
};

/// A wanted topic whose type and every type it depends on arrived.
struct ResolvedTopic {
  std::string topic;
  std::string type_name;  ///< the DDS type name its endpoints announced
  eprosima::fastrtps::types::TypeIdentifier root;
  std::map<TypeHash, eprosima::fastrtps::types::TypeObject> objects;  ///< root and dependencies, complete
  OfferedQos offered;
};

class TypeDiscovery : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit TypeDiscovery(std::set<std::string> topics) : wanted_(std::move(topics)) {}

  void on_type_information_received(eprosima::fastdds::dds::DomainParticipant* participant,
                                    const eprosima::fastrtps::string_255 topic_name,
                                    const eprosima::fastrtps::string_255 type_name,
                                    const eprosima::fastrtps::types::TypeInformation& type_information) override;
  void on_type_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                         const eprosima::fastrtps::rtps::SampleIdentity& request_sample_id,
                         const eprosima::fastrtps::string_255& topic,
                         const eprosima::fastrtps::types::TypeIdentifier* identifier,
                         const eprosima::fastrtps::types::TypeObject* object,
                         eprosima::fastrtps::types::DynamicType_ptr dyn_type) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

  /// The next wanted topic whose types are all at hand and whose first writer
  /// was seen, once per topic; nothing when `deadline` passed first.
  std::optional<ResolvedTopic> next(std::chrono::steady_clock::time_point deadline);
  /// Asks again for every type still missing (a request can reach a
  /// participant before it answers, or one that left before replying).
  void request_missing(eprosima::fastdds::dds::DomainParticipant* participant);
  /// Wanted topics seen with a TypeInformation, and their type names.
  std::map<std::string, std::string> announced() const;
  /// Whether a writer of `topic` was discovered (with or without type information).
  bool writer_seen(const std::string& topic) const;

 private:
  /// With mutex_ held: complete type identifiers reachable from `root` that
  /// have not arrived yet.
  std::vector<eprosima::fastrtps::types::TypeIdentifier> missing_locked(
      const eprosima::fastrtps::types::TypeIdentifier& root) const;
  /// With mutex_ held: those of `ids` not asked for yet, now marked asked.
  std::vector<eprosima::fastrtps::types::TypeIdentifier> not_requested_locked(
      const std::vector<eprosima::fastrtps::types::TypeIdentifier>& ids);
  static void ask(eprosima::fastdds::dds::DomainParticipant* participant,
                  const std::vector<eprosima::fastrtps::types::TypeIdentifier>& ids);

  const std::set<std::string> wanted_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, std::string> topic_types_;  ///< wanted topic -> its type name
  std::map<std::string, eprosima::fastrtps::types::TypeIdentifier> roots_;  ///< type name -> complete id
  std::map<TypeHash, eprosima::fastrtps::types::TypeObject> objects_;
  std::set<TypeHash> requested_;
  std::map<std::string, OfferedQos> offered_;
  std::set<std::string> delivered_;
};

/// The complete type identifiers a complete TypeObject refers to (members,
/// base type, alias target, sequence and array elements).
std::vector<eprosima::fastrtps::types::TypeIdentifier> referenced_types(
    const eprosima::fastrtps::types::TypeObject& object);

TypeHash hash_of(const eprosima::fastrtps::types::TypeIdentifier& id);

}  // namespace shoal::rigs
