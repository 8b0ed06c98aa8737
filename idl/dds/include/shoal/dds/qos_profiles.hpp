#pragma once
// QoS lives in an XML profile file (deploy/qos/shoal.xml), never in C++: the
// code names profiles, the file says what they mean.

#include <filesystem>
#include <optional>

namespace shoal::dds::profiles {

inline constexpr const char* kParticipant = "shoal_participant";
/// rt/shoal/agent_<id>/sensor and /cmd: best-effort, volatile, keep-last 1. In
/// lock-step shoal repairs a loss itself (the world sends a late view again,
/// an agent answers a repeated view with the same command).
inline constexpr const char* kControlWriter = "shoal_control_writer";
inline constexpr const char* kControlReader = "shoal_control_reader";
/// The observer's topics (state, run, end, debug): reliable, transient-local, keep-all.
inline constexpr const char* kRecordWriter = "shoal_record_writer";
inline constexpr const char* kRecordReader = "shoal_record_reader";

}  // namespace shoal::dds::profiles

namespace shoal::dds {

/// Where the profiles come from, first match wins: `explicit_file` (--qos),
/// then $FASTDDS_DEFAULT_PROFILES_FILE (Fast DDS loads it itself), then the
/// copy installed beside the binaries (bin/../share/shoal/qos/shoal.xml).
/// @return the file that was loaded
/// @throws DdsError when the file is missing or does not parse, or when no
///         file holds the shoal profiles
std::filesystem::path load_qos_profiles(const std::optional<std::filesystem::path>& explicit_file);

}  // namespace shoal::dds
