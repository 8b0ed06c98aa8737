#pragma once
// Command-line options every shoal DDS process shares, and its logging set-up.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "shoal/cli/usage.hpp"
#include "shoal/dds/participant.hpp"

namespace shoal::dds {

struct CommonOptions {
  int domain_id = 0;
  std::string qos_file;  ///< empty: see load_qos_profiles()
  std::string transport = "default";
  double udp_loss_percent = 0.0;  ///< --udp-loss (fault tests)
  int participant_id = -1;        ///< --participant-id; -1: Fast DDS picks
  std::string secure_dir;  ///< empty: plain DDS
  std::string participant_name;  ///< --participant-name; empty: the role name (announced_name.hpp)
  std::string log_level = "info";
};

/// Adds --domain, --qos, --transport, --udp-loss, --participant-id, --participant-name, --secure, --log-level to
/// `app`, and makes a bad command line print a usage line (usage_on_error).
void add_common_options(CLI::App& app, CommonOptions& options);

// A parse error prints the error, then usage_text (exit code 2 stays the
// caller's); usage_text also serves errors found after parsing.
using cli::usage_on_error;
using cli::usage_text;

/// spdlog to stderr, lines tagged with `process_name`.
void init_logging(std::string_view process_name, const std::string& level);

/// Loads the QoS profiles and builds the participant options.
/// @throws DdsError on a bad QoS file, or --udp-loss without --transport udp
ParticipantOptions participant_options(const CommonOptions& options, std::string name);

}  // namespace shoal::dds
