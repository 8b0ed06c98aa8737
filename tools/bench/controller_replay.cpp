// shoal-bench-controller: the controllers' CPU per robot-step, alone. It runs
// a scenario once with world and controllers in one process (as shoal-sim),
// keeping every view; then it feeds the same views, in the same order, to
// fresh controllers and takes the CPU time of that replay (thread CPU time,
// so that other processes on the machine do not count). The controllers are
// deterministic, so the replay makes the run's decisions again: the digest of
// every command (all fields, bit for bit) tells whether a change to the
// controllers altered any decision of the run.
//   shoal-bench-controller --scenario FILE [--method M] [--params FILE] [--set K=V]... [--repeat R]

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <time.h>

#include <CLI/CLI.hpp>

#include "shoal/agent/controller.hpp"
#include "shoal/agent/param_overrides.hpp"
#include "shoal/agent/params_io.hpp"
#include "shoal/cli/usage.hpp"
#include "shoal/world/scenario_loader.hpp"
#include "shoal/world/world.hpp"

namespace {

using Clock = std::chrono::steady_clock;

/// CPU time of this thread [s]: what the controllers cost, whatever else the machine runs.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// FNV-1a over the bytes of every field of every command.
class Digest {
 public:
  template <class T>
  void add(const T& v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (unsigned char c : b) h_ = (h_ ^ c) * 1099511628211ULL;
  }
  void add(const shoal::Command& c) {
    add(c.robot_id);
    add(c.step);
    add(c.heading);
    add(c.speed);
    add(static_cast<int>(c.mode));
    add(c.hierarchy);
    add(c.alpha_attraction);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ULL;
};

struct Recording {
  std::size_t robots = 0;
  std::vector<std::vector<shoal::SensorView>> steps;  ///< views of every robot, per step
  std::uint64_t digest = 0;                            ///< of the run's own commands
};

Recording record(const shoal::world::Scenario& scenario, shoal::agent::Method method,
                 const shoal::agent::AgentParams& params) {
  shoal::world::World w(scenario);
  Recording rec;
  rec.robots = w.robot_count();
  std::vector<std::unique_ptr<shoal::agent::Controller>> controllers;
  for (std::size_t i = 0; i < w.robot_count(); ++i) controllers.push_back(shoal::agent::make_controller(method, params));
  std::vector<std::optional<shoal::Command>> commands(w.robot_count());
  Digest d;
  while (!w.finished()) {
    auto& views = rec.steps.emplace_back();
    for (std::size_t i = 0; i < w.robot_count(); ++i) {
      views.push_back(w.sense(i));
      commands[i] = controllers[i]->step(views.back());
      d.add(*commands[i]);
    }
    w.advance(commands);
  }
  rec.digest = d.value();
  return rec;
}

constexpr std::array<const char*, 3> kModeNames{"align", "follow", "escape"};
int mode_slot(shoal::Mode m) {
  switch (m) {
    case shoal::Mode::Align: return 0;
    case shoal::Mode::Follow: return 1;
    case shoal::Mode::Escape: return 2;
  }
  return 0;
}

struct Replay {
  double seconds = 0.0;                   ///< CPU time of the replay: step() calls and the loop around them
  std::array<double, 3> mode_seconds{};   ///< wall time in step() by the mode of the command returned
  std::array<std::int64_t, 3> mode_steps{};
  std::uint64_t digest = 0;
};

Replay replay(const Recording& rec, shoal::agent::Method method, const shoal::agent::AgentParams& params) {
  std::vector<std::unique_ptr<shoal::agent::Controller>> controllers;
  for (std::size_t i = 0; i < rec.robots; ++i) controllers.push_back(shoal::agent::make_controller(method, params));
  Replay r;
  Digest d;
  const double cpu0 = thread_cpu_seconds();
  for (const auto& views : rec.steps) {
    for (std::size_t i = 0; i < views.size(); ++i) {
      const auto t0 = Clock::now();
      const shoal::Command c = controllers[i]->step(views[i]);
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      r.mode_seconds[mode_slot(c.mode)] += s;
      ++r.mode_steps[mode_slot(c.mode)];
      d.add(c);
    }
  }
  r.seconds = thread_cpu_seconds() - cpu0;
  r.digest = d.value();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "shoal-bench-controller: the controllers' CPU per robot-step of one scenario run, replayed from its views "
      "(JSON on stdout), and the digest of every command they gave"};
  std::string scenario_file, params_file, method_name = "shoal";
  std::vector<std::string> sets;
  int repeat = 5;
  app.add_option("--scenario", scenario_file, "scenario YAML")->required()->check(CLI::ExistingFile);
  app.add_option("--params", params_file, "agent parameters YAML (default: built-in defaults)")->check(CLI::ExistingFile);
  app.add_option("--method", method_name, std::string("controller method: ") + std::string(shoal::agent::method_names()))
      ->capture_default_str();
  app.add_option("--set", sets, "override one parameter, KEY=VALUE (as shoal-sim --set); repeatable")
      ->allow_extra_args(false);
  app.add_option("--repeat", repeat, "replays to time; the fastest is reported")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  if (const auto code = shoal::cli::parse(app, argc, argv)) return *code;

