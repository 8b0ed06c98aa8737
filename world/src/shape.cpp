#include "shoal/world/shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shoal::world {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator*(double k, Vec2 a) { return {k * a.x, k * a.y}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double norm(Vec2 a) { return std::hypot(a.x, a.y); }

// Angular step of the chords of a circle of radius r: 2 pi / n with n the
// fewest (at least 8) chords that stay within max_deviation of the circle.
double chord_step(double r, double max_deviation) {
  double n = 8.0;
  if (max_deviation < r) n = std::max(n, std::ceil(std::numbers::pi / std::acos(1.0 - max_deviation / r)));
  return kTwoPi / n;
}

Vec2 on_circle(Vec2 c, double r, double angle) { return {c.x + r * std::cos(angle), c.y + r * std::sin(angle)}; }

// The point at `from` and the grid angles k * step strictly inside the
// counter-clockwise arc [from, from + sweep); the arc's end is the next
// piece's start.
void append_arc(std::vector<Vec2>& out, Vec2 c, double r, double from, double sweep, double step) {
  out.push_back(on_circle(c, r, from));
  const double to = from + sweep;
  for (double k = std::floor(from / step) + 1.0; k * step < to - 1e-12; k += 1.0) {
    if (k * step > from + 1e-12) out.push_back(on_circle(c, r, k * step));
  }
}

// Parameters [t0, t1] of segment a-b inside the closed disk (c, R), if any.
bool clip_to_disk(Vec2 a, Vec2 b, Vec2 c, double R, double& t0, double& t1) {
  const Vec2 d = b - a, f = a - c;
  const double A = dot(d, d);
  if (A <= 0.0) return false;
  const double B = 2.0 * dot(f, d), C = dot(f, f) - R * R;
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return false;
  const double s = std::sqrt(disc);
  t0 = std::max(0.0, (-B - s) / (2.0 * A));
  t1 = std::min(1.0, (-B + s) / (2.0 * A));
  // a vertex inside the disk is kept exactly, so adjacent edges join there
  if (C <= 0.0) t0 = 0.0;
  if (dot(b - c, b - c) <= R * R) t1 = 1.0;
  return t0 < t1;
}

int orientation(Vec2 a, Vec2 b, Vec2 c) {
  const double v = cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}
bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
bool segments_meet(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2) {
  const int o1 = orientation(p1, p2, q1), o2 = orientation(p1, p2, q2);
  const int o3 = orientation(q1, q2, p1), o4 = orientation(q1, q2, p2);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(p1, p2, q1)) || (o2 == 0 && on_segment(p1, p2, q2)) ||
         (o3 == 0 && on_segment(q1, q2, p1)) || (o4 == 0 && on_segment(q1, q2, p2));
}

}  // namespace

Shape shape_at(const ObstacleInfo& o, double x, double y) {
  Shape s;
  s.kind = o.shape;
  s.radius = o.radius;
  if (o.shape == ShapeKind::Circle) {
    s.points = {{x, y}};
  } else {
    s.points.reserve(o.points.size());
    for (const Vec2& p : o.points) s.points.push_back({x + p.x, y + p.y});
  }
  return s;
}

Shape translated(const Shape& s, double dx, double dy) {
  Shape t = s;
  for (Vec2& p : t.points) p = {p.x + dx, p.y + dy};
  return t;
}

double segment_distance(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 d = b - a;
  const double l2 = dot(d, d);
  const double t = l2 > 0.0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * d));
}

bool polygon_contains(const std::vector<Vec2>& poly, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

double polygon_signed_area(const std::vector<Vec2>& poly) {
  double twice = 0.0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) twice += cross(poly[j], poly[i]);
  return 0.5 * twice;
}

bool polygon_is_simple(const std::vector<Vec2>& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    if (a == b) return false;
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec2 c = poly[j], d = poly[(j + 1) % n];
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent) {
        if (segments_meet(a, b, c, d)) return false;
      } else {
        // adjacent edges share one vertex; folding back along each other is not simple
        const Vec2 shared = j == i + 1 ? b : a;
        const Vec2 u = (j == i + 1 ? a : b) - shared, v = (j == i + 1 ? d : c) - shared;
        if (cross(u, v) == 0.0 && dot(u, v) > 0.0) return false;
      }
    }
  }
  return true;
}

