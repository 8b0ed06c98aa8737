// shoal-plot RUN_DIR [--at t1,t2,...] [--out FILE.svg] [--replay FILE.html] [--png] [--mcap]
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "shoal/cli/usage.hpp"

#include "plot_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Re-render a run directory's pictures: the trajectory figure (SVG, optional PNG) and replay.html.\n"
               "With no --out/--replay/--png/--mcap it writes RUN_DIR/trajectory.svg and RUN_DIR/replay.html."};
  shoal::plot::PlotRequest request;
  std::string run_dir;
  std::string at;
  std::string svg_out;
  std::string replay_out;
  std::string log_level = "info";
  app.add_option("run_dir", run_dir, "Run directory (run_info.json, trajectories.csv, ...)")->required();
  app.add_option("--at", at,
                 "Snapshot panels at these times [s], comma-separated (like Fig. 4(a)-(e)); 'auto': start, "
                 "after each new threat, end and evenly between (5 panels)");
  app.add_option("--out", svg_out, "Write the trajectory figure to this SVG file");
  app.add_option("--replay", replay_out, "Write the self-contained replay to this HTML file");
  app.add_flag("--mcap", request.mcap,
               "Write RUN_DIR/run.mcap: the run's messages (CDR, shoal_msgs schemas) and a Foxglove scene");
  app.add_flag("--png", request.png, "Also write a PNG beside the SVG (needs rsvg-convert, Debian librsvg2-bin)");
  app.add_option("--panels-per-row", request.panels_per_row, "Snapshot panels per row")
      ->check(CLI::Range(1, 26));
  app.add_option("--title", request.title, "Figure title (default: scenario, method, robots, seed)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  if (const auto code = shoal::cli::parse(app, argc, argv)) return *code;
  spdlog::set_level(spdlog::level::from_str(log_level));
  request.auto_snapshots = at == "auto";
  try {
    if (!request.auto_snapshots) request.snapshot_times_s = shoal::plot::parse_times(at);
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  request.run_dir = run_dir;
  if (!svg_out.empty()) request.svg_out = svg_out;
  if (!replay_out.empty()) request.replay_out = replay_out;
  try {
    return shoal::plot::run_plot(request);
  } catch (const std::exception& e) {
    spdlog::error("shoal-plot: {}", e.what());
    return 1;
  }
}
