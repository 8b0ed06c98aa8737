#include "shoal/world/random_placement.hpp"

#include "shoal/world/shape.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace shoal::world {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double SplitMix64::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

bool sensing_graph_connected(const std::vector<std::array<double, 2>>& points, double range) {
  if (points.empty()) return true;
  std::vector<bool> reached(points.size(), false);
  std::vector<std::size_t> stack{0};
  reached[0] = true;
  std::size_t count = 1;
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (reached[j]) continue;
      if (std::hypot(points[i][0] - points[j][0], points[i][1] - points[j][1]) <= range) {
        reached[j] = true;
        ++count;
        stack.push_back(j);
      }
    }
  }
  return count == points.size();
}

std::vector<RobotSpawn> place_robots(const PlacementRequest& req, const Scenario& s) {
  SplitMix64 rng(req.seed);
  const double rr = s.robot_radius;
  std::vector<Shape> shapes;
  for (const auto& o : s.obstacles) shapes.push_back(shape_of(o));
  auto valid = [&](double x, double y, const std::vector<std::array<double, 2>>& placed) {
    if (x < rr || y < rr || x > s.arena.width - rr || y > s.arena.height - rr) return false;
    for (const auto& shape : shapes)
      if (signed_distance(shape, {x, y}) < rr + 0.1) return false;
    for (const auto& p : placed)
      if (std::hypot(x - p[0], y - p[1]) < req.min_spacing) return false;
    return true;
  };
  for (int attempt = 0; attempt < 200; ++attempt) {
    std::vector<std::array<double, 2>> placed;
    for (std::size_t i = 0; i < req.count; ++i) {
      bool ok = false;
      for (int tries = 0; tries < 5000 && !ok; ++tries) {
        const double x = rng.uniform(req.min[0], req.max[0]);
        const double y = rng.uniform(req.min[1], req.max[1]);
        if (valid(x, y, placed)) {
          placed.push_back({x, y});
          ok = true;
        }
      }
      if (!ok) break;
    }
    if (placed.size() != req.count) continue;
    if (req.connected && !sensing_graph_connected(placed, s.sensing_range)) continue;
    std::vector<RobotSpawn> out;
    for (std::size_t i = 0; i < placed.size(); ++i) {
      out.push_back({static_cast<std::uint32_t>(i + 1), placed[i][0], placed[i][1], 0.0});
    }
    return out;
  }
  throw std::runtime_error("no valid placement of " + std::to_string(req.count) +
                           " robots found in the region (spacing, obstacles, connectivity)");
}

}  // namespace shoal::world
