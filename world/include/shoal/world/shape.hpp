#pragma once
// Exact obstacle outlines in world coordinates: distance from a point, contact
// with a robot's disk, area, bounds, a drawable outline and the part of the
// boundary a range sensor sees. docs/world.md describes every shape.

#include <cstdint>
#include <vector>

#include "shoal/contract/world_state.hpp"

namespace shoal::world {

/// A shape placed in the world. Circle: points = {centre}; Wall: points = the
/// two ends, radius = half the thickness; Polygon: vertices counter-clockwise
/// (a simple polygon, convex or concave), radius 0.
struct Shape {
  ShapeKind kind = ShapeKind::Circle;
  double radius = 0.0;
  std::vector<Vec2> points;
};

struct Bounds {
  Vec2 min;
  Vec2 max;
};

/// The obstacle's shape with its reference point at (x, y).
Shape shape_at(const ObstacleInfo& o, double x, double y);
/// The obstacle's shape where the scenario put it.
inline Shape shape_of(const ObstacleInfo& o) { return shape_at(o, o.x, o.y); }

Shape translated(const Shape& s, double dx, double dy);

/// Distance from p to the surface: negative inside, positive outside [m].
double signed_distance(const Shape& s, Vec2 p);
/// Distance from p to the shape, 0 inside [m].
double distance(const Shape& s, Vec2 p);
/// The open disk (c, r) overlaps the shape: signed distance below r.
bool disk_touches(const Shape& s, Vec2 c, double r);

double area(const Shape& s);
Bounds bounds(const Shape& s);

/// How far a chord of a curved boundary may stray from it, in outlines and sensing [m].
inline constexpr double kChordDeviation = 0.01;

/// The boundary as a closed polygon (first point not repeated). Straight
/// edges are exact; curves are chords whose ends lie on the true curve at
/// angles k * step from +x, where step keeps every chord within
/// `max_deviation` of the curve. Counter-clockwise.
std::vector<Vec2> outline(const Shape& s, double max_deviation = kChordDeviation);

struct BoundarySegment {
  Vec2 a;
  Vec2 b;
  std::uint32_t piece = 0;  ///< connected pieces numbered from first_piece, in walk order
};

/// The outline's segments clipped to the closed disk (centre, range): what a
/// range sensor that sees every surface within `range` (no occlusion) reports.
/// Appends to out; returns the next free piece number.
std::uint32_t boundary_within(const Shape& s, Vec2 centre, double range, std::uint32_t first_piece,
                              std::vector<BoundarySegment>& out);

/// Point-in-polygon (even-odd) and the distance from p to segment a-b.
bool polygon_contains(const std::vector<Vec2>& poly, Vec2 p);
double segment_distance(Vec2 a, Vec2 b, Vec2 p);
/// Signed area, > 0 when counter-clockwise.
double polygon_signed_area(const std::vector<Vec2>& poly);
/// True if no two non-adjacent edges meet and adjacent ones meet only at their vertex.
bool polygon_is_simple(const std::vector<Vec2>& poly);

}  // namespace shoal::world
