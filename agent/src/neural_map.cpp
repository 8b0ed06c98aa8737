#include "shoal/agent/neural_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shoal::agent {

NeuralMap::NeuralMap(int width, int height, Cell first_cell, const ShuntingParams& params)
    : grid_(width, height, params), first_(first_cell) {}

NeuralMap NeuralMap::covering(const Arena& arena, const ShuntingParams& params) {
  const int w = std::max(1, static_cast<int>(std::ceil(arena.width / params.cell_size - 1e-9)));
  const int h = std::max(1, static_cast<int>(std::ceil(arena.height / params.cell_size - 1e-9)));
  return NeuralMap(w, h, Cell{0, 0}, params);
}

NeuralMap NeuralMap::centred(int size, double x, double y, const ShuntingParams& params) {
  if (size < 3 || size % 2 == 0) throw std::invalid_argument("NeuralMap: local size must be odd and >= 3");
  NeuralMap m(size, size, Cell{0, 0}, params);
  const Cell c = m.lattice_cell(x, y);
  m.first_ = Cell{c.ix - size / 2, c.iy - size / 2};
  return m;
}

Cell NeuralMap::lattice_cell(double x, double y) const {
  const double l = cell_size();
  return Cell{static_cast<int>(std::floor(x / l)), static_cast<int>(std::floor(y / l))};
}

std::optional<Cell> NeuralMap::cell_at(double x, double y) const {
  const Cell g = lattice_cell(x, y);
  const Cell c{g.ix - first_.ix, g.iy - first_.iy};
  if (!grid_.contains(c.ix, c.iy)) return std::nullopt;
  return c;
}

Eigen::Vector2d NeuralMap::position(Cell c) const {
  const double l = cell_size();
  return {(first_.ix + c.ix + 0.5) * l, (first_.iy + c.iy + 0.5) * l};
}

void NeuralMap::recentre(double x, double y) {
  const Cell g = lattice_cell(x, y);
  const Cell want{g.ix - grid_.width() / 2, g.iy - grid_.height() / 2};
  const int dx = want.ix - first_.ix, dy = want.iy - first_.iy;
  if (dx == 0 && dy == 0) return;
  grid_.shift(dx, dy);
  first_ = want;
}

void NeuralMap::set_point_input(double x, double y, double value) {
  if (const auto c = cell_at(x, y)) grid_.set_input(c->ix, c->iy, value);
}

void NeuralMap::set_disk_input(double x, double y, double r, double value) {
  const double l = cell_size();
  const Cell lo = lattice_cell(x - r, y - r), hi = lattice_cell(x + r, y + r);
  bool any = false;
  for (int gx = lo.ix; gx <= hi.ix; ++gx) {
    for (int gy = lo.iy; gy <= hi.iy; ++gy) {
      // nearest point of the cell square to the disk centre
      const double nx = std::clamp(x, gx * l, (gx + 1) * l);
      const double ny = std::clamp(y, gy * l, (gy + 1) * l);
      const double d2 = (nx - x) * (nx - x) + (ny - y) * (ny - y);
      if (d2 >= r * r) continue;  // touching an edge is not meeting the square
      any = true;
      const Cell c{gx - first_.ix, gy - first_.iy};
      if (grid_.contains(c.ix, c.iy)) grid_.set_input(c.ix, c.iy, value);
    }
  }
  if (!any) set_point_input(x, y, value);
}

namespace {

// Does the segment p + t d, t in [0, 1], meet the half-open square
// [x0, x1) x [y0, y1), the lattice's own cell square? Liang-Barsky clips it to
// the closed square; the part inside misses the half-open one only if it lies
// wholly on the square's upper x or upper y side.
bool segment_meets_cell(double px, double py, double dx, double dy, double x0, double y0, double x1, double y1) {
  double lo = 0.0, hi = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {px - x0, x1 - px, py - y0, y1 - py};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;  // parallel to this side and outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) {
      lo = std::max(lo, t);
    } else {
      hi = std::min(hi, t);
    }
    if (lo > hi) return false;
  }
  const double ax = px + lo * dx, bx = px + hi * dx, ay = py + lo * dy, by = py + hi * dy;
  return !(ax == x1 && bx == x1) && !(ay == y1 && by == y1);
}

}  // namespace

void NeuralMap::set_segment_input(double x0, double y0, double x1, double y1, double value) {
  const double l = cell_size();
  // lattice cells of the segment's bounding box, limited to this map
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  const double fx0 = std::max(std::floor(std::min(x0, x1) / l), static_cast<double>(first_.ix));
  const double fx1 = std::min(std::floor(std::max(x0, x1) / l), static_cast<double>(first_.ix + grid_.width() - 1));
  const double fy0 = std::max(std::floor(std::min(y0, y1) / l), static_cast<double>(first_.iy));
  const double fy1 = std::min(std::floor(std::max(y0, y1) / l), static_cast<double>(first_.iy + grid_.height() - 1));
  if (fx0 > fx1 || fy0 > fy1) return;  // off this map
  const int gx0 = static_cast<int>(fx0), gx1 = static_cast<int>(fx1);
  const int gy0 = static_cast<int>(fy0), gy1 = static_cast<int>(fy1);
  for (int gx = gx0; gx <= gx1; ++gx) {
    for (int gy = gy0; gy <= gy1; ++gy) {
      if (segment_meets_cell(x0, y0, x1 - x0, y1 - y0, gx * l, gy * l, (gx + 1) * l, (gy + 1) * l)) {
        grid_.set_input(gx - first_.ix, gy - first_.iy, value);
      }
    }
  }
}

void NeuralMap::set_outside_input(const Arena& arena, double value) {
  const double l = cell_size();
  for (int ix = 0; ix < grid_.width(); ++ix) {
    for (int iy = 0; iy < grid_.height(); ++iy) {
      const double cx = (first_.ix + ix + 0.5) * l, cy = (first_.iy + iy + 0.5) * l;
      if (cx < 0.0 || cy < 0.0 || cx > arena.width || cy > arena.height) grid_.set_input(ix, iy, value);
    }
  }
}

}  // namespace shoal::agent
