#pragma once
// Writes a run directory (docs/runs.md) as the steps arrive:
// scenario.yaml, run_info.json; trajectories.csv, events.csv, obstacles.csv
// (moving obstacles) and landscapes.jsonl (debug) are appended and flushed
// per step, so nothing received is lost if the process dies; summary.json
// and the pictures are written by finish().

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "shoal/observer/metrics.hpp"
#include "shoal/observer/run_record.hpp"

namespace shoal::observer {

/// run_info.json text (schema shoal.run_info/1, stable key order).
std::string run_info_json(const RunInfo& info);

class RunWriter {
 public:
  /// Creates `dir` (and parents) and writes scenario.yaml from info.
  /// @throws std::runtime_error when the directory or files cannot be written
  RunWriter(std::filesystem::path dir, const RunInfo& info);
  ~RunWriter();

  /// Appends one step (rows for every robot, its events, derived mode changes).
  void add(const WorldState& state);
  void add_landscape(std::uint32_t robot_id, LandscapeFrame frame);

  /// Writes summary.json (complete=false and the reason when cut short) and,
  /// unless `pictures` is false, the pictures; returns the summary.
  Summary finish(const std::string& end_reason, bool complete, bool pictures = true);

  const RunRecord& record() const { return record_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  RunRecord record_;
  bool info_changed_ = false;  ///< a threat appeared elsewhere than run_info.json said
  std::ofstream trajectories_;
  std::ofstream events_;
  std::ofstream obstacles_;   ///< only when some obstacle moves
  std::ofstream landscapes_;  ///< only when debug landscapes arrive
};

}  // namespace shoal::observer
