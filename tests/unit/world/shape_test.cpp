// The exact obstacle shapes: distances, contact, area, outline and the part
// of the boundary within a sensing disk, checked on known cases and, on random
// shapes and points, against a brute-force reference that samples the true
// boundary densely.
#include "shoal/world/shape.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace shoal::world {
namespace {

Shape circle(double x, double y, double r) { return Shape{ShapeKind::Circle, r, {{x, y}}}; }
Shape polygon(std::vector<Vec2> v) { return Shape{ShapeKind::Polygon, 0.0, std::move(v)}; }
Shape box(double x0, double y0, double x1, double y1) { return polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}); }
Shape wall(Vec2 a, Vec2 b, double thickness) { return Shape{ShapeKind::Wall, 0.5 * thickness, {a, b}}; }
// An L: the box [0,4]x[0,4] without its upper right quarter [2,4]x[2,4].
Shape ell() { return polygon({{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}); }

// Points on the true boundary, at most `spacing` apart (curves parametrically, not by chords).
std::vector<Vec2> dense_boundary(const Shape& s, double spacing) {
  std::vector<Vec2> out;
  auto line = [&](Vec2 a, Vec2 b) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / spacing)));
    for (int k = 0; k <= n; ++k) out.push_back({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n});
  };
  auto arc = [&](Vec2 c, double r, double from, double sweep) {
    const int n = std::max(1, static_cast<int>(std::ceil(r * sweep / spacing)));
    for (int k = 0; k <= n; ++k) {
      const double a = from + sweep * k / n;
      out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
  };
  switch (s.kind) {
    case ShapeKind::Circle: arc(s.points[0], s.radius, 0.0, 2.0 * std::numbers::pi); break;
    case ShapeKind::Polygon:
      for (std::size_t i = 0; i < s.points.size(); ++i) line(s.points[i], s.points[(i + 1) % s.points.size()]);
      break;
    case ShapeKind::Wall: {
      const Vec2 a = s.points[0], b = s.points[1];
      const double l = std::hypot(b.x - a.x, b.y - a.y), r = s.radius;
      const Vec2 n{-(b.y - a.y) / l * r, (b.x - a.x) / l * r};
      line({a.x + n.x, a.y + n.y}, {b.x + n.x, b.y + n.y});
      line({a.x - n.x, a.y - n.y}, {b.x - n.x, b.y - n.y});
      const double up = std::atan2(n.y, n.x);
      arc(b, r, up - std::numbers::pi, std::numbers::pi);
      arc(a, r, up, std::numbers::pi);
      break;
    }
  }
  return out;
}

// Inside by an independent rule: a ray cast over the dense boundary would be
// fragile, so use the shape's definition (disk, stadium, winding number).
bool reference_inside(const Shape& s, Vec2 p) {
  switch (s.kind) {
    case ShapeKind::Circle: return std::hypot(p.x - s.points[0].x, p.y - s.points[0].y) < s.radius;
    case ShapeKind::Wall: {
      double best = INFINITY;
      for (int k = 0; k <= 20000; ++k) {
        const double t = k / 20000.0;
        const Vec2 q{s.points[0].x + t * (s.points[1].x - s.points[0].x), s.points[0].y + t * (s.points[1].y - s.points[0].y)};
        best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
      }
      return best < s.radius;
    }
    case ShapeKind::Polygon: {
      double winding = 0.0;
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        const Vec2 a = s.points[i], b = s.points[(i + 1) % s.points.size()];
        winding += std::atan2((a.x - p.x) * (b.y - p.y) - (a.y - p.y) * (b.x - p.x),
                              (a.x - p.x) * (b.x - p.x) + (a.y - p.y) * (b.y - p.y));
      }
      return std::abs(winding) > std::numbers::pi;
    }
  }
  return false;
}

double reference_distance(const std::vector<Vec2>& boundary, Vec2 p) {
  double best = INFINITY;
  for (const Vec2& q : boundary) best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
  return best;
}

// A random simple polygon: a star-shaped one (vertices at increasing angles
// round a centre, random radii), concave more often than not.
Shape random_polygon(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 3 + static_cast<int>(u(rng) * 9);
  const Vec2 c{20.0 * u(rng), 20.0 * u(rng)};
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * (k + 0.8 * u(rng)) / n;
    const double r = 0.5 + 4.0 * u(rng);
    v.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return polygon(v);
}

