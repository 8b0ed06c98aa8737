#include "shoal/observer/replay_html.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string_view>

#include <nlohmann/json.hpp>

#include "shoal/observer/generated/replay_template.hpp"
#include "shoal/observer/markup_escape.hpp"
#include "shoal/observer/trajectory_svg.hpp"
#include "shoal/world/shape.hpp"

namespace shoal::observer {

namespace {

using nlohmann::json;

constexpr std::string_view kDataToken = "__SHOAL_RUN_DATA__";
constexpr std::string_view kTitleToken = "__SHOAL_TITLE__";
// Landscape magnitudes are kept over this many decades below the frame's maximum.
constexpr double kLandscapeDecades = 8.0;

/// Metres (or seconds, radians) to integer thousandths: 1 mm, 1 ms, 1 mrad.
std::int64_t milli(double v) { return std::isfinite(v) ? std::llround(v * 1000.0) : 0; }

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t n = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += kAlphabet[n & 63];
  }
  if (i + 1 == bytes.size()) {
    const std::uint32_t n = bytes[i] << 16;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const std::uint32_t n = (bytes[i] << 16) | (bytes[i + 1] << 8);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += '=';
  }
  return out;
}

/// Signed log quantisation to int8: q = sign(v) * 127 * (log10(|v|/scale) + D) / D,
/// 0 below scale * 10^-D. The page inverts it for both its log and linear views.
std::vector<std::uint8_t> quantise_landscape(const std::vector<double>& activity, double scale) {
  std::vector<std::uint8_t> q(activity.size(), 0);
  if (!(scale > 0.0)) return q;
  for (std::size_t i = 0; i < activity.size(); ++i) {
    const double v = activity[i];
    if (!std::isfinite(v) || v == 0.0) continue;
    const double level = (std::log10(std::abs(v) / scale) + kLandscapeDecades) / kLandscapeDecades;
    if (level <= 0.0) continue;
    const int magnitude = std::clamp(static_cast<int>(std::lround(127.0 * level)), 0, 127);
    const int signed_q = v > 0.0 ? magnitude : -magnitude;
    q[i] = static_cast<std::uint8_t>(static_cast<std::int8_t>(signed_q));
  }
  return q;
}

std::vector<std::size_t> pick_frames(std::size_t count, std::size_t stride) {
  std::vector<std::size_t> frames;
  if (count == 0) return frames;
  for (std::size_t k = 0; k < count; k += stride) frames.push_back(k);
  if (frames.back() != count - 1) frames.push_back(count - 1);
  return frames;
}

