#include "probe_report.hpp"

namespace shoal::probe {

namespace {
nlohmann::json endpoint_json(const EndpointReport& e, bool reader) {
  nlohmann::json j = {{"topic", e.topic},
                      {"type", e.type_name},
                      {"created", e.created},
                      {"matched_max", e.matched_max},
                      {"incompatible_qos", e.incompatible_qos}};
  if (reader) {
    j["samples_received"] = e.samples;
    j["marker_samples"] = e.marker_samples;
  } else {
    j["samples_written"] = e.samples;
  }
  return j;
}
}  // namespace

nlohmann::json to_json(const std::vector<security::Finding>& findings) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& f : findings) out.push_back({{"file", f.file}, {"cause", f.cause}, {"remedy", f.remedy}});
  return out;
}

nlohmann::json to_json(const ProbeReport& r) {
  nlohmann::json readers = nlohmann::json::array();
  for (const auto& e : r.readers) readers.push_back(endpoint_json(e, true));
  nlohmann::json writers = nlohmann::json::array();
  for (const auto& e : r.writers) writers.push_back(endpoint_json(e, false));
  return {{"participant", {{"name", r.participant_name},
                           {"domain", r.domain},
                           {"secure", r.secure},
                           {"access_control", r.access_control},
                           {"created", r.participant_created},
                           {"error", r.error},
                           {"diagnosis", to_json(r.diagnosis)}}},
          {"discovery", {{"participants", r.participants_discovered},
                         {"peers", r.peers},
                         {"authorized", r.authorized},
                         {"unauthorized", r.unauthorized},
                         {"remote_writer_topics", r.remote_writer_topics},
                         {"remote_reader_topics", r.remote_reader_topics}}},
          {"readers", readers},
          {"writers", writers},
          {"attempts", r.attempts},
          {"elapsed_s", r.elapsed_s}};
}

}  // namespace shoal::probe
