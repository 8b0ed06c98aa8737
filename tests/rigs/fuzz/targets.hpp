#pragma once
// The fuzz targets by name, for the replay runner.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace shoal::fuzz {

using Target = int (*)(const std::uint8_t*, std::size_t);

struct NamedTarget {
  std::string_view name;
  Target run;
  bool text;  ///< inputs are text (mutate seed files) rather than raw bytes
};

/// controller, scenario, params.
const NamedTarget* find_target(std::string_view name);

}  // namespace shoal::fuzz
