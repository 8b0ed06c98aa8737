#pragma once
// What a probe run observed, and its JSON form (printed on stdout for the tests).

#include "shoal/security/security_diagnosis.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace shoal::probe {

struct EndpointReport {
  std::string topic;
  std::string type_name;
  bool created = false;          ///< false: the local access-control plugin refused it
  int matched_max = 0;           ///< most remote endpoints matched at once
  int incompatible_qos = 0;      ///< QoS refusals (a probe bug, not security, if non-zero)
  std::uint64_t samples = 0;     ///< readers: samples received; writers: samples written
  std::uint64_t marker_samples = 0;  ///< readers: received samples holding the marker
};

struct ProbeReport {
  std::string participant_name;
  std::uint32_t domain = 0;
  bool secure = false;
  bool access_control = false;
  bool participant_created = false;
  std::string error;                         ///< why the participant could not be made
  std::vector<security::Finding> diagnosis;  ///< likely causes when it could not
  int participants_discovered = 0;
  std::vector<std::string> peers;            ///< names of discovered participants
  int authorized = 0;                        ///< remote participants that passed authentication
  int unauthorized = 0;                      ///< remote participants refused by authentication
  std::vector<std::string> remote_writer_topics;  ///< topics of remote writers discovered
  std::vector<std::string> remote_reader_topics;  ///< topics of remote readers discovered
  std::vector<EndpointReport> readers;
  std::vector<EndpointReport> writers;
  int attempts = 0;                          ///< participants created one after the other (--retry-after)
  double elapsed_s = 0.0;
};

nlohmann::json to_json(const ProbeReport& report);
nlohmann::json to_json(const std::vector<security::Finding>& findings);

}  // namespace shoal::probe
