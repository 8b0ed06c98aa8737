#include "record_continuity.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

namespace shoal::observer_app {

bool RecordContinuity::accept(std::int64_t step) {
  if (step <= last_step_) {
    ++duplicates_;
    return false;
  }
  if (step > last_step_ + 1) gaps_.push_back({last_step_ + 1, step - 1});
  last_step_ = step;
  if (awaiting_catch_up_ && !outages_.empty()) {
    outages_.back().caught_up_at = step;
    awaiting_catch_up_ = false;
  }
  return true;
}

void RecordContinuity::link_down(std::string began_utc, double since_start_s) {
  if (down_since_s_) return;
  down_since_s_ = since_start_s;
  outages_.push_back({std::move(began_utc), std::nullopt, last_step_, std::nullopt});
  awaiting_catch_up_ = false;
}

void RecordContinuity::link_up(double since_start_s) {
  if (!down_since_s_) return;
  outages_.back().away_s = since_start_s - *down_since_s_;
  down_since_s_.reset();
  awaiting_catch_up_ = true;
}

void RecordContinuity::run_ended_at(std::int64_t steps) {
  if (steps - 1 > last_step_) gaps_.push_back({last_step_ + 1, steps - 1});
}

void RecordContinuity::world_not_heard_again() { gaps_.push_back({last_step_ + 1, std::nullopt}); }

namespace {
// step x dt without the binary noise of the product (4.1, not 4.1000000000000005)
double time_of(std::int64_t step, double dt_s) { return std::round(static_cast<double>(step) * dt_s * 1e9) / 1e9; }
}  // namespace

std::string to_json(const RecordContinuity& c, double dt_s) {
  nlohmann::ordered_json j;
  j["schema"] = "shoal.world_link/1";
  j["complete"] = c.complete();
  j["last_step"] = c.last_step();
  j["repeats_dropped"] = c.duplicates();
  auto outages = nlohmann::ordered_json::array();
  for (const auto& o : c.outages()) {
    nlohmann::ordered_json x;
    x["began_utc"] = o.began_utc;
    x["away_s"] = o.away_s ? nlohmann::ordered_json(*o.away_s) : nlohmann::ordered_json(nullptr);
    x["last_step_before"] = o.last_step_before;
    x["caught_up_at_step"] = o.caught_up_at ? nlohmann::ordered_json(*o.caught_up_at) : nlohmann::ordered_json(nullptr);
    outages.push_back(x);
  }
  j["outages"] = outages;
  auto gaps = nlohmann::ordered_json::array();
  for (const auto& g : c.gaps()) {
    nlohmann::ordered_json x;
    x["from_step"] = g.from_step;
    x["to_step"] = g.to_step ? nlohmann::ordered_json(*g.to_step) : nlohmann::ordered_json(nullptr);
    x["from_time_s"] = time_of(g.from_step, dt_s);
    x["to_time_s"] = g.to_step ? nlohmann::ordered_json(time_of(*g.to_step, dt_s)) : nlohmann::ordered_json(nullptr);
    gaps.push_back(x);
  }
  j["gaps"] = gaps;
  return j.dump(2) + "\n";
}

}  // namespace shoal::observer_app
