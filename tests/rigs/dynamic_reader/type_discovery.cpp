#include "type_discovery.hpp"

#include <algorithm>
#include <iostream>

#include <fastdds/dds/domain/DomainParticipant.hpp>

namespace shoal::rigs {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace types = eprosima::fastrtps::types;

/// A complete identifier itself, or the complete element of a plain
/// collection identifier; nothing for primitives, strings and minimal ones.
void add_complete(const types::TypeIdentifier& id, std::vector<types::TypeIdentifier>& out) {
  switch (id._d()) {
    case types::EK_COMPLETE: out.push_back(id); break;
    case types::TI_PLAIN_SEQUENCE_SMALL: add_complete(*id.seq_sdefn().element_identifier(), out); break;
    case types::TI_PLAIN_SEQUENCE_LARGE: add_complete(*id.seq_ldefn().element_identifier(), out); break;
    case types::TI_PLAIN_ARRAY_SMALL: add_complete(*id.array_sdefn().element_identifier(), out); break;
    case types::TI_PLAIN_ARRAY_LARGE: add_complete(*id.array_ldefn().element_identifier(), out); break;
    default: break;
  }
}

}  // namespace

TypeHash hash_of(const types::TypeIdentifier& id) {
  TypeHash h{};
  std::copy_n(id.equivalence_hash(), h.size(), h.begin());
  return h;
}

std::vector<types::TypeIdentifier> referenced_types(const types::TypeObject& object) {
  std::vector<types::TypeIdentifier> out;
  if (object._d() != types::EK_COMPLETE) return out;
  const auto& c = object.complete();
  switch (c._d()) {
    case types::TK_STRUCTURE:
      add_complete(c.struct_type().header().base_type(), out);
      for (const auto& m : c.struct_type().member_seq()) add_complete(m.common().member_type_id(), out);
      break;
    case types::TK_ALIAS: add_complete(c.alias_type().body().common().related_type(), out); break;
    default: break;  // enums refer to nothing; shoal has no unions, maps or bitsets
  }
  return out;
}

void TypeDiscovery::on_type_information_received(fdds::DomainParticipant* participant,
                                                 const eprosima::fastrtps::string_255 topic_name,
                                                 const eprosima::fastrtps::string_255 type_name,
                                                 const types::TypeInformation& type_information) {
  const std::string topic = topic_name.to_string();
  const std::string type = type_name.to_string();
  const types::TypeIdentifier& root = type_information.complete().typeid_with_size().type_id();
  std::vector<types::TypeIdentifier> ask_now;
  {
    std::lock_guard lock(mutex_);
    if (!wanted_.count(topic) || topic_types_.count(topic)) return;
    if (root._d() != types::EK_COMPLETE) {
      std::cerr << "dynamic-reader: " << topic << " announces no complete type identifier\n";
      return;
    }
    topic_types_.emplace(topic, type);
    roots_.emplace(type, root);
    std::vector<types::TypeIdentifier> wanted_ids{root};
    for (const auto& dep : type_information.complete().dependent_typeids()) add_complete(dep.type_id(), wanted_ids);
    ask_now = not_requested_locked(wanted_ids);
    changed_.notify_all();
  }
  std::cerr << "dynamic-reader: " << topic << " announces type " << type << "; asking for " << ask_now.size()
            << " type object(s)\n";
  ask(participant, ask_now);
}

void TypeDiscovery::on_type_discovery(fdds::DomainParticipant* participant, const eprosima::fastrtps::rtps::SampleIdentity&,
                                      const eprosima::fastrtps::string_255&, const types::TypeIdentifier* identifier,
                                      const types::TypeObject* object, types::DynamicType_ptr) {
  if (!identifier || !object || identifier->_d() != types::EK_COMPLETE || object->_d() != types::EK_COMPLETE) return;
  std::vector<types::TypeIdentifier> ask_now;
  {
    std::lock_guard lock(mutex_);
    if (!objects_.emplace(hash_of(*identifier), *object).second) return;  // another server answered first
    ask_now = not_requested_locked(referenced_types(*object));
    changed_.notify_all();
  }
  ask(participant, ask_now);
}

void TypeDiscovery::on_publisher_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  if (info.status != eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
  const std::string topic = info.info.topicName().to_string();
  std::lock_guard lock(mutex_);
  if (!wanted_.count(topic) || offered_.count(topic)) return;
  offered_[topic] = {info.info.m_qos.m_reliability.kind, info.info.m_qos.m_durability.kind};
  changed_.notify_all();
}

std::vector<types::TypeIdentifier> TypeDiscovery::missing_locked(const types::TypeIdentifier& root) const {
  std::vector<types::TypeIdentifier> missing;
  std::set<TypeHash> seen;
  std::vector<types::TypeIdentifier> todo{root};
  while (!todo.empty()) {
    const types::TypeIdentifier id = todo.back();
    todo.pop_back();
    if (!seen.insert(hash_of(id)).second) continue;
    const auto it = objects_.find(hash_of(id));
    if (it == objects_.end()) {
      missing.push_back(id);
      continue;
    }
    for (const auto& ref : referenced_types(it->second)) todo.push_back(ref);
  }
  return missing;
}

std::vector<types::TypeIdentifier> TypeDiscovery::not_requested_locked(const std::vector<types::TypeIdentifier>& ids) {
  std::vector<types::TypeIdentifier> out;
  for (const auto& id : ids) {
    if (!objects_.count(hash_of(id)) && requested_.insert(hash_of(id)).second) out.push_back(id);
  }
  return out;
}

void TypeDiscovery::ask(fdds::DomainParticipant* participant, const std::vector<types::TypeIdentifier>& ids) {
  if (ids.empty()) return;
  participant->get_types(types::TypeIdentifierSeq(ids.begin(), ids.end()));
}

void TypeDiscovery::request_missing(fdds::DomainParticipant* participant) {
  std::vector<types::TypeIdentifier> ask_now;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [type, root] : roots_) {
      for (const auto& id : missing_locked(root)) ask_now.push_back(id);
    }
  }
  ask(participant, ask_now);
}

std::optional<ResolvedTopic> TypeDiscovery::next(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  std::optional<ResolvedTopic> found;
  changed_.wait_until(lock, deadline, [&] {
    for (const auto& [topic, type] : topic_types_) {
      if (delivered_.count(topic) || !offered_.count(topic)) continue;
      const types::TypeIdentifier& root = roots_.at(type);
      if (!missing_locked(root).empty()) continue;
      ResolvedTopic r{topic, type, root, {}, offered_.at(topic)};
      std::vector<types::TypeIdentifier> todo{root};
      while (!todo.empty()) {
        const auto h = hash_of(todo.back());
        todo.pop_back();
        if (r.objects.count(h)) continue;
        const auto& object = objects_.at(h);
        r.objects.emplace(h, object);
        for (const auto& ref : referenced_types(object)) todo.push_back(ref);
      }
      delivered_.insert(topic);
      found = std::move(r);
      return true;
    }
    return false;
  });
  return found;
}

bool TypeDiscovery::writer_seen(const std::string& topic) const {
  std::lock_guard lock(mutex_);
  return offered_.count(topic) > 0;
}

std::map<std::string, std::string> TypeDiscovery::announced() const {
  std::lock_guard lock(mutex_);
  return topic_types_;
}

}  // namespace shoal::rigs
