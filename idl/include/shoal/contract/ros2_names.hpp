#pragma once
// The naming rules of ROS 2 on Fast DDS (rmw_fastrtps), as shoal relies on them:
//   - a ROS 2 topic /a/b is the DDS topic "rt/a/b"; services use "rq" (request)
//     and "rr" (reply) with the suffixes "Request"/"Reply" (rmw_fastrtps_shared_cpp
//     namespace_prefix.cpp and demangle.cpp strip a prefix only when "/" follows it);
//   - a message type pkg/msg/Name registers as "pkg::msg::dds_::Name_"
//     (rmw_fastrtps_cpp type_support_common.hpp, _create_type_name);
//   - a full topic name is valid when it starts with '/', does not end with '/',
//     has only [A-Za-z0-9_/], no "//", no token starting with a digit, and is at
//     most 247 characters (rmw validate_full_topic_name.c: 255 minus 8 reserved
//     for the prefixes).
// Pure functions, no middleware: shoal's topic names and the tests use them.

#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>

namespace shoal::ros2 {

inline constexpr std::string_view kTopicPrefix = "rt";
inline constexpr std::string_view kRequestPrefix = "rq";
inline constexpr std::string_view kReplyPrefix = "rr";
inline constexpr std::size_t kMaxTopicNameLength = 255 - 8;

/// Why a full ROS 2 topic name is invalid, or "" when it is valid.
inline std::string topic_name_error(std::string_view name) {
  if (name.empty()) return "empty";
  if (name.front() != '/') return "not absolute (must start with '/')";
  if (name.back() == '/') return "ends with '/'";
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c) && c != '_' && c != '/') return "character '" + std::string(1, name[i]) + "' not allowed";
  }
  for (std::size_t i = 0; i + 1 < name.size(); ++i) {
    if (name[i] != '/') continue;
    if (name[i + 1] == '/') return "repeated '/'";
    if (std::isdigit(static_cast<unsigned char>(name[i + 1]))) return "a token starts with a digit";
  }
  if (name.size() > kMaxTopicNameLength) return "longer than 247 characters";
  return "";
}

/// "/a/b" -> "rt/a/b", the DDS topic of a ROS 2 topic.
inline std::string dds_topic_name(std::string_view ros_name) {
  return std::string(kTopicPrefix) + std::string(ros_name);
}

/// "rt/a/b" -> "/a/b"; "" when the DDS topic is not a ROS 2 topic (as rmw_fastrtps demangles it).
inline std::string ros_topic_name(std::string_view dds_name) {
  const std::string prefix = std::string(kTopicPrefix) + "/";
  if (dds_name.substr(0, prefix.size()) != prefix) return "";
  return std::string(dds_name.substr(kTopicPrefix.size()));
}

/// ("pkg", "Name") -> "pkg::msg::dds_::Name_".
inline std::string dds_type_name(std::string_view package, std::string_view message) {
  return std::string(package) + "::msg::dds_::" + std::string(message) + "_";
}

/// "pkg::msg::dds_::Name_" -> "pkg/msg/Name"; the input unchanged when it is not a ROS type
/// (rmw_fastrtps _demangle_if_ros_type: it must end with '_' and contain "dds_::").
inline std::string ros_type_name(std::string_view dds_type) {
  if (dds_type.empty() || dds_type.back() != '_') return std::string(dds_type);
  const auto at = dds_type.find("dds_::");
  if (at == std::string_view::npos) return std::string(dds_type);
  std::string ns;  // "pkg::msg::" -> "pkg/msg/"
  for (std::size_t i = 0; i < at; ++i) {
    if (dds_type.substr(i, 2) == "::") {
      ns += '/';
      ++i;
    } else {
      ns += dds_type[i];
    }
  }
  const std::size_t start = at + 6;
  return ns + std::string(dds_type.substr(start, dds_type.size() - 1 - start));
}

}  // namespace shoal::ros2