json build_data(const RunRecord& run, const ReplayOptions& opts) {
  json notes = json::array();
  const RunInfo& info = run.info;

  std::set<std::uint32_t> id_set(info.robot_ids.begin(), info.robot_ids.end());
  for (const auto& s : run.states) {
    for (const auto& r : s.robots) id_set.insert(r.id);
  }
  const std::vector<std::uint32_t> ids(id_set.begin(), id_set.end());

  const std::size_t samples = std::max<std::size_t>(1, ids.size()) * run.states.size();
  const std::size_t budget = std::max<std::size_t>(1, opts.max_robot_samples);
  const std::size_t stride = samples > budget ? (samples + budget - 1) / budget : 1;
  const std::vector<std::size_t> frames = pick_frames(run.states.size(), stride);
  if (stride > 1) {
    notes.push_back("Subsampled for size: 1 in every " + std::to_string(stride) + " steps shown (" +
                    std::to_string(frames.size()) + " of " + std::to_string(run.states.size()) + ").");
  }

  json j;
  j["format"] = "shoal.replay/1";
  j["info"] = {{"scenario", info.scenario_name},
               {"method", info.method},
               {"seed", info.seed},
               {"arena", {milli(info.arena.width), milli(info.arena.height)}},
               {"dt", milli(info.dt_s)},
               {"robot_radius", milli(info.robot_radius)},
               {"sensing_range", milli(info.sensing_range)},
               {"safe_distance", milli(info.danger_radius)},
               {"robot_ids", ids}};

  json obstacles = json::array();
  for (const auto& o : info.obstacles) {
    // [x, y, radius, vx, vy, bounce, moves, outline]: the outline relative to (x, y), flat x, y pairs
    // (empty for a circle)
    json outline = json::array();
    if (o.shape != ShapeKind::Circle) {
      for (const Vec2& p : world::outline(world::shape_at(o, 0.0, 0.0), 0.02)) {
        outline.push_back(milli(p.x));
        outline.push_back(milli(p.y));
      }
    }
    obstacles.push_back({milli(o.x), milli(o.y), milli(o.radius), milli(o.vx), milli(o.vy), o.bounce ? 1 : 0,
                         moves(o) ? 1 : 0, outline});
  }
  j["obstacles"] = obstacles;
  json threats = json::array();
  for (const auto& t : info.threats) threats.push_back({milli(t.x), milli(t.y), milli(t.appear_at_s)});
  j["threats"] = threats;

  json times = json::array();
  json steps = json::array();
  for (const auto k : frames) {
    times.push_back(milli(run.states[k].time_s));
    steps.push_back(run.states[k].step);
  }
  j["t"] = times;
  j["step"] = steps;
  j["total_steps"] = run.states.size();
  j["stride"] = stride;

  // Robots column-wise (one array per quantity) so the page indexes by frame.
  json robots = json::array();
  for (const auto id : ids) {
    json x = json::array(), y = json::array(), h = json::array(), m = json::array(), k = json::array(),
         a = json::array(), lost = json::array();
    bool any_lost = false;
    for (const auto f : frames) {
      const auto& rs = run.states[f].robots;
      const auto it = std::lower_bound(rs.begin(), rs.end(), id, [](const RobotState& r, std::uint32_t v) { return r.id < v; });
      const RobotState* r = (it != rs.end() && it->id == id) ? &*it : nullptr;
      if (r == nullptr) {  // tolerate unsorted input
        const auto lin = std::find_if(rs.begin(), rs.end(), [id](const RobotState& s) { return s.id == id; });
        if (lin != rs.end()) r = &*lin;
      }
      if (r == nullptr) {
        x.push_back(nullptr), y.push_back(nullptr), h.push_back(nullptr), m.push_back(nullptr), k.push_back(nullptr),
            a.push_back(nullptr), lost.push_back(0);
        continue;
      }
      x.push_back(milli(r->x));
      y.push_back(milli(r->y));
      h.push_back(milli(r->heading));
      m.push_back(static_cast<int>(r->mode));
      k.push_back(r->hierarchy);
      a.push_back(milli(r->alpha_attraction));
      const bool is_lost = r->status == RobotStatus::Lost;
      any_lost = any_lost || is_lost;
      lost.push_back(is_lost ? 1 : 0);
    }
    json robot = {{"id", id}, {"x", x}, {"y", y}, {"h", h}, {"m", m}, {"k", k}, {"a", a}};
    if (any_lost) robot["lost"] = lost;
    robots.push_back(robot);
  }
  j["robots"] = robots;

  json moving = json::array();
  bool exact = true;
  for (std::size_t i = 0; i < info.obstacles.size(); ++i) {
    const auto& o = info.obstacles[i];
    if (!moves(o)) continue;
    json x = json::array(), y = json::array();
    for (const auto f : frames) {
      bool e = false;
      const Point p = obstacle_position(run, f, i, &e);
      exact = exact && e;
      x.push_back(milli(p.x));
      y.push_back(milli(p.y));
    }
    moving.push_back({{"index", i}, {"x", x}, {"y", y}});
  }
  if (!exact) notes.push_back("Moving obstacle positions were not recorded; drawn at constant velocity.");
  j["moving"] = moving;

  json events = json::array();
  std::size_t event_count = 0;
  for (const auto& s : run.states) {
    for (const auto& e : s.events) {
      ++event_count;
      if (events.size() >= opts.max_events) continue;
      events.push_back({milli(s.time_s), std::string(to_string(e.kind)), e.robot_id, e.other, e.detail});
    }
  }
  if (event_count > events.size()) {
    notes.push_back("Event log shows the first " + std::to_string(events.size()) + " of " +
                    std::to_string(event_count) + " events.");
  }
  j["events"] = events;

  // Landscapes: quantised int8 in base64, subsampled per robot to the cell budget.
  json landscapes = json::object();
  std::size_t robots_with_data = 0;
  for (const auto& [id, lf] : run.landscapes) robots_with_data += lf.empty() ? 0 : 1;
  for (const auto& [id, lf] : run.landscapes) {
    if (lf.empty()) continue;
    std::size_t cells = 0;
    for (const auto& f : lf) cells += f.activity.size();
    const std::size_t share = std::max<std::size_t>(1, opts.max_landscape_cells / robots_with_data);
    const std::size_t lstride = cells > share ? (cells + share - 1) / share : 1;
    if (lstride > 1) {
      notes.push_back("Landscape of robot " + std::to_string(id) + ": 1 in every " + std::to_string(lstride) +
                      " recorded frames kept (of " + std::to_string(lf.size()) + ").");
    }
    json list = json::array();
    for (const auto k : pick_frames(lf.size(), lstride)) {
      const LandscapeFrame& f = lf[k];
      if (f.width <= 0 || f.height <= 0 ||
          f.activity.size() != static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height)) {
        continue;  // a malformed frame is skipped, not drawn wrongly
      }
      double scale = 0.0;
      for (const double v : f.activity) {
        if (std::isfinite(v)) scale = std::max(scale, std::abs(v));
      }
      // Time of the step: the state's own stamp when we have it, else step * dt.
      double t = static_cast<double>(f.step) * info.dt_s;
      for (const auto& s : run.states) {
        if (s.step == f.step) {
          t = s.time_s;
          break;
        }
        if (s.step > f.step) break;
      }
      list.push_back({{"step", f.step},
                      {"t", milli(t)},
                      {"w", f.width},
                      {"h", f.height},
                      {"ox", milli(f.origin_x)},
                      {"oy", milli(f.origin_y)},
                      {"cs", milli(f.cell_size)},
                      {"scale", scale},
                      {"q", base64(quantise_landscape(f.activity, scale))}});
    }
    if (!list.empty()) landscapes[std::to_string(id)] = list;
  }
  j["landscapes"] = landscapes;
  j["landscape_decades"] = kLandscapeDecades;
  j["notes"] = notes;
  return j;
}

}  // namespace

std::string replay_data_json(const RunRecord& run, const ReplayOptions& opts) {
  return build_data(run, opts).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string replay_html(const RunRecord& run, const ReplayOptions& opts) {
  std::string data = replay_data_json(run, opts);
  // Inside <script type="application/json"> only "</" can end the element early;
  // "<\/" is the same JSON string.
  std::string safe;
  safe.reserve(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data[i] == '<' && i + 1 < data.size() && data[i + 1] == '/') {
      safe += "<\\/";
      ++i;
    } else {
      safe += data[i];
    }
  }
  std::string title = "shoal replay";
  if (!run.info.scenario_name.empty()) title += " \xE2\x80\x94 " + run.info.scenario_name;

  std::string page(assets::replay_template());
  const auto data_at = page.find(kDataToken);
  if (data_at != std::string::npos) page.replace(data_at, kDataToken.size(), safe);
  // The title token comes before the data in the template; replace only there.
  const auto title_at = page.find(kTitleToken);
  if (title_at != std::string::npos && (data_at == std::string::npos || title_at < data_at)) {
    page.replace(title_at, kTitleToken.size(), escape_markup(title));
  }
  return page;
}

}  // namespace shoal::observer
