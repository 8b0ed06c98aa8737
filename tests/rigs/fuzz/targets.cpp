#include "targets.hpp"

#include <array>

#include "controller_target.hpp"
#include "scenario_target.hpp"

namespace shoal::fuzz {

const NamedTarget* find_target(std::string_view name) {
  static const std::array<NamedTarget, 3> targets{{
      {"controller", &controller_target, false},
      {"scenario", &scenario_target, true},
      {"params", &params_target, true},
  }};
  for (const auto& t : targets) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

}  // namespace shoal::fuzz
