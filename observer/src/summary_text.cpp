#include "shoal/observer/summary_text.hpp"

#include <cstdint>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "shoal/observer/run_reader.hpp"

namespace shoal::observer {

namespace {

using nlohmann::json;

template <class T>
T required(const json& j, const char* key, const std::string& source) {
  const auto it = j.find(key);
  if (it == j.end()) throw RunReadError(fmt::format("{}: {}: missing", source, key));
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw RunReadError(fmt::format("{}: {}: has the wrong type ({})", source, key, it->type_name()));
  }
}

std::optional<double> number_or_null(const json& j, const char* key, const std::string& source) {
  const auto it = j.find(key);
  if (it == j.end()) throw RunReadError(fmt::format("{}: {}: missing", source, key));
  if (it->is_null()) return std::nullopt;
  if (!it->is_number()) throw RunReadError(fmt::format("{}: {}: must be a number or null", source, key));
  return it->get<double>();
}

}  // namespace

std::string format_summary(const Summary& s, const std::filesystem::path& dir) {
  std::string out;
  out += fmt::format("shoal run: {} ({}), {} steps, ended by {}\n", s.scenario, s.method, s.steps, s.end_reason);
  out += fmt::format("  success          {}\n", s.success ? "yes" : "no");
  out += fmt::format("  escape time      {}\n", s.escape_time_s ? fmt::format("{:.1f} s", *s.escape_time_s) : "not escaped");
  out += fmt::format("  energy           {:.2f} kJ\n", s.energy_kj);
  out += fmt::format("  collisions       {} (robot {}, obstacle {}, wall {})\n", s.collisions, s.robot_collisions,
                     s.obstacle_collisions, s.wall_contacts);
  out += fmt::format("  lost members     {}\n", s.lost_members);
  out += fmt::format("  min separation   {:.2f} m, min clearance {:.2f} m\n", s.min_separation_m, s.min_clearance_m);
  out += fmt::format("  run directory    {}\n", dir.string());
  return out;
}

Summary summary_from_json(const std::string& json_text, const std::string& source) {
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::exception& e) {
    throw RunReadError(fmt::format("{}: (syntax): {}", source, e.what()));
  }
  if (!j.is_object()) throw RunReadError(fmt::format("{}: (root): must be an object", source));
  Summary s;
  s.success = required<bool>(j, "success", source);
  s.complete = required<bool>(j, "complete", source);
  s.end_reason = required<std::string>(j, "end_reason", source);
  s.escape_time_s = number_or_null(j, "escape_time_s", source);
  s.energy_kj = required<double>(j, "energy_kj", source);
  s.collisions = required<int>(j, "collisions", source);
  s.robot_collisions = required<int>(j, "robot_collisions", source);
  s.obstacle_collisions = required<int>(j, "obstacle_collisions", source);
  s.wall_contacts = required<int>(j, "wall_contacts", source);
  s.lost_members = required<int>(j, "lost_members", source);
  if (j.contains("agent_losses")) {
    const json spells = required<json>(j, "agent_losses", source);
    if (!spells.is_array()) throw RunReadError(fmt::format("{}: agent_losses: must be an array", source));
    for (const auto& spell : spells) {
      const std::string where = source + ": agent_losses[]";
      s.agent_losses.push_back({required<std::uint32_t>(spell, "robot", where),
                                required<double>(spell, "lost_time_s", where),
                                number_or_null(spell, "rejoined_time_s", where)});
    }
  }
  s.min_separation_m = required<double>(j, "min_separation_m", source);
  s.min_clearance_m = required<double>(j, "min_clearance_m", source);
  const json paths = required<json>(j, "path_length_m", source);  // named: items() must not outlive it
  if (!paths.is_object()) throw RunReadError(fmt::format("{}: path_length_m: must be an object", source));
  for (const auto& [id, length] : paths.items()) {
    try {
      s.path_length_m[static_cast<std::uint32_t>(std::stoul(id))] = length.get<double>();
    } catch (const std::exception&) {
      throw RunReadError(fmt::format("{}: path_length_m.{}: must be a robot id and a number", source, id));
    }
  }
  s.steps = required<std::int64_t>(j, "steps", source);
  s.seed = required<std::uint64_t>(j, "seed", source);
  s.params_sha256 = required<std::string>(j, "params_sha256", source);
  s.method = required<std::string>(j, "method", source);
  s.scenario = required<std::string>(j, "scenario", source);
  s.version = required<std::string>(j, "version", source);
  return s;
}

}  // namespace shoal::observer
