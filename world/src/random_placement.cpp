#include "shoal/world/random_placement.hpp"

#include "shoal/world/shape.hpp"

#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <stdexcept>
#include <string>

namespace shoal::world {

namespace {
std::string fmt_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double SplitMix64::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

namespace {

/// Points bucketed in square cells of side `cell`: the neighbours of a point
/// closer than `cell` lie in its own or the eight surrounding cells.
class PointGrid {
 public:
  explicit PointGrid(double cell) : cell_(cell) {}
  void add(std::array<double, 2> p, std::uint32_t index) { cells_[key(cell_of(p[0]), cell_of(p[1]))].push_back(index); }
  /// Calls f(index) for every stored point in the 3x3 cells around p; stops when f returns true.
  template <class F>
  bool any_near(std::array<double, 2> p, F&& f) const {
    const std::int64_t cx = cell_of(p[0]), cy = cell_of(p[1]);
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const std::uint32_t i : it->second)
          if (f(i)) return true;
      }
    }
    return false;
  }

 private:
  std::int64_t cell_of(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_)); }
  static std::uint64_t key(std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(x) * 0x9e3779b97f4a7c15ULL) ^ static_cast<std::uint64_t>(y);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

/// A grid is exact only while coordinates/cell stay far inside int64.
bool grid_usable(const std::vector<std::array<double, 2>>& points, double cell) {
  if (!(cell > 0.0) || !std::isfinite(cell)) return false;
  for (const auto& p : points)
    if (!(std::abs(p[0] / cell) < 1e15 && std::abs(p[1] / cell) < 1e15)) return false;
  return true;
}

// Candidate positions times the shapes each is checked against: a request the
// region cannot hold gives up after this much work (well under a second) instead
// of retrying for minutes. No request that can be met comes near it: the
// bench's 1024 robots need about 2e3 per attempt.
constexpr double kPlacementWorkBudget = 1e7;

}  // namespace

bool sensing_graph_connected(const std::vector<std::array<double, 2>>& points, double range) {
  if (points.empty()) return true;
  const bool use_grid = grid_usable(points, range);
  PointGrid grid(use_grid ? range : 1.0);
  if (use_grid)
    for (std::size_t i = 0; i < points.size(); ++i) grid.add(points[i], static_cast<std::uint32_t>(i));
  std::vector<bool> reached(points.size(), false);
  std::vector<std::size_t> stack{0};
  reached[0] = true;
  std::size_t count = 1;
  auto visit = [&](std::size_t i, std::size_t j) {
    if (reached[j]) return false;
    if (std::hypot(points[i][0] - points[j][0], points[i][1] - points[j][1]) <= range) {
      reached[j] = true;
      ++count;
      stack.push_back(j);
    }
    return false;
  };
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    if (use_grid) {
      grid.any_near(points[i], [&](std::uint32_t j) { return visit(i, j); });
    } else {
      for (std::size_t j = 0; j < points.size(); ++j) visit(i, j);
    }
  }
  return count == points.size();
}

std::vector<RobotSpawn> place_robots(const PlacementRequest& req, const Scenario& s) {
  SplitMix64 rng(req.seed);
  const double rr = s.robot_radius;
  std::vector<Shape> shapes;
  for (const auto& o : s.obstacles) shapes.push_back(shape_of(o));
  const bool use_grid = grid_usable({req.min, req.max}, req.min_spacing);
  const double work_per_candidate = 1.0 + static_cast<double>(shapes.size());
  double work = 0.0;
  auto valid = [&](double x, double y, const std::vector<std::array<double, 2>>& placed, const PointGrid& grid) {
    if (x < rr || y < rr || x > s.arena.width - rr || y > s.arena.height - rr) return false;
    for (const auto& shape : shapes)
      if (signed_distance(shape, {x, y}) < rr + 0.1) return false;
    auto too_close = [&](std::uint32_t i) { return std::hypot(x - placed[i][0], y - placed[i][1]) < req.min_spacing; };
    if (use_grid) return !grid.any_near({x, y}, too_close);
    for (std::uint32_t i = 0; i < placed.size(); ++i)
      if (too_close(i)) return false;
    return true;
  };
  bool out_of_work = false;
  for (int attempt = 0; attempt < 200 && !out_of_work; ++attempt) {
    std::vector<std::array<double, 2>> placed;
    PointGrid grid(use_grid ? req.min_spacing : 1.0);
    for (std::size_t i = 0; i < req.count && !out_of_work; ++i) {
      bool ok = false;
      for (int tries = 0; tries < 5000 && !ok; ++tries) {
        if ((work += work_per_candidate) > kPlacementWorkBudget) {
          out_of_work = true;
          break;
        }
        const double x = rng.uniform(req.min[0], req.max[0]);
        const double y = rng.uniform(req.min[1], req.max[1]);
        if (valid(x, y, placed, grid)) {
          if (use_grid) grid.add({x, y}, static_cast<std::uint32_t>(placed.size()));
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
  // Random sequential placement jams near 55 % of the area covered by discs of diameter min_spacing.
  const double area = (req.max[0] - req.min[0]) * (req.max[1] - req.min[1]);
  const double jam = 0.547 * area / (3.14159265358979 * 0.25 * req.min_spacing * req.min_spacing);
  throw std::runtime_error("no valid placement of " + std::to_string(req.count) +
                           " robots found in the region (spacing, obstacles, connectivity)" +
                           (out_of_work ? "; gave up after " + std::to_string(static_cast<long long>(work)) +
                                              " candidate checks"
                                        : std::string()) +
                           (static_cast<double>(req.count) > jam
                                ? "; at min_spacing " + fmt_number(req.min_spacing) + " m about " +
                                      std::to_string(static_cast<long long>(jam)) + " robots fit"
                                : std::string()));
}

}  // namespace shoal::world
