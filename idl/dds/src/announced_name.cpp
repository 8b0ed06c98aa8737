#include "shoal/dds/announced_name.hpp"

#include <random>

#include <fmt/format.h>

namespace shoal::dds {

std::optional<std::string> participant_name_problem(std::string_view option) {
  if (option.empty() || option.size() > 64) return "must be 1 to 64 characters";
  for (const char c : option) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    if (!ok) return "may hold only A-Z a-z 0-9 . _ -";
  }
  return std::nullopt;
}

std::string announced_name(std::string_view option, std::string_view role_name) {
  if (option.empty()) return std::string(role_name);
  if (option != kAnonymousName) return std::string(option);
  std::random_device random;
  const std::uint64_t bits = (static_cast<std::uint64_t>(random()) << 32) ^ random();
  return fmt::format("p{:016x}", bits);
}

bool is_anonymous_name(std::string_view name) {
  if (name.size() != 17 || name[0] != 'p') return false;
  for (const char c : name.substr(1))
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

}  // namespace shoal::dds