Shape random_shape(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double pick = u(rng);
  if (pick < 0.25) return circle(20.0 * u(rng), 20.0 * u(rng), 0.2 + 4.0 * u(rng));
  if (pick < 0.5) {
    const Vec2 a{20.0 * u(rng), 20.0 * u(rng)};
    const double len = 0.5 + 8.0 * u(rng), ang = 2.0 * std::numbers::pi * u(rng);
    return wall(a, {a.x + len * std::cos(ang), a.y + len * std::sin(ang)}, 0.1 + 1.5 * u(rng));
  }
  if (pick < 0.7) {  // a rotated box
    const Vec2 c{20.0 * u(rng), 20.0 * u(rng)};
    const double hx = 0.2 + 3.0 * u(rng), hy = 0.2 + 3.0 * u(rng), a = std::numbers::pi * u(rng);
    const double ca = std::cos(a), sa = std::sin(a);
    std::vector<Vec2> v;
    for (const auto& [x, y] : {std::pair{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}) {
      v.push_back({c.x + x * ca - y * sa, c.y + x * sa + y * ca});
    }
    return polygon(v);
  }
  return random_polygon(rng);
}

TEST(Shape, GivenEachKind_WhenMeasured_ThenDistancesAreExact) {
  const Shape c = circle(5, 5, 2);
  EXPECT_DOUBLE_EQ(signed_distance(c, {10, 5}), 3.0);
  EXPECT_DOUBLE_EQ(signed_distance(c, {5, 5}), -2.0);
  const Shape b = box(0, 0, 4, 2);
  EXPECT_DOUBLE_EQ(signed_distance(b, {6, 1}), 2.0);           // beside an edge
  EXPECT_DOUBLE_EQ(signed_distance(b, {7, 6}), 5.0);           // off a corner: 3-4-5
  EXPECT_DOUBLE_EQ(signed_distance(b, {1, 1}), -1.0);          // inside, nearest edge 1 m away
  EXPECT_DOUBLE_EQ(distance(b, {1, 1}), 0.0);
  const Shape w = wall({0, 0}, {10, 0}, 1.0);
  EXPECT_DOUBLE_EQ(signed_distance(w, {5, 3}), 2.5);
  EXPECT_DOUBLE_EQ(signed_distance(w, {13, 4}), 4.5);          // beyond the rounded end
  // the L's notch is outside: 1 m from both inner edges' corner region
  EXPECT_FALSE(polygon_contains(ell().points, {3, 3}));
  EXPECT_DOUBLE_EQ(signed_distance(ell(), {3, 3}), 1.0);
  EXPECT_DOUBLE_EQ(signed_distance(ell(), {1, 1}), -1.0);
}

TEST(Shape, GivenEachKind_WhenAreaAndBoundsAreTaken_ThenTheyAreExact) {
  EXPECT_DOUBLE_EQ(area(circle(0, 0, 2)), 4.0 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(area(box(0, 0, 4, 2)), 8.0);
  EXPECT_DOUBLE_EQ(area(ell()), 12.0);
  EXPECT_DOUBLE_EQ(area(wall({0, 0}, {10, 0}, 1.0)), 10.0 + 0.25 * std::numbers::pi);
  const Bounds b = bounds(wall({1, 1}, {5, 3}, 2.0));
  EXPECT_DOUBLE_EQ(b.min.x, 0.0);
  EXPECT_DOUBLE_EQ(b.max.y, 4.0);
  const Shape t = translated(ell(), 10, -1);
  EXPECT_DOUBLE_EQ(area(t), 12.0);
  EXPECT_DOUBLE_EQ(signed_distance(t, {13, 2}), 1.0);
}

TEST(Shape, GivenACurvedShape_WhenOutlined_ThenEveryVertexIsOnTheCurveAndChordsStayWithinTheDeviation) {
  for (const Shape& s : {circle(3, 4, 0.3), circle(3, 4, 7.0), wall({0, 0}, {6, 2}, 0.8)}) {
    const std::vector<Vec2> ring = outline(s);
    ASSERT_GE(ring.size(), 8u);
    double twice_area = 0.0, perimeter = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
      perimeter += std::hypot(b.x - a.x, b.y - a.y);
      EXPECT_NEAR(signed_distance(s, a), 0.0, 1e-9);
      EXPECT_GE(signed_distance(s, {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}), -kChordDeviation - 1e-9);
      twice_area += a.x * b.y - a.y * b.x;
    }
    EXPECT_GT(twice_area, 0.0) << "counter-clockwise";
    // the chords cut off at most a strip kChordDeviation wide along the boundary
    EXPECT_LE(0.5 * twice_area, area(s));
    EXPECT_GE(0.5 * twice_area, area(s) - kChordDeviation * perimeter);
  }
}

TEST(Shape, GivenRandomShapesAndPoints_WhenDistanceAndContactAreTaken_ThenTheyAgreeWithADenseBoundarySample) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr double kSpacing = 0.002;
  int contacts = 0, clear = 0, inside = 0;
  for (int shape_no = 0; shape_no < 60; ++shape_no) {
    const Shape s = random_shape(rng);
    const std::vector<Vec2> boundary = dense_boundary(s, kSpacing);
    for (int k = 0; k < 60; ++k) {
      const Vec2 p{-4.0 + 28.0 * u(rng), -4.0 + 28.0 * u(rng)};
      const double d = signed_distance(s, p);
      const double ref = reference_distance(boundary, p);
      // the sample's nearest point is at most half a spacing from the true nearest point
      ASSERT_NEAR(std::abs(d), ref, 0.5 * kSpacing + 1e-9) << "shape " << shape_no << " point " << p.x << "," << p.y;
      if (ref > kSpacing) {
        ASSERT_EQ(d < 0.0, reference_inside(s, p)) << "shape " << shape_no << " point " << p.x << "," << p.y;
        inside += d < 0.0;
      }
      // contact with a robot's disk of radius 0.2: overlap exactly when the reference says so
      const double r = 0.2;
      const double ref_signed = reference_inside(s, p) ? -ref : ref;
      if (std::abs(ref_signed - r) > kSpacing) {
        ASSERT_EQ(disk_touches(s, p, r), ref_signed < r) << "shape " << shape_no;
        (ref_signed < r ? contacts : clear)++;
      }
    }
  }
  EXPECT_GT(contacts, 20);  // both outcomes were exercised
  EXPECT_GT(clear, 1000);
  EXPECT_GT(inside, 20);
}

