#include "world_report.hpp"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace shoal::world_app {

void write_world_report(const std::filesystem::path& dir, const LoopResult& r, const ReportContext& c) {
  nlohmann::ordered_json j;
  j["schema"] = "shoal.world_report/1";
  j["mode"] = c.mode;
  if (c.mode == "realtime") j["rate"] = c.rate;
  j["domain_id"] = c.domain_id;
  j["scenario"] = c.scenario_path;
  j["started"] = r.started;
  j["reason"] = r.reason;
  j["missing_at_start"] = r.missing_at_start;
  j["method"] = r.method;
  j["params_sha256"] = r.params_sha256;
  j["steps"] = r.steps;
  j["time_s"] = r.time_s;
  j["start_wait_s"] = r.start_wait_s;
  j["run_wall_s"] = r.run_wall_s;
  j["stepping_began_epoch_s"] = r.stepping_began_epoch_s;
  j["steps_per_s"] = r.run_wall_s > 0 ? static_cast<double>(r.steps) / r.run_wall_s : 0.0;
  j["stale_commands"] = r.stale_commands;
  j["missing_commands"] = r.missing_commands;
  j["late_commands"] = r.late_commands;
  j["resent_views"] = r.resent_views;
  j["ignored_commands"] = {{"late", r.ignored.late},
                           {"future_step", r.ignored.future_step},
                           {"duplicate", r.ignored.duplicate},
                           {"foreign_writer", r.ignored.foreign_writer},
                           {"wrong_id", r.ignored.wrong_id},
                           {"revoked", r.ignored.revoked},
                           {"foreign_identity", r.ignored.foreign_identity}};
  j["lost_robots"] = r.lost_robots;
  nlohmann::ordered_json losses = nlohmann::ordered_json::array();
  for (const auto& l : r.losses) {
    nlohmann::ordered_json e;
    e["robot"] = l.robot;
    e["lost_step"] = l.lost_step;
    e["lost_time_s"] = l.lost_time_s;
    e["rejoined_step"] = l.rejoined_step ? nlohmann::ordered_json(*l.rejoined_step) : nlohmann::ordered_json();
    e["rejoined_time_s"] = l.rejoined_time_s ? nlohmann::ordered_json(*l.rejoined_time_s) : nlohmann::ordered_json();
    losses.push_back(std::move(e));
  }
  j["losses"] = std::move(losses);
  j["rejoins"] = r.rejoins;
  nlohmann::ordered_json revocations = nlohmann::ordered_json::array();
  for (const auto& v : r.revocations) {
    revocations.push_back({{"robot", v.robot},
                           {"subject", v.subject},
                           {"serial", v.serial},
                           {"step", v.step},
                           {"time_s", v.time_s},
                           {"detected_epoch_s", v.detected_epoch_s}});
  }
  j["revocations"] = std::move(revocations);
  j["all_acknowledged"] = c.all_acknowledged;
  std::filesystem::create_directories(dir);
  const auto file = dir / "world.json";
  std::ofstream out(file);
  out << j.dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace shoal::world_app
