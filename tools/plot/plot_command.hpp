#pragma once
// shoal-plot: re-renders the pictures of a finished run directory.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shoal::plot {

struct PlotRequest {
  std::filesystem::path run_dir;
  std::vector<double> snapshot_times_s;           ///< --at
  bool auto_snapshots = false;                    ///< --at auto
  std::optional<std::filesystem::path> svg_out;   ///< --out
  std::optional<std::filesystem::path> replay_out;///< --replay
  bool png = false;                               ///< --png (beside the SVG)
  bool mcap = false;                              ///< --mcap: RUN_DIR/run.mcap
  int panels_per_row = 3;
  std::string title;
};

/// Parses "8,16,43" into times [s]. Empty input gives no times.
/// @throws std::invalid_argument naming the bad item (not a number, negative, not finite)
std::vector<double> parse_times(const std::string& list);

/// Reads the run and writes the requested pictures; with no --out/--replay it
/// writes RUN_DIR/trajectory.svg and RUN_DIR/replay.html; --mcap writes RUN_DIR/run.mcap.
/// @return process exit code: 0 done, 2 unreadable run directory, 1 an output could not be written
int run_plot(const PlotRequest& request);

}  // namespace shoal::plot
