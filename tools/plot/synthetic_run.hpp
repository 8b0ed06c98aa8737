#pragma once
// A small scripted run for testing the pictures without the simulator: 13
// robots near a threat at (15, 15) (as Fig. 4), static and moving obstacles,
// a second threat at 25 s (as Fig. 6), one robot lost for a while, and BINN-like
// landscapes for two robots (one whole-arena map, one local map that moves).
// The motion is a crude scripted flocking, not the paper's method.

#include <filesystem>

#include "shoal/observer/run_record.hpp"

namespace shoal::plot {

struct SyntheticOptions {
  int robots = 13;
  double duration_s = 60.0;
  double dt_s = 0.1;
  bool landscapes = true;
  int landscape_every_steps = 10;
};

observer::RunRecord make_synthetic_run(const SyntheticOptions& opts = {});

/// Writes `run` as a run directory in the format of docs/runs.md
/// (run_info.json, trajectories.csv, events.csv, obstacles.csv, landscapes.jsonl).
/// A test fixture standing in for the observer's RunWriter.
/// @throws std::runtime_error when a file cannot be written
void write_run_dir_fixture(const observer::RunRecord& run, const std::filesystem::path& dir);

}  // namespace shoal::plot
