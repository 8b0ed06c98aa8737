#pragma once
// The participant name a process announces in DDS discovery. By default it
// is the role name (shoal-world, shoal-observer, shoal-agent-<id>), which
// tells anyone who can see discovery data which process is which robot.
// --participant-name gives another name, or "anonymous" a random one that
// reveals neither role nor robot id. The role name is still what picks the
// process's credentials: only the announced name changes.

#include <optional>
#include <string>
#include <string_view>

namespace shoal::dds {

inline constexpr std::string_view kAnonymousName = "anonymous";

/// Why `option` is not an acceptable --participant-name (1-64 characters of
/// A-Z a-z 0-9 . _ -), or nothing when it is.
std::optional<std::string> participant_name_problem(std::string_view option);

/// The name to announce: `role_name` for an empty option, a random
/// "p" + 16 hex digits for "anonymous" (a new one per call), else the option.
std::string announced_name(std::string_view option, std::string_view role_name);

/// Whether `name` has the form of a random name ("p" + 16 hex digits).
bool is_anonymous_name(std::string_view name);

}  // namespace shoal::dds
