#include "shoal/observer/trajectory_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>

#include "shoal/observer/markup_escape.hpp"
#include "shoal/world/shape.hpp"

namespace shoal::observer {

namespace {

constexpr std::string_view kStaticObstacleFill = "#8c8c8c";
constexpr std::string_view kMovingObstacleFill = "#f08c28";  // orange, as the paper's moving robot
constexpr std::string_view kThreatColour = "#6a1b9a";
constexpr std::string_view kLostColour = "#9e9e9e";

// printf-style append; SVG numbers need no more than this.
void append(std::string& out, const char* format, ...) __attribute__((format(printf, 2, 3)));
void append(std::string& out, const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  if (n < 0) return;
  if (static_cast<std::size_t>(n) < sizeof buffer) {
    out.append(buffer, static_cast<std::size_t>(n));
    return;
  }
  std::string big(static_cast<std::size_t>(n) + 1, '\0');
  va_start(args, format);
  std::vsnprintf(big.data(), big.size(), format, args);
  va_end(args);
  big.pop_back();
  out += big;
}

/// Folds x into [lo, hi] as a ball bouncing between two walls would.
double reflect(double x, double lo, double hi) {
  const double span = hi - lo;
  if (span <= 0.0) return std::clamp(x, std::min(lo, hi), std::max(lo, hi));
  double u = std::fmod(x - lo, 2.0 * span);
  if (u < 0.0) u += 2.0 * span;
  return lo + (u <= span ? u : 2.0 * span - u);
}

/// A "nice" length (1, 2 or 5 times a power of ten) close to `target`.
double nice_length(double target) {
  if (!(target > 0.0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * p <= target) return m * p;
  }
  return p;
}

std::string format_length(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g m", metres);
  return buffer;
}

std::string format_time(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f s", seconds);
  return buffer;
}

struct TrackPoint {
  std::size_t state = 0;
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  Mode mode = Mode::Align;
  RobotStatus status = RobotStatus::Active;
};

/// Every robot's samples in state order, by id.
std::map<std::uint32_t, std::vector<TrackPoint>> robot_tracks(const RunRecord& run) {
  std::map<std::uint32_t, std::vector<TrackPoint>> tracks;
  for (const auto id : run.info.robot_ids) tracks[id];
  for (std::size_t k = 0; k < run.states.size(); ++k) {
    for (const RobotState& r : run.states[k].robots) {
      tracks[r.id].push_back({k, r.x, r.y, r.heading, r.mode, r.status});
    }
  }
  return tracks;
}

/// Page geometry of one panel: world metres to SVG pixels (y up in the world).
struct PanelFrame {
  double left = 0.0;
  double top = 0.0;
  double scale = 1.0;  // px per metre
  double arena_w = 0.0;
  double arena_h = 0.0;
  double px(double x) const { return left + x * scale; }
  double py(double y) const { return top + (arena_h - y) * scale; }
};

class FigureWriter {
 public:
  FigureWriter(const RunRecord& run, const SvgOptions& opts)
      : run_(run), opts_(opts), tracks_(robot_tracks(run)) {
    arena_w_ = run.info.arena.width > 0.0 ? run.info.arena.width : 1.0;
    arena_h_ = run.info.arena.height > 0.0 ? run.info.arena.height : 1.0;
    panel_w_ = opts.panel_width_px > 50.0 ? opts.panel_width_px : 50.0;
    scale_ = panel_w_ / arena_w_;
    panel_h_ = arena_h_ * scale_;
    for (std::size_t i = 0; i < run.info.obstacles.size(); ++i) {
      const ObstacleInfo& o = run.info.obstacles[i];
      if (moves(o)) moving_.push_back(i);
    }
    for (const auto& [id, track] : tracks_) {
      for (const auto& p : track) {
        if (p.status == RobotStatus::Lost) any_lost_ = true;
      }
    }
  }

