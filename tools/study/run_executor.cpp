#include "run_executor.hpp"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "engine_fingerprint.hpp"
#include "progress.hpp"
#include "study_io.hpp"
#include "shoal/world/scenario_loader.hpp"
#include "sim_runner.hpp"

namespace shoal::study {
namespace {

namespace fs = std::filesystem;

// written after a run finished, so its absence also marks an interrupted run
constexpr const char* kStudyMarker = "study_run.json";

}  // namespace

std::string outcome_text(const RunRow& r) {
  if (r.success) return fmt::format("success, escape {:.1f} s, {:.2f} kJ", r.escape_time_s.value_or(0.0), r.energy_kj);
  std::string why;
  auto add = [&why](const std::string& s) { why += (why.empty() ? ": " : ", ") + s; };
  if (!r.escape_time_s) add("never escaped");
  if (r.collisions) add(fmt::format("{} collision{}", r.collisions, r.collisions == 1 ? "" : "s"));
  if (r.lost_members) add(fmt::format("{} lost", r.lost_members));
  return "no success" + why;
}

std::string totals_text(std::size_t planned, const ExecReport& report) {
  return fmt::format("{} runs: executed {}, reused {}, errors {} ({:.1f} s)", planned, report.executed, report.reused,
                     report.errors.size(), report.wall_s);
}

RunRow row_identity(const RunSpec& spec) {
  RunRow r;
  r.family = spec.scenario.family;
  r.case_seed = spec.scenario.seed;
  r.case_name = spec.scenario.name;
  r.method = std::string(agent::to_string(spec.method));
  r.overrides = spec.overrides;
  r.run_dir = spec.run_dir.generic_string();
  return r;
}

std::optional<RunRow> finished_run(const fs::path& study_dir, const RunSpec& spec) {
  const fs::path dir = study_dir / spec.run_dir;
  const auto summary = read_file_text(dir / "summary.json");
  if (!summary) return std::nullopt;
  const auto scenario = read_file_text(dir / "scenario.yaml");
  if (!scenario || *scenario != spec.scenario.yaml) return std::nullopt;
  RunRow row = row_identity(spec);
  try {
    read_summary_json(*summary, (dir / "summary.json").string(), row);
  } catch (const std::exception&) {
    return std::nullopt;  // torn or foreign file: run it again
  }
  // summary.json names the method and the parameter digest the run used
  if (row.params_sha256 != spec.params_sha256 || !row.complete) return std::nullopt;
  const auto method = nlohmann::json::parse(*summary).value("method", std::string());
  if (method != agent::to_string(spec.method)) return std::nullopt;
  // and the marker says which engine made it (the code, not only the parameters, must match)
  const auto marker = read_file_text(dir / kStudyMarker);
  if (!marker) return std::nullopt;
  const auto m = nlohmann::json::parse(*marker, nullptr, false);
  if (m.is_discarded() || !m.is_object() || m.value("engine", std::string()) != engine_fingerprint()) return std::nullopt;
  row.engine = std::string(engine_fingerprint());
  return row;
}

ExecReport execute_runs(const fs::path& study_dir, const std::vector<RunSpec>& plan, const ExecOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  ExecReport report;
  std::vector<std::optional<RunRow>> rows(plan.size());
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!opt.fresh) rows[i] = finished_run(study_dir, plan[i]);
    if (rows[i]) {
      ++report.reused;
    } else {
      todo.push_back(i);
    }
  }
  spdlog::log(opt.progress_out == stderr ? spdlog::level::info : spdlog::level::debug,
              "{} runs: {} already done (reused), {} to run on {} thread(s)", plan.size(), report.reused, todo.size(),
              opt.jobs);

  Progress progress(todo.size(), opt.tty, opt.progress_out);
  std::atomic<std::size_t> next{0};
  std::mutex errors_mutex;
  auto worker = [&] {
    for (std::size_t k = next++; k < todo.size(); k = next++) {
      const std::size_t i = todo[k];
      const RunSpec& spec = plan[i];
      const fs::path dir = study_dir / spec.run_dir;
      const std::string what = fmt::format("{} {}{}", spec.scenario.name, agent::to_string(spec.method),
                                           spec.overrides.empty() ? "" : " " + spec.overrides);
      try {
        std::error_code ec;
        fs::remove_all(dir, ec);  // a stale or torn run must not leave files behind
        const auto scenario = world::parse_scenario(spec.scenario.yaml, spec.scenario.name + ".yaml");
        tools::SimOptions sim;
        sim.method = spec.method;
        sim.pictures = false;
        tools::run_simulation(scenario, spec.params, sim, dir);
        nlohmann::ordered_json marker;
        marker["engine"] = engine_fingerprint();
        marker["method"] = agent::to_string(spec.method);
        marker["params_sha256"] = spec.params_sha256;
        marker["overrides"] = spec.overrides;
        write_file_atomic(dir / kStudyMarker, marker.dump(2) + "\n");
        auto row = finished_run(study_dir, spec);
        if (!row) throw std::runtime_error("the run wrote no matching summary.json");
        progress.finished(what, outcome_text(*row));
        rows[i] = std::move(row);
      } catch (const std::exception& e) {
        progress.finished(what, std::string("error: ") + e.what());
        std::lock_guard lock(errors_mutex);
        report.errors.push_back(fmt::format("{}: {}", spec.run_dir.generic_string(), e.what()));
      }
    }
  };
  std::vector<std::thread> threads;
  const int n = std::max(1, std::min<int>(opt.jobs, static_cast<int>(todo.size())));
  for (int t = 0; t < n && !todo.empty(); ++t) threads.emplace_back(worker);
  // on a terminal the clock keeps moving between finished runs
  std::atomic<bool> all_done{false};
  std::thread ticker;
  if (opt.tty && !todo.empty()) {
    ticker = std::thread([&] {
      while (!all_done) {
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        progress.redraw();
      }
    });
  }
  for (auto& t : threads) t.join();
  all_done = true;
  if (ticker.joinable()) ticker.join();
  progress.close();

  for (auto& r : rows) {
    if (r) report.rows.push_back(std::move(*r));
  }
  report.executed = todo.size() - report.errors.size();
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace shoal::study