  const auto method = shoal::agent::method_from_string(method_name);
  if (!method) {
    std::fprintf(stderr, "shoal-bench-controller: --method: '%s' is not one of %s\n", method_name.c_str(),
                 std::string(shoal::agent::method_names()).c_str());
    return 2;
  }
  shoal::world::Scenario scenario;
  shoal::agent::AgentParams params;
  try {
    scenario = shoal::world::load_scenario(scenario_file);
    params = shoal::agent::apply_overrides(shoal::agent::load_method_params(*method, params_file),
                                           shoal::agent::parse_overrides(sets));
    if (const auto why = shoal::agent::method_params_conflict(*method, params); !why.empty()) {
      throw shoal::agent::ParamsError("--method " + method_name + ": " + why);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shoal-bench-controller: %s\n", e.what());
    return 2;
  }
  try {
    const Recording rec = record(scenario, *method, params);
    std::optional<Replay> best;
    for (int k = 0; k < repeat; ++k) {
      Replay r = replay(rec, *method, params);
      if (r.digest != rec.digest) {
        std::fprintf(stderr, "shoal-bench-controller: the replay gave other commands than the run (not deterministic)\n");
        return 1;
      }
      if (!best || r.seconds < best->seconds) best = r;
    }
    const std::int64_t robot_steps = static_cast<std::int64_t>(rec.steps.size() * rec.robots);
    std::printf("{\"scenario\": \"%s\", \"method\": \"%s\", \"overrides\": \"%s\", \"robots\": %zu, \"steps\": %zu, "
                "\"repeats\": %d, \"ns_per_robot_step\": %.1f, \"us_per_step\": %.2f",
                scenario.name.c_str(), method_name.c_str(),
                shoal::agent::overrides_label(shoal::agent::parse_overrides(sets)).c_str(), rec.robots,
                rec.steps.size(), repeat, 1e9 * best->seconds / static_cast<double>(robot_steps),
                1e6 * best->seconds / static_cast<double>(rec.steps.size()));
    for (std::size_t m = 0; m < kModeNames.size(); ++m) {
      const auto n = best->mode_steps[m];
      std::printf(", \"%s_robot_steps\": %lld, \"%s_ns_per_robot_step\": %.1f", kModeNames[m],
                  static_cast<long long>(n), kModeNames[m],
                  n > 0 ? 1e9 * best->mode_seconds[m] / static_cast<double>(n) : 0.0);
    }
    std::printf(", \"digest\": \"%016llx\"}\n", static_cast<unsigned long long>(rec.digest));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shoal-bench-controller: %s\n", e.what());
    return 1;
  }
  return 0;
}
