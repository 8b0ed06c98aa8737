#include "plot_command.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <spdlog/spdlog.h>

#include "shoal/observer/replay_html.hpp"
#include "shoal/observer/run_mcap.hpp"
#include "shoal/observer/run_reader.hpp"
#include "shoal/observer/trajectory_svg.hpp"

extern char** environ;

namespace shoal::plot {

namespace {

namespace fs = std::filesystem;

bool write_file(const fs::path& path, const std::string& text) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    spdlog::error("cannot write {}", path.string());
    return false;
  }
  spdlog::info("wrote {} ({} bytes)", path.string(), text.size());
  return true;
}

/// Runs rsvg-convert (searched on PATH, no shell). Returns false with a log line on failure.
bool svg_to_png(const fs::path& svg, const fs::path& png) {
  std::string program = "rsvg-convert";
  std::string o_flag = "-o";
  std::string out_arg = png.string();
  std::string in_arg = svg.string();
  std::vector<char*> argv{program.data(), o_flag.data(), out_arg.data(), in_arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0) {
    spdlog::warn("PNG skipped: cannot run rsvg-convert ({}); install librsvg2-bin", std::strerror(rc));
    return false;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      spdlog::error("waitpid for rsvg-convert failed: {}", std::strerror(errno));
      return false;
    }
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    spdlog::error("rsvg-convert failed on {} (status {})", svg.string(), status);
    return false;
  }
  spdlog::info("wrote {}", png.string());
  return true;
}

}  // namespace

std::vector<double> parse_times(const std::string& list) {
  std::vector<double> times;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    std::string item = list.substr(start, comma - start);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
    if (item.empty()) {
      if (list.empty()) break;
      throw std::invalid_argument("--at: empty time in '" + list + "'");
    }
    double v = 0.0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (ec != std::errc() || end != item.data() + item.size()) {
      throw std::invalid_argument("--at: '" + item + "' is not a number of seconds");
    }
    if (!std::isfinite(v) || v < 0.0) throw std::invalid_argument("--at: '" + item + "' must be a time >= 0 s");
    times.push_back(v);
    start = comma + 1;
  }
  return times;
}

int run_plot(const PlotRequest& request) {
  observer::RunRecord run;
  try {
    observer::RunReadReport report;
    run = observer::read_run_dir(request.run_dir, &report);
    for (const auto& note : report.notes) spdlog::info("{}", note);
  } catch (const observer::RunReadError& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  spdlog::info("read {}: {} steps, {} robots, {} obstacles, {} threats, landscapes for {} robots",
               request.run_dir.string(), run.states.size(), run.info.robot_ids.size(), run.info.obstacles.size(),
               run.info.threats.size(), run.landscapes.size());
  if (!run.states.empty()) {
    for (const double t : request.snapshot_times_s) {
      if (t > run.states.back().time_s + 1e-9) {
        spdlog::warn("--at {} s is after the last step ({} s); that panel shows the last step", t,
                     run.states.back().time_s);
      }
    }
  }

  const bool explicit_outputs = request.svg_out || request.replay_out || request.png || request.mcap;
  std::optional<fs::path> svg_path = request.svg_out;
  std::optional<fs::path> replay_path = request.replay_out;
  if (!explicit_outputs) {
    svg_path = request.run_dir / "trajectory.svg";
    replay_path = request.run_dir / "replay.html";
  }
  if (request.png && !svg_path) svg_path = request.run_dir / "trajectory.svg";

  bool ok = true;
  if (svg_path) {
    observer::SvgOptions opts;
    opts.snapshot_times_s = request.auto_snapshots ? observer::suggested_snapshot_times(run) : request.snapshot_times_s;
    opts.panels_per_row = request.panels_per_row;
    opts.title = request.title;
    ok = write_file(*svg_path, observer::trajectory_svg(run, opts)) && ok;
    if (ok && request.png) {
      fs::path png = *svg_path;
      png.replace_extension(".png");
      // A missing converter is reported but is not a failure: the SVG is the figure.
      svg_to_png(*svg_path, png);
    }
  }
  if (replay_path) ok = write_file(*replay_path, observer::replay_html(run)) && ok;
  if (request.mcap) {
    const fs::path mcap_path = request.run_dir / "run.mcap";
    try {
      const auto counts = observer::write_run_mcap(run, mcap_path);
      spdlog::info("wrote {} ({} messages on {} channels)", mcap_path.string(), counts.messages, counts.channels);
    } catch (const std::exception& e) {
      spdlog::error("cannot write {}: {}", mcap_path.string(), e.what());
      ok = false;
    }
  }
  return ok ? 0 : 1;
}

}  // namespace shoal::plot