TEST(Shape, GivenRandomShapesAndSensingDisks_WhenTheBoundaryIsClipped_ThenItIsExactlyTheBoundaryWithinRange) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int pieces_seen = 0;
  for (int shape_no = 0; shape_no < 80; ++shape_no) {
    const Shape s = random_shape(rng);
    const std::vector<Vec2> boundary = dense_boundary(s, 0.01);
    for (int k = 0; k < 20; ++k) {
      const Vec2 c{-4.0 + 28.0 * u(rng), -4.0 + 28.0 * u(rng)};
      const double R = 1.0 + 7.0 * u(rng);
      std::vector<BoundarySegment> seen;
      const std::uint32_t next = boundary_within(s, c, R, 5, seen);
      for (const auto& g : seen) {
        // every segment lies within R and on the boundary (a chord within kChordDeviation of it)
        ASSERT_LE(std::hypot(g.a.x - c.x, g.a.y - c.y), R + 1e-9);
        ASSERT_LE(std::hypot(g.b.x - c.x, g.b.y - c.y), R + 1e-9);
        const Vec2 mid{0.5 * (g.a.x + g.b.x), 0.5 * (g.a.y + g.b.y)};
        ASSERT_LE(std::abs(signed_distance(s, mid)), kChordDeviation + 1e-9);
        ASSERT_GE(g.piece, 5u);
        ASSERT_LT(g.piece, next);
      }
      // and every boundary point well within R is covered by some segment
      for (const Vec2& q : boundary) {
        if (std::hypot(q.x - c.x, q.y - c.y) > R - 0.05) continue;
        double best = INFINITY;
        for (const auto& g : seen) best = std::min(best, segment_distance(g.a, g.b, q));
        ASSERT_LE(best, kChordDeviation + 1e-6) << "shape " << shape_no << ": boundary point not sensed";
      }
      // consecutive segments of one piece join end to start
      for (std::size_t i = 1; i < seen.size(); ++i) {
        if (seen[i].piece == seen[i - 1].piece) {
          ASSERT_EQ(seen[i].a, seen[i - 1].b);
        } else {
          ASSERT_EQ(seen[i].piece, seen[i - 1].piece + 1);
        }
      }
      pieces_seen += static_cast<int>(next - 5);
    }
  }
  EXPECT_GT(pieces_seen, 200);
}

TEST(Shape, GivenADiskCuttingABoxCorner_WhenClipped_ThenOnePieceOfTwoSegmentsMeetingAtTheCorner) {
  std::vector<BoundarySegment> seen;
  EXPECT_EQ(boundary_within(box(0, 0, 4, 4), {5, 5}, 2.0, 0, seen), 1u);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].b, (Vec2{4, 4}));
  EXPECT_EQ(seen[1].a, (Vec2{4, 4}));
  EXPECT_NEAR(seen[0].a.y, 5.0 - std::sqrt(3.0), 1e-12);  // (4, 5 - sqrt 3): distance 2 from (5, 5)
  seen.clear();
  // a disk reaching two opposite edges of a thin wall through its middle: two pieces
  EXPECT_EQ(boundary_within(wall({0, 0}, {20, 0}, 1.0), {10, 0}, 2.0, 0, seen), 2u);
  seen.clear();
  EXPECT_EQ(boundary_within(box(0, 0, 4, 4), {20, 20}, 2.0, 3, seen), 3u) << "nothing within range";
  EXPECT_TRUE(seen.empty());
}

TEST(Shape, GivenPolygons_WhenCheckedForSimplicity_ThenCrossingsAndFoldsAreRefused) {
  EXPECT_TRUE(polygon_is_simple(ell().points));
  EXPECT_FALSE(polygon_is_simple({{0, 0}, {4, 4}, {4, 0}, {0, 4}}));  // a bow tie
  EXPECT_FALSE(polygon_is_simple({{0, 0}, {4, 0}, {2, 0}}));          // folds back on itself
  EXPECT_FALSE(polygon_is_simple({{0, 0}, {4, 0}}));
  EXPECT_FALSE(polygon_is_simple({{0, 0}, {4, 0}, {4, 0}, {0, 4}}));  // a repeated vertex
  EXPECT_LT(polygon_signed_area({{0, 0}, {0, 4}, {4, 0}}), 0.0);      // clockwise
}

}  // namespace
}  // namespace shoal::world
