#pragma once
// The version of shoal every executable prints with --version (shoal::version,
// generated at configure time by cmake/ShoalVersion.cmake).

#include <string>
#include <string_view>

namespace shoal {

/// The project version, as in project(shoal VERSION ...): "0.1.0".
std::string_view project_version();

/// `git describe --tags --always --dirty` of the source at configure time;
/// empty when the build is not from a git tree.
std::string_view git_describe();

/// "0.1.0", or "0.1.0 (git d5c97a1-dirty)" from a git tree.
inline std::string version_text() {
  std::string text(project_version());
  if (!git_describe().empty()) text += " (git " + std::string(git_describe()) + ")";
  return text;
}

}  // namespace shoal
