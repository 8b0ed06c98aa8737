#pragma once
// The run's metrics, computed from ground truth only (docs/runs.md, "Metrics").

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shoal/observer/run_record.hpp"

namespace shoal::observer {

/// Mobile-robot power model P(v, a) = c1 v^2 + c2 v a + c3 a^2 + c4 v + c5 a + c6 [W]
/// (Mei et al. 2004 form; coefficients in docs/runs.md). a is |dv/dt|.
struct EnergyModel {
  double c1 = 0.0, c2 = 0.0, c3 = 0.0, c4 = 0.0, c5 = 0.0, c6 = 0.0;
  double power(double v, double a) const {
    return c1 * v * v + c2 * v * a + c3 * a * a + c4 * v + c5 * a + c6;
  }
};
EnergyModel default_energy_model();

/// A robot the world declared lost (agent_lost event), and when it rejoined.
struct AgentLossSpell {
  std::uint32_t robot = 0;
  double lost_time_s = 0.0;
  std::optional<double> rejoined_time_s;  ///< none: still lost at the end of the record
};

struct Summary {
  bool success = false;
  bool complete = true;              ///< false when the run was cut short
  std::string end_reason;
  std::optional<double> escape_time_s;
  double energy_kj = 0.0;            ///< all robots, t = 0 .. escape time (or end)
  int collisions = 0;                ///< contact onsets: robot-robot pairs + robot-obstacle + wall
  int robot_collisions = 0;
  int obstacle_collisions = 0;
  int wall_contacts = 0;
  int lost_members = 0;
  std::vector<AgentLossSpell> agent_losses;  ///< in summary.json only when the world declared a loss
  double min_separation_m = 0.0;     ///< smallest centre distance between two robots
  double min_clearance_m = 0.0;      ///< smallest robot-surface to obstacle-surface distance
  std::map<std::uint32_t, double> path_length_m;
  std::int64_t steps = 0;
  std::uint64_t seed = 0;
  std::string params_sha256;
  std::string method;
  std::string scenario;
  std::string version;
};

Summary compute_summary(const RunRecord& run, const EnergyModel& energy = default_energy_model());

/// summary.json text (stable key order).
std::string to_json(const Summary& s);

}  // namespace shoal::observer
