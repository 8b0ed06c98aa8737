#include "clearance_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "case_generator.hpp"
#include "svg_chart.hpp"

namespace shoal::study {
namespace {

constexpr double kThreatX = 10.0, kThreatY = 10.0;
constexpr double kRobotX = 14.0, kRobotY = 14.0;
// the part of the arena the figure shows [m]
constexpr double kViewX0 = 8.0, kViewY0 = 8.0, kViewX1 = 44.0, kViewY1 = 44.0;

double box_distance(const ClearanceBox& b, double x, double y) {
  const double dx = std::max({b.x0 - x, 0.0, x - b.x1});
  const double dy = std::max({b.y0 - y, 0.0, y - b.y1});
  if (dx > 0.0 || dy > 0.0) return std::hypot(dx, dy);
  return -std::min({x - b.x0, b.x1 - x, y - b.y0, b.y1 - y});  // inside: minus the depth
}

}  // namespace

std::vector<ClearanceBox> clearance_boxes() { return {{18, 21, 22, 25}, {28, 25, 32, 29}}; }

std::string clearance_scenario_yaml() {
  std::string y =
      "# shoal-study: the single-robot scenario of the sigma study (Fig. 10). One robot\n"
      "# escapes from the threat along the diagonal; the corners of the two boxes reach\n"
      "# into its straight way out, one on each side.\n"
      "name: clearance-001\nseed: 1\narena: {width: 70, height: 70}\ndt: 0.1\nt_max: 120\nend_after_escape: 5\n"
      "sensing_range: 8\nrobot_radius: 0.2\nmax_speed: 1.4\n";
  y += fmt::format("safe_distance: {}\n", kCaseDangerRadius);
  y += fmt::format("threats:\n  - {{position: [{}, {}], appear_at: 0}}\n", kThreatX, kThreatY);
  y += fmt::format("robots:\n  - {{id: 1, position: [{}, {}]}}\n", kRobotX, kRobotY);
  y += "obstacles:\n";
  for (const auto& b : clearance_boxes()) {
    y += fmt::format("  - box: {{min: [{}, {}], max: [{}, {}]}}\n", b.x0, b.y0, b.x1, b.y1);
  }
  return y;
}

double min_box_clearance(const observer::RunRecord& run) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& st : run.states) {
    for (const auto& r : st.robots) {
      for (const auto& b : clearance_boxes()) best = std::min(best, box_distance(b, r.x, r.y) - run.info.robot_radius);
    }
  }
  return best;
}

std::string clearance_figure_svg(const std::vector<ClearanceTrace>& traces, const std::string& title) {
  constexpr double kScale = 14.0, kTop = 40.0, kLeft = 10.0;
  const double w = kLeft * 2 + (kViewX1 - kViewX0) * kScale + 200.0;
  const double h = kTop + (kViewY1 - kViewY0) * kScale + 30.0;
  auto X = [&](double x) { return kLeft + (x - kViewX0) * kScale; };
  auto Y = [&](double y) { return kTop + (kViewY1 - y) * kScale; };  // y up, as in the paper's figures
  std::string o = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n",
      w, h);
  o += fmt::format("<text x=\"{}\" y=\"22\" font-size=\"14\" font-weight=\"bold\">{}</text>\n", kLeft, escape_markup(title));
  o += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#999\"/>\n",
                   X(kViewX0), Y(kViewY1), (kViewX1 - kViewX0) * kScale, (kViewY1 - kViewY0) * kScale);
  for (double g = kViewX0; g <= kViewX1; g += 4.0) {
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"9\" fill=\"#777\" text-anchor=\"middle\">{:g}</text>\n",
                     X(g), Y(kViewY0) + 12, g);
  }
  for (const auto& b : clearance_boxes()) {
    o += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#8c8c8c\"/>\n", X(b.x0),
                     Y(b.y1), (b.x1 - b.x0) * kScale, (b.y1 - b.y0) * kScale);
  }
  o += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"6\" fill=\"#6a1b9a\"/>\n", X(kThreatX), Y(kThreatY));
  o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#6a1b9a\">threat</text>\n", X(kThreatX) + 8, Y(kThreatY) + 4);
  double ly = kTop + 10;
  for (const auto& t : traces) {
    if (t.run == nullptr) continue;
    std::string pts;
    std::size_t k = 0;
    for (const auto& st : t.run->states) {
      if (st.robots.empty()) continue;
      const auto& r = st.robots.front();
      if (r.x < kViewX0 || r.x > kViewX1 || r.y < kViewY0 || r.y > kViewY1) continue;
      pts += fmt::format("{:.1f},{:.1f} ", X(r.x), Y(r.y));
      if (k++ % 25 == 0) {  // markers every 2.5 s, as the paper's line markers
        o += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"{}\"/>\n", X(r.x), Y(r.y), t.colour);
      }
    }
    o += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\"/>\n", pts, t.colour);
    const double lx = X(kViewX1) + 15;
    o += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"2\"/>\n", lx,
                     ly, lx + 20, ly, t.colour);
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", lx + 26, ly + 4, escape_markup(t.label));
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"#444\">{}</text>\n", lx + 26, ly + 18,
                     escape_markup(t.note));
    ly += 40;
  }
  o += "</svg>\n";
  return o;
}

}  // namespace shoal::study