  std::string write() {
    const std::vector<Panel> panels = plan_panels();
    const int per_row = std::max(1, std::min<int>(opts_.panels_per_row, static_cast<int>(panels.size())));
    const int rows = (static_cast<int>(panels.size()) + per_row - 1) / per_row;
    const double cell_w = kAxisLeft + panel_w_ + kGap;
    const double cell_h = panel_h_ + kAxisBottom + kCaption + kGap;
    const double width = kMargin * 2 + per_row * cell_w - kGap;
    const double legend_top = kMargin + kTitle + rows * cell_h;
    const double height = legend_top + kLegend + kMargin;

    std::string out;
    out.reserve(64 * 1024);
    append(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    append(out,
           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
           "viewBox=\"0 0 %.0f %.0f\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n",
           width, height, width, height);
    append(out, "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"#ffffff\"/>\n", width, height);
    append(out, "<title>%s</title>\n", escape_markup(title(), MarkupEscape::StrictXml).c_str());
    append(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"16\" font-weight=\"bold\">%s</text>\n", kMargin,
           kMargin + 18.0, escape_markup(title(), MarkupEscape::StrictXml).c_str());
    if (!fallback_note_.empty()) {
      append(out, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" fill=\"#555\">%s</text>\n", kMargin,
             kMargin + 34.0, escape_markup(fallback_note_, MarkupEscape::StrictXml).c_str());
    }
    for (std::size_t p = 0; p < panels.size(); ++p) {
      const int row = static_cast<int>(p) / per_row;
      const int col = static_cast<int>(p) % per_row;
      PanelFrame frame;
      frame.left = kMargin + col * cell_w + kAxisLeft;
      frame.top = kMargin + kTitle + row * cell_h;
      frame.scale = scale_;
      frame.arena_w = arena_w_;
      frame.arena_h = arena_h_;
      write_panel(out, panels[p], frame, p);
    }
    write_legend(out, kMargin, legend_top + 8.0);
    out += "</svg>\n";
    return out;
  }

 private:
  static constexpr double kMargin = 16.0;
  static constexpr double kTitle = 44.0;
  static constexpr double kAxisLeft = 34.0;
  static constexpr double kAxisBottom = 22.0;
  static constexpr double kCaption = 22.0;
  static constexpr double kGap = 18.0;
  static constexpr double kLegend = 44.0;

  struct Panel {
    std::string label;            // "(a)" or ""
    std::size_t state = 0;        // index into run.states (valid when has_state)
    bool has_state = false;
    double time_s = 0.0;
  };

  std::vector<Panel> plan_panels() {
    std::vector<Panel> panels;
    const bool has_states = !run_.states.empty();
    if (opts_.snapshot_times_s.empty()) {
      Panel p;
      p.has_state = has_states;
      p.state = has_states ? run_.states.size() - 1 : 0;
      p.time_s = has_states ? run_.states.back().time_s : 0.0;
      panels.push_back(p);
    } else {
      for (std::size_t i = 0; i < opts_.snapshot_times_s.size(); ++i) {
        Panel p;
        p.label = panel_label(i);
        p.has_state = has_states;
        if (has_states) {
          p.state = state_index_at(run_, opts_.snapshot_times_s[i]);
          p.time_s = run_.states[p.state].time_s;
        }
        panels.push_back(p);
      }
    }
    for (const auto& p : panels) ghost_states_.push_back(p.state);
    note_fallback(panels);
    return panels;
  }

  static std::string panel_label(std::size_t i) {
    std::string s = "(";
    if (i < 26) {
      s += static_cast<char>('a' + i);
    } else {
      s += std::to_string(i + 1);
    }
    return s + ")";
  }

  void note_fallback(const std::vector<Panel>& panels) {
    if (moving_.empty() || run_.states.empty()) return;
    bool exact = true;
    for (const auto i : moving_) {
      for (const auto& p : panels) {
        bool e = false;
        obstacle_position(run_, p.state, i, &e);
        exact = exact && e;
      }
    }
    if (!exact) {
      fallback_note_ = "moving obstacles: positions not recorded, drawn at constant velocity";
    }
  }

  std::string title() const {
    if (!opts_.title.empty()) return opts_.title;
    std::string t = run_.info.scenario_name.empty() ? std::string("run") : run_.info.scenario_name;
    if (!run_.info.method.empty()) t += " \xE2\x80\x94 " + run_.info.method;  // em dash
    t += " \xE2\x80\x94 " + std::to_string(tracks_.size()) + " robots";
    t += ", seed " + std::to_string(run_.info.seed);
    return t;
  }

  void write_panel(std::string& out, const Panel& panel, const PanelFrame& f, std::size_t index) {
    const double right = f.px(arena_w_);
    const double bottom = f.py(0.0);
    append(out, "<g class=\"panel\" data-time=\"%.3f\">\n", panel.time_s);
    append(out, "<clipPath id=\"arena-clip-%zu\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"/></clipPath>\n",
           index, f.left, f.top, panel_w_, panel_h_);
    append(out, "<rect class=\"arena\" x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"#fbfbf8\" stroke=\"#000\" stroke-width=\"1\"/>\n",
           f.left, f.top, panel_w_, panel_h_);
    write_axes(out, f);
    append(out, "<g clip-path=\"url(#arena-clip-%zu)\">\n", index);
    write_obstacles(out, panel, f);
    write_threats(out, panel, f);
    if (panel.has_state) {
      write_trails(out, panel, f);
      write_robots(out, panel, f);
    }
    out += "</g>\n";
    write_scale_bar(out, f);
    std::string caption = panel.label.empty() ? std::string() : panel.label + " ";
    caption += "t = " + format_time(panel.time_s);
    if (panel.label.empty() && panel.has_state) caption += " (end of run)";
    if (!panel.has_state) caption += " (no steps recorded)";
    append(out, "<text class=\"caption\" x=\"%.2f\" y=\"%.2f\" font-size=\"13\" text-anchor=\"middle\">%s</text>\n",
           (f.left + right) / 2.0, bottom + kAxisBottom + 16.0,
           escape_markup(caption, MarkupEscape::StrictXml).c_str());
    out += "</g>\n";
  }

  void write_axes(std::string& out, const PanelFrame& f) const {
    const double step = nice_length(std::max(arena_w_, arena_h_) / 5.0);
    out += "<g class=\"axes\" font-size=\"10\" fill=\"#333\">\n";
    for (double x = 0.0; x <= arena_w_ + 1e-9; x += step) {
      append(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#000\"/>", f.px(x), f.py(0.0),
             f.px(x), f.py(0.0) + 4.0);
      append(out, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">%g</text>\n", f.px(x), f.py(0.0) + 15.0, x);
    }
    for (double y = 0.0; y <= arena_h_ + 1e-9; y += step) {
      append(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#000\"/>", f.left - 4.0, f.py(y),
             f.left, f.py(y));
      append(out, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\">%g</text>\n", f.left - 6.0, f.py(y) + 3.5, y);
    }
    out += "</g>\n";
  }

  void write_scale_bar(std::string& out, const PanelFrame& f) const {
    const double length = nice_length(arena_w_ / 5.0);
    const double x1 = f.px(arena_w_) - 10.0 - length * f.scale;
    const double x2 = f.px(arena_w_) - 10.0;
    const double y = f.py(0.0) - 10.0;
    append(out,
           "<g class=\"scale-bar\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"20\" fill=\"#fff\" fill-opacity=\"0.8\"/>"
           "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#000\" stroke-width=\"3\"/>"
           "<text x=\"%.2f\" y=\"%.2f\" font-size=\"10\" text-anchor=\"middle\">%s</text></g>\n",
           x1 - 4.0, y - 14.0, x2 - x1 + 8.0, x1, y, x2, y, (x1 + x2) / 2.0, y - 4.0,
           format_length(length).c_str());
  }

  // The obstacle's true outline with its reference point at `at`: a circle
  // element for a circle, else a polygon (curves as chords within 2 cm).
  static void append_shape(std::string& out, const char* cls, const ObstacleInfo& o, Point at, const PanelFrame& f,
                           std::string_view fill, const char* stroke, const char* extra = "") {
    if (o.shape == ShapeKind::Circle) {
      append(out, "<circle class=\"%s\" cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"%s\" stroke=\"%s\"%s/>\n", cls,
             f.px(at.x), f.py(at.y), o.radius * f.scale, std::string(fill).c_str(), stroke, extra);
      return;
    }
    std::string points;
    for (const Vec2& p : world::outline(world::shape_at(o, at.x, at.y), 0.02)) {
      append(points, "%s%.2f,%.2f", points.empty() ? "" : " ", f.px(p.x), f.py(p.y));
    }
    append(out, "<polygon class=\"%s\" points=\"%s\" fill=\"%s\" stroke=\"%s\"%s/>\n", cls, points.c_str(),
           std::string(fill).c_str(), stroke, extra);
  }

  // Half the smaller side of the obstacle's bounding box: the swept band's half width.
  static double half_extent(const ObstacleInfo& o) {
    const world::Bounds b = world::bounds(world::shape_at(o, 0.0, 0.0));
    return 0.5 * std::min(b.max.x - b.min.x, b.max.y - b.min.y);
  }

  void write_obstacles(std::string& out, const Panel& panel, const PanelFrame& f) const {
    out += "<g class=\"obstacles\">\n";
    for (std::size_t i = 0; i < run_.info.obstacles.size(); ++i) {
      const ObstacleInfo& o = run_.info.obstacles[i];
      const bool moving = std::find(moving_.begin(), moving_.end(), i) != moving_.end();
      if (!moving) {
        append_shape(out, "obstacle-static", o, {o.x, o.y}, f, kStaticObstacleFill, "#555");
        continue;
      }
      if (!panel.has_state) {
        append_shape(out, "obstacle-moving", o, {o.x, o.y}, f, kMovingObstacleFill, "#8a4b0f");
        continue;
      }
      // Swept path up to the panel's time: the band the body covered, and its reference point's line.
      std::string points;
      Point kept = obstacle_position(run_, 0, i);
      append(points, "%.1f,%.1f", f.px(kept.x), f.py(kept.y));
      for (std::size_t k = 1; k <= panel.state; ++k) {
        const Point p = obstacle_position(run_, k, i);
        if (k != panel.state && std::hypot(p.x - kept.x, p.y - kept.y) < 0.1) continue;
        kept = p;
        append(points, " %.1f,%.1f", f.px(p.x), f.py(p.y));
      }
      append(out,
             "<polyline class=\"obstacle-swept\" points=\"%s\" fill=\"none\" stroke=\"%s\" stroke-opacity=\"0.15\" "
             "stroke-width=\"%.2f\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n",
             points.c_str(), kMovingObstacleFill.data(), 2.0 * half_extent(o) * f.scale);
      append(out,
             "<polyline class=\"obstacle-path\" points=\"%s\" fill=\"none\" stroke=\"#8a4b0f\" stroke-width=\"1\" "
             "stroke-dasharray=\"4 3\"/>\n",
             points.c_str());
      // Ghost outlines at the start and at every snapshot time before this panel.
      std::set<std::size_t> ghosts{0};
      for (const auto s : ghost_states_) {
        if (s < panel.state) ghosts.insert(s);
      }
      for (const auto s : ghosts) {
        if (s == panel.state) continue;
        append_shape(out, "obstacle-ghost", o, obstacle_position(run_, s, i), f, "none", "#8a4b0f",
                     " stroke-dasharray=\"3 2\" stroke-opacity=\"0.8\"");
      }
      const Point now = obstacle_position(run_, panel.state, i);
      append_shape(out, "obstacle-moving", o, now, f, kMovingObstacleFill, "#8a4b0f");
      write_motion_arrow(out, panel, f, i, now);
    }
    out += "</g>\n";
  }

  // Arrow along the obstacle's current direction of motion.
  void write_motion_arrow(std::string& out, const Panel& panel, const PanelFrame& f, std::size_t i,
                          const Point& now) const {
    const ObstacleInfo& o = run_.info.obstacles[i];
    double dx = o.vx;
    double dy = o.vy;
    if (panel.state > 0) {
      const Point before = obstacle_position(run_, panel.state - 1, i);
      if (std::hypot(now.x - before.x, now.y - before.y) > 1e-9) {
        dx = now.x - before.x;
        dy = now.y - before.y;
      }
    }
    const double norm = std::hypot(dx, dy);
    if (norm <= 0.0) return;
    const double ux = dx / norm;
    const double uy = dy / norm;
    // from the body's edge along the motion (its farthest point that way) outwards
    double start = 0.0;
    for (const Vec2& p : world::outline(world::shape_at(o, 0.0, 0.0), 0.05)) start = std::max(start, p.x * ux + p.y * uy);
    const double end = start + std::max(1.5, 0.6 * start);
    const double x1 = f.px(now.x + ux * start), y1 = f.py(now.y + uy * start);
    const double x2 = f.px(now.x + ux * end), y2 = f.py(now.y + uy * end);
    // Head: two short strokes back from the tip, +-25 degrees (page y points down).
    const double a = std::atan2(y2 - y1, x2 - x1);
    const double h = 6.0;
    const double d = 25.0 * std::numbers::pi / 180.0;
    append(out,
           "<path class=\"obstacle-motion\" d=\"M%.2f,%.2f L%.2f,%.2f M%.2f,%.2f L%.2f,%.2f L%.2f,%.2f\" "
           "stroke=\"#8a4b0f\" stroke-width=\"1.5\" fill=\"none\"/>\n",
           x1, y1, x2, y2, x2 - h * std::cos(a - d), y2 - h * std::sin(a - d), x2, y2, x2 - h * std::cos(a + d),
           y2 - h * std::sin(a + d));
  }

  void write_threats(std::string& out, const Panel& panel, const PanelFrame& f) const {
    out += "<g class=\"threats\">\n";
    for (std::size_t i = 0; i < run_.info.threats.size(); ++i) {
      const ThreatInfo& t = run_.info.threats[i];
      // A threat is drawn from the step at which it appears (tolerant to float noise in t).
      if (t.appear_at_s > panel.time_s + 1e-9) continue;
      const double cx = f.px(t.x);
      const double cy = f.py(t.y);
      const double s = 7.0;
      append(out,
             "<g class=\"threat\" data-index=\"%zu\"><circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"#fff\" stroke=\"%s\" "
             "stroke-width=\"2\"/><path d=\"M%.2f,%.2f L%.2f,%.2f M%.2f,%.2f L%.2f,%.2f\" stroke=\"%s\" "
             "stroke-width=\"2\"/>",
             i + 1, cx, cy, s, kThreatColour.data(), cx - s * 0.6, cy - s * 0.6, cx + s * 0.6, cy + s * 0.6,
             cx - s * 0.6, cy + s * 0.6, cx + s * 0.6, cy - s * 0.6, kThreatColour.data());
      std::string label = "Threat " + std::to_string(i + 1);
      if (t.appear_at_s > 0.0) label += " (" + format_time(t.appear_at_s) + ")";
      // Keep the label inside the arena: put it left of the marker near the right wall.
      const bool near_right = cx > f.px(arena_w_) - 90.0;
      append(out, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"11\" fill=\"%s\" text-anchor=\"%s\">%s</text></g>\n",
             near_right ? cx - s - 3.0 : cx + s + 3.0, cy - s, kThreatColour.data(), near_right ? "end" : "start",
             escape_markup(label, MarkupEscape::StrictXml).c_str());
    }
    out += "</g>\n";
  }

  void write_trails(std::string& out, const Panel& panel, const PanelFrame& f) const {
    out += "<g class=\"trails\" fill=\"none\" stroke-width=\"1.6\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
    const double min_step = std::max(0.0, opts_.trail_min_step_m);
    for (const auto& [id, track] : tracks_) {
      // A segment j->j+1 (consecutive steps) takes the mode of sample j; runs of
      // segments with one mode become one polyline sharing its end vertex with the next.
      std::size_t n = 0;
      while (n < track.size() && track[n].state <= panel.state) ++n;
      auto contiguous = [&](std::size_t j) { return track[j + 1].state == track[j].state + 1; };
      std::size_t j = 0;
      while (j + 1 < n) {
        if (!contiguous(j)) {
          ++j;
          continue;
        }
        const std::size_t first = j;
        const Mode mode = track[j].mode;
        while (j + 1 < n && contiguous(j) && track[j].mode == mode) ++j;
        write_polyline(out, track, first, j, mode, min_step, f, id);
      }
      if (!track.empty() && track.front().state <= panel.state) {
        append(out, "<circle class=\"start\" cx=\"%.2f\" cy=\"%.2f\" r=\"1.8\" fill=\"#fff\" stroke=\"#444\" stroke-width=\"0.8\"/>\n",
               f.px(track.front().x), f.py(track.front().y));
      }
    }
    out += "</g>\n";
  }

  void write_polyline(std::string& out, const std::vector<TrackPoint>& track, std::size_t first, std::size_t last,
                      Mode mode, double min_step, const PanelFrame& f, std::uint32_t id) const {
    std::string points;
    double kept_x = track[first].x;
    double kept_y = track[first].y;
    append(points, "%.1f,%.1f", f.px(kept_x), f.py(kept_y));
    for (std::size_t j = first + 1; j <= last; ++j) {
      const bool final_point = j == last;
      if (!final_point && std::hypot(track[j].x - kept_x, track[j].y - kept_y) < min_step) continue;
      kept_x = track[j].x;
      kept_y = track[j].y;
      append(points, " %.1f,%.1f", f.px(kept_x), f.py(kept_y));
    }
    append(out, "<polyline class=\"trail mode-%s\" data-robot=\"%u\" stroke=\"%s\" points=\"%s\"/>\n",
           std::string(to_string(mode)).c_str(), id, mode_colour(mode).data(), points.c_str());
  }

  void write_robots(std::string& out, const Panel& panel, const PanelFrame& f) const {
    out += "<g class=\"robots\">\n";
    const double r_px = std::max(run_.info.robot_radius * f.scale, 3.5);
    for (const auto& [id, track] : tracks_) {
      // The robot's latest sample at or before the panel's state.
      const TrackPoint* p = nullptr;
      for (const auto& s : track) {
        if (s.state > panel.state) break;
        p = &s;
      }
      if (p == nullptr) continue;
      const double cx = f.px(p->x);
      const double cy = f.py(p->y);
      const bool lost = p->status == RobotStatus::Lost;
      if (opts_.show_sensing_range && run_.info.sensing_range > 0.0) {
        append(out, "<circle class=\"sensing\" cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"none\" stroke=\"#999\" stroke-dasharray=\"2 3\"/>\n",
               cx, cy, run_.info.sensing_range * f.scale);
      }
      const double hx = cx + std::cos(p->heading) * r_px * 1.9;
      const double hy = cy - std::sin(p->heading) * r_px * 1.9;
      append(out,
             "<g class=\"robot mode-%s%s\" data-robot=\"%u\"><line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
             "stroke=\"#000\" stroke-width=\"1.2\"/><circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"%s\" stroke=\"#000\" "
             "stroke-width=\"0.8\"%s/></g>\n",
             std::string(to_string(p->mode)).c_str(), lost ? " lost" : "", id, cx, cy, hx, hy, cx, cy, r_px,
             lost ? kLostColour.data() : mode_colour(p->mode).data(), lost ? " stroke-dasharray=\"2 1\"" : "");
    }
    out += "</g>\n";
  }

  void write_legend(std::string& out, double left, double top) const {
    out += "<g class=\"legend\" font-size=\"12\">\n";
    double x = left;
    const double y = top + 12.0;
    auto item_gap = [&](const std::string& label) { x += 28.0 + 7.0 * static_cast<double>(label.size()) + 18.0; };
    for (const Mode m : {Mode::Align, Mode::Escape, Mode::Follow}) {
      std::string label(to_string(m));
      label[0] = static_cast<char>(label[0] - 'a' + 'A');
      append(out,
             "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"/><circle cx=\"%.1f\" "
             "cy=\"%.1f\" r=\"4\" fill=\"%s\" stroke=\"#000\" stroke-width=\"0.8\"/><text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
             x, y, x + 22.0, y, mode_colour(m).data(), x + 22.0, y, mode_colour(m).data(), x + 30.0, y + 4.0,
             label.c_str());
      item_gap(label);
    }
    const std::string statics = "static obstacle";
    append(out, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"6\" fill=\"%s\" stroke=\"#555\"/><text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
           x + 10.0, y, kStaticObstacleFill.data(), x + 22.0, y + 4.0, statics.c_str());
    item_gap(statics);
    if (!moving_.empty()) {
      const std::string moving = "moving obstacle (path, earlier positions)";
      append(out,
             "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#8a4b0f\" stroke-dasharray=\"4 3\"/>"
             "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"6\" fill=\"%s\" stroke=\"#8a4b0f\"/><text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
             x - 4.0, y, x + 12.0, y, x + 14.0, y, kMovingObstacleFill.data(), x + 26.0, y + 4.0, moving.c_str());
      item_gap(moving);
    }
    const std::string threat = "threat";
    append(out,
           "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"6\" fill=\"#fff\" stroke=\"%s\" stroke-width=\"2\"/><text x=\"%.1f\" "
           "y=\"%.1f\">%s</text>\n",
           x + 8.0, y, kThreatColour.data(), x + 20.0, y + 4.0, threat.c_str());
    item_gap(threat);
    if (any_lost_) {
      const std::string lost = "lost robot";
      append(out, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\" stroke=\"#000\" stroke-dasharray=\"2 1\"/><text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
             x + 8.0, y, kLostColour.data(), x + 18.0, y + 4.0, lost.c_str());
    }
    out += "</g>\n";
  }

  const RunRecord& run_;
  const SvgOptions& opts_;
  std::map<std::uint32_t, std::vector<TrackPoint>> tracks_;
  std::vector<std::size_t> moving_;
  std::vector<std::size_t> ghost_states_;
  std::string fallback_note_;
  double arena_w_ = 1.0;
  double arena_h_ = 1.0;
  double panel_w_ = 420.0;
  double panel_h_ = 420.0;
  double scale_ = 1.0;
  bool any_lost_ = false;
};

}  // namespace

std::string_view mode_colour(Mode m) {
  switch (m) {
    case Mode::Align: return "#e8b800";   // yellow, dark enough to read on white
    case Mode::Escape: return "#d62728";  // red
    case Mode::Follow: return "#1f5fbf";  // blue
  }
  return "#000000";
}

std::size_t state_index_at(const RunRecord& run, double t_s) {
  // Tolerate float noise so "--at 8" finds the step stamped 7.9999999.
  const auto it = std::upper_bound(run.states.begin(), run.states.end(), t_s + 1e-9,
                                   [](double t, const WorldState& s) { return t < s.time_s; });
  if (it == run.states.begin()) return 0;
  return static_cast<std::size_t>(std::distance(run.states.begin(), it)) - 1;
}

Point obstacle_position(const RunRecord& run, std::size_t state_index, std::size_t obstacle_index, bool* exact) {
  const ObstacleInfo& o = run.info.obstacles.at(obstacle_index);
  if (state_index < run.states.size()) {
    for (const ObstaclePosition& p : run.states[state_index].moving_obstacles) {
      if (p.index == obstacle_index) {
        if (exact != nullptr) *exact = true;
        return {p.x, p.y};
      }
    }
  }
  if (exact != nullptr) *exact = !moves(o);
  const double t = state_index < run.states.size() ? run.states[state_index].time_s : 0.0;
  Point p{o.x + o.vx * t, o.y + o.vy * t};
  if (o.bounce) {  // the whole body reflects when its bounding box reaches a wall
    const world::Bounds b = world::bounds(world::shape_at(o, 0.0, 0.0));
    p.x = reflect(p.x, -b.min.x, run.info.arena.width - b.max.x);
    p.y = reflect(p.y, -b.min.y, run.info.arena.height - b.max.y);
  }
  return p;
}

std::vector<double> suggested_snapshot_times(const RunRecord& run, int panels) {
  std::vector<double> times;
  if (run.states.empty()) return times;
  const double first = run.states.front().time_s;
  const double last = run.states.back().time_s;
  const double min_gap = std::max(1.0, (last - first) / (4.0 * std::max(1, panels)));
  auto add = [&](double t) {
    t = std::clamp(t, first, last);
    for (const double u : times) {
      if (std::abs(u - t) < min_gap) return;
    }
    times.push_back(t);
  };
  add(first);
  add(last);
  for (const auto& th : run.info.threats) {
    if (th.appear_at_s > first) add(th.appear_at_s + 1.0);
  }
  // Fill the widest gaps until there are `panels` times (or no gap is wide enough).
  while (static_cast<int>(times.size()) < panels && times.size() >= 2) {
    std::sort(times.begin(), times.end());
    std::size_t widest = 0;
    for (std::size_t i = 1; i + 1 < times.size(); ++i) {
      if (times[i + 1] - times[i] > times[widest + 1] - times[widest]) widest = i;
    }
    if (times[widest + 1] - times[widest] < 2.0 * min_gap) break;
    times.push_back(std::round((times[widest] + times[widest + 1]) / 2.0));
  }
  std::sort(times.begin(), times.end());
  return times;
}

std::string trajectory_svg(const RunRecord& run, const SvgOptions& opts) {
  FigureWriter writer(run, opts);
  return writer.write();
}

}  // namespace shoal::observer
