// shoal-secure-probe: the outsider of the security tests. Builds one participant with the given
// credentials (or none), tries readers and writers on given topics, prints what happened as JSON.
#include "probe.hpp"
#include "security_properties.hpp"
#include "topic_typing.hpp"

#include "shoal/cli/usage.hpp"
#include "shoal/security/security_diagnosis.hpp"

#include <CLI/CLI.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <future>
#include <thread>
#include <iostream>

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

struct FileOverrides {
  std::string identity_ca, certificate, private_key, crl, permissions_ca, governance, permissions;
  bool no_crl = false;
};

shoal::security::SecurityFiles security_files(const std::string& dir, const std::string& identity,
                                              const FileOverrides& o) {
  auto files = dir.empty() ? shoal::security::SecurityFiles{} : shoal::security::files_for_identity(dir, identity);
  auto take = [](std::filesystem::path& field, const std::string& value) {
    if (!value.empty()) field = value;
  };
  take(files.identity_ca, o.identity_ca);
  take(files.identity_certificate, o.certificate);
  take(files.private_key, o.private_key);
  take(files.permissions_ca, o.permissions_ca);
  take(files.governance, o.governance);
  take(files.permissions, o.permissions);
  if (!o.crl.empty()) files.identity_crl = o.crl;
  if (o.no_crl) files.identity_crl.reset();
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shoal-secure-probe: try to read or write shoal topics with given (or no) DDS-Security "
               "credentials and report, as JSON on stdout, what was created, matched and received."};
  shoal::probe::ProbeOptions opt;
  std::string secure_dir;
  std::string identity;
  FileOverrides over;
  bool no_access_control = false;
  bool diagnose_only = false;
  bool print_properties = false;
  double duration_s = 3.0;
  int write_period_ms = 50;
  std::string stop_when = "never";
  double linger_s = 0.5;
  double retry_after_s = 0.0;
  int max_participants = 0;
  std::string log_level = "warn";

  app.add_option("--domain", opt.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--name", opt.participant_name, "participant name")->capture_default_str();
  app.add_option("--secure", secure_dir, "credentials directory made by make-credentials.sh")->check(CLI::ExistingDirectory);
  app.add_option("--identity", identity, "identity in that directory: world, observer or agent_<id>");
  app.add_option("--identity-ca", over.identity_ca, "override: Identity CA certificate");
  app.add_option("--cert", over.certificate, "override: identity certificate");
  app.add_option("--key", over.private_key, "override: private key");
  app.add_option("--crl", over.crl, "override: CRL of the Identity CA");
  app.add_flag("--no-crl", over.no_crl, "do not load a CRL (an attacker would not)");
  app.add_option("--permissions-ca", over.permissions_ca, "override: Permissions CA certificate");
  app.add_option("--governance", over.governance, "override: signed governance document");
  app.add_option("--permissions", over.permissions, "override: signed permissions document");
  app.add_flag("--no-access-control", no_access_control,
               "leave the local Access-Permissions plugin out (authentication and crypto stay on)");
  app.add_option("--read", opt.read_topics, "topic to create a reader on (repeatable)");
  app.add_option("--write", opt.write_topics, "topic to create a writer on (repeatable)");
  app.add_option("--type-name", opt.type_name, "type name for topics the wire contract does not know")
      ->capture_default_str();
  app.add_flag("--keyed", opt.keyed, "that type is keyed");
  app.add_option("--payload", opt.payload, "text written into every sample")->capture_default_str();
  app.add_option("--marker", opt.marker,
                 "text counted in received samples (default: the payload; empty: count every sample)");
  app.add_option("--duration", duration_s, "seconds to run at most")->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  app.add_option("--write-period", write_period_ms, "milliseconds between writes")->check(CLI::Range(1, 60000))
      ->capture_default_str();
  app.add_option("--stop-when", stop_when, "never | matched | received: stop early once that holds")
      ->check(CLI::IsMember({"never", "matched", "received"}))->capture_default_str();
  app.add_option("--linger", linger_s, "seconds to go on writing once the --stop-when condition holds")
      ->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  app.add_option("--retry-after", retry_after_s,
                 "with --stop-when: add a new participant (the earlier ones stay) when the condition does not "
                 "hold after this many seconds (0: never)")
      ->check(CLI::Range(0.0, 600.0))->capture_default_str();
  app.add_option("--max-participants", max_participants,
                 "with --retry-after: stop adding participants after this many (0: no limit)")
      ->check(CLI::Range(0, 10000))->capture_default_str();
  app.add_flag("--diagnose-only", diagnose_only, "only check the security files (no DDS), print findings as JSON");
  app.add_flag("--print-properties", print_properties, "print the Fast DDS security properties and exit");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))->capture_default_str();
  if (const auto code = shoal::cli::parse(app, argc, argv)) return *code;

  auto logger = spdlog::stderr_color_mt("probe");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(log_level));

  const bool any_file = !over.identity_ca.empty() || !over.certificate.empty() || !over.private_key.empty() ||
                        !over.permissions_ca.empty() || !over.governance.empty() || !over.permissions.empty();
  if (!secure_dir.empty() && identity.empty()) {
    std::cerr << "shoal-secure-probe: --secure needs --identity (world, observer or agent_<id>)\n";
    return 2;
  }
  if (secure_dir.empty() && !any_file && (!identity.empty() || no_access_control || diagnose_only || print_properties)) {
    std::cerr << "shoal-secure-probe: --identity, --no-access-control, --diagnose-only and --print-properties "
                 "need --secure DIR (or explicit files)\n";
    return 2;
  }
  if (!secure_dir.empty() || any_file) opt.security = security_files(secure_dir, identity, over);
  opt.access_control = !no_access_control;
  opt.duration = std::chrono::milliseconds(static_cast<long>(duration_s * 1000.0));
  opt.write_period = std::chrono::milliseconds(write_period_ms);
  opt.linger = std::chrono::milliseconds(static_cast<long>(linger_s * 1000.0));
  opt.retry_after = std::chrono::milliseconds(static_cast<long>(retry_after_s * 1000.0));
  opt.max_participants = max_participants;
  opt.stop_when = stop_when == "matched"    ? shoal::probe::StopWhen::matched
                  : stop_when == "received" ? shoal::probe::StopWhen::received
                                            : shoal::probe::StopWhen::never;

  if (print_properties) {
    const auto policy = shoal::probe::security_properties(*opt.security, opt.access_control);
    for (const auto& p : policy.properties()) {
      std::cout << p.name() << '=' << p.value() << '\n';
    }
    return 0;
  }
  if (diagnose_only) {
    const auto findings = shoal::security::diagnose_security_files(*opt.security, opt.domain);
    std::cout << nlohmann::json{{"diagnosis", shoal::probe::to_json(findings)}}.dump(2) << '\n';
    return 0;
  }

  // Fast DDS logs errors (and warnings from --log-level info) (e.g. "[SECURITY Error]") to stderr, keeping stdout for JSON.
  using eprosima::fastdds::dds::Log;
  Log::ClearConsumers();
  Log::RegisterConsumer(std::make_unique<eprosima::fastdds::dds::StdoutErrConsumer>());
  Log::SetVerbosity(log_level == "trace" || log_level == "debug" ? Log::Kind::Info
                    : log_level == "info"                          ? Log::Kind::Warning
                                                                   : Log::Kind::Error);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    spdlog::info("wire types: {}", shoal::probe::has_wire_types() ? "shoal::contract_wire" : "probe string type");
    auto probe = std::make_unique<shoal::probe::ProbeRun>(opt, g_stop);
    const auto report = probe->run();
    Log::Flush();
    std::cout << shoal::probe::to_json(report).dump(2) << std::endl;
    // Deleting secure participants while peers still talk to them can deadlock Fast DDS 2.9.1
    // (SecurityManager vs. event thread, seen with gdb). The report is out: do not hang for it.
    std::promise<void> deleted;
    auto done = deleted.get_future();
    std::thread teardown([&] {
      probe.reset();
      deleted.set_value();
    });
    if (done.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
      spdlog::warn("Fast DDS did not delete the participants within 10 s (2.9.1 deadlock); exiting anyway");
      Log::Flush();
      std::_Exit(0);
    }
    teardown.join();
  } catch (const std::exception& e) {
    Log::Flush();
    std::cerr << "shoal-secure-probe: " << e.what() << '\n';
    return 1;
  }
  Log::Flush();
  return 0;
}
