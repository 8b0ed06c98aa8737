#include "shoal/dds/common_options.hpp"

#include <filesystem>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "shoal/dds/announced_name.hpp"
#include "shoal/dds/dds_error.hpp"
#include "shoal/dds/qos_profiles.hpp"

namespace shoal::dds {

void add_common_options(CLI::App& app, CommonOptions& options) {
  app.add_option("--domain", options.domain_id, "DDS domain id")
      ->check(CLI::Range(0, kMaxDomainId))
      ->capture_default_str();
  app.add_option("--qos", options.qos_file,
                 "Fast DDS XML profiles file (default: $FASTDDS_DEFAULT_PROFILES_FILE, else "
                 "<bin>/../share/shoal/qos/shoal.xml)")
      ->check(CLI::ExistingFile);
  app.add_option("--transport", options.transport,
                 std::string("DDS transports: ") + kTransportNames + " (with --secure, default means UDPv4 only)")
      ->check(CLI::IsMember({"default", "udp", "shm"}))
      ->capture_default_str();
  app.add_option("--udp-loss", options.udp_loss_percent,
                 "fault tests: drop this % of outgoing UDP datagrams at random (needs --transport udp)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--participant-id", options.participant_id,
                 "RTPS participant id, which fixes the UDP ports (-1: Fast DDS tries ids 0.. until ports are "
                 "free, which stops near 100 participants per host and domain)")
      ->check(CLI::Range(-1, kMaxParticipantId))
      ->capture_default_str();
  app.add_option("--participant-name", options.participant_name,
                 "name announced in DDS discovery (default: the role, e.g. shoal-agent-5, which anyone who sees "
                 "discovery can read); 'anonymous': a random name that reveals neither role nor robot id")
      ->check([](const std::string& v) { return participant_name_problem(v).value_or(""); });
  app.add_option("--secure", options.secure_dir,
                 "DDS-Security credentials directory (deploy/security/make-credentials.sh); off when absent")
      ->check(CLI::ExistingDirectory);
  app.add_option("--log-level", options.log_level, "trace, debug, info, warn, error, critical, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  usage_on_error(app);
}

void init_logging(std::string_view process_name, const std::string& level) {
  auto logger = spdlog::stderr_color_mt(std::string(process_name));
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  logger->set_level(spdlog::level::from_str(level));
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

ParticipantOptions participant_options(const CommonOptions& options, std::string name) {
  std::optional<std::filesystem::path> explicit_file;
  if (!options.qos_file.empty()) explicit_file = options.qos_file;
  const auto file = load_qos_profiles(explicit_file);
  spdlog::debug("QoS profiles from {}", file.string());
  ParticipantOptions p;
  p.announced_name = announced_name(options.participant_name, name);
  p.name = std::move(name);
  p.domain_id = options.domain_id;
  p.transport = transport_from_string(options.transport).value_or(Transport::Default);
  if (options.udp_loss_percent > 0.0 && p.transport != Transport::Udp) {
    throw DdsError("--udp-loss needs --transport udp (the loss is Fast DDS's test UDP transport)");
  }
  p.udp_loss_percent = options.udp_loss_percent;
  p.participant_id = options.participant_id;
  p.security.directory = options.secure_dir;
  return p;
}

}  // namespace shoal::dds