double signed_distance(const Shape& s, Vec2 p) {
  switch (s.kind) {
    case ShapeKind::Circle: return norm(p - s.points[0]) - s.radius;
    case ShapeKind::Wall: return segment_distance(s.points[0], s.points[1], p) - s.radius;
    case ShapeKind::Polygon: {
      double d = INFINITY;
      for (std::size_t i = 0, j = s.points.size() - 1; i < s.points.size(); j = i++) {
        d = std::min(d, segment_distance(s.points[j], s.points[i], p));
      }
      return polygon_contains(s.points, p) ? -d : d;
    }
  }
  return INFINITY;
}

double distance(const Shape& s, Vec2 p) { return std::max(0.0, signed_distance(s, p)); }

bool disk_touches(const Shape& s, Vec2 c, double r) { return signed_distance(s, c) < r; }

double area(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::Circle: return std::numbers::pi * s.radius * s.radius;
    case ShapeKind::Wall: return 2.0 * s.radius * norm(s.points[1] - s.points[0]) + std::numbers::pi * s.radius * s.radius;
    case ShapeKind::Polygon: return std::abs(polygon_signed_area(s.points));
  }
  return 0.0;
}

Bounds bounds(const Shape& s) {
  Bounds b{{INFINITY, INFINITY}, {-INFINITY, -INFINITY}};
  for (const Vec2& p : s.points) {
    b.min = {std::min(b.min.x, p.x - s.radius), std::min(b.min.y, p.y - s.radius)};
    b.max = {std::max(b.max.x, p.x + s.radius), std::max(b.max.y, p.y + s.radius)};
  }
  return b;
}

std::vector<Vec2> outline(const Shape& s, double max_deviation) {
  std::vector<Vec2> out;
  switch (s.kind) {
    case ShapeKind::Polygon: return s.points;
    case ShapeKind::Circle: {
      const double step = chord_step(s.radius, max_deviation);
      const int n = static_cast<int>(std::lround(kTwoPi / step));
      for (int k = 0; k < n; ++k) out.push_back(on_circle(s.points[0], s.radius, k * step));
      return out;
    }
    case ShapeKind::Wall: {
      const Vec2 a = s.points[0], b = s.points[1];
      const double step = chord_step(s.radius, max_deviation);
      // the right side a -> b, the cap round b, the left side b -> a, the cap round a
      const double right = std::atan2(-(b.x - a.x), b.y - a.y);  // direction of -n, n the left normal
      const double from_b = right < 0.0 ? right + kTwoPi : right;
      const double from_a = from_b + std::numbers::pi < kTwoPi ? from_b + std::numbers::pi : from_b - std::numbers::pi;
      out.push_back(on_circle(a, s.radius, from_b));
      append_arc(out, b, s.radius, from_b, std::numbers::pi, step);
      out.push_back(on_circle(b, s.radius, from_a));
      append_arc(out, a, s.radius, from_a, std::numbers::pi, step);  // ends where the outline began
      return out;
    }
  }
  return out;
}

std::uint32_t boundary_within(const Shape& s, Vec2 centre, double range, std::uint32_t first_piece,
                              std::vector<BoundarySegment>& out) {
  const Bounds b = bounds(s);
  if (centre.x < b.min.x - range || centre.x > b.max.x + range || centre.y < b.min.y - range ||
      centre.y > b.max.y + range) {
    return first_piece;
  }
  const std::vector<Vec2> ring = outline(s);
  const std::size_t n = ring.size();
  const double r2 = range * range;
  auto inside = [&](std::size_t i) { return dot(ring[i] - centre, ring[i] - centre) <= r2; };
  // start the walk at a vertex outside the disk, so no piece wraps round the start
  std::size_t start = 0;
  while (start < n && inside(start)) ++start;
  std::uint32_t piece = first_piece;
  if (start == n) {  // every vertex inside: the whole boundary, one piece
    for (std::size_t i = 0; i < n; ++i) out.push_back({ring[i], ring[(i + 1) % n], piece});
    return piece + 1;
  }
  bool any = false, open = false;  // open: the last segment ended at a vertex inside the disk
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (start + k) % n;
    const Vec2 a = ring[i], e = ring[(i + 1) % n];
    double t0 = 0.0, t1 = 0.0;
    if (!clip_to_disk(a, e, centre, range, t0, t1)) {
      open = false;
      continue;
    }
    const bool continues = open && t0 == 0.0;
    if (any && !continues) ++piece;
    // ends inside the disk are the vertices themselves, so a piece's segments join exactly
    out.push_back({t0 == 0.0 ? a : a + t0 * (e - a), t1 == 1.0 ? e : a + t1 * (e - a), piece});
    any = true;
    open = t1 == 1.0;
  }
  return any ? piece + 1 : first_piece;
}

}  // namespace shoal::world
