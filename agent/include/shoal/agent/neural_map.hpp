#pragma once
// A BINN placed in the world: cell (ix, iy) is the neuron at the centre of the
// square [ox + ix L_n, ox + (ix+1) L_n) x [oy + iy L_n, oy + (iy+1) L_n).
// All maps of all robots share one lattice anchored at the arena origin, so a
// robot-centred map recentres by whole cells.

#include <optional>

#include <Eigen/Core>

#include "shoal/agent/shunting_grid.hpp"
#include "shoal/contract/sensor_view.hpp"

namespace shoal::agent {

struct Cell {
  int ix = 0;
  int iy = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

class NeuralMap {
 public:
  /// @param first_cell lattice index of cell (0,0); lattice cell i has its
  ///        centre at (i + 0.5) L_n from the arena origin.
  NeuralMap(int width, int height, Cell first_cell, const ShuntingParams& params);

  /// A map covering the whole arena.
  static NeuralMap covering(const Arena& arena, const ShuntingParams& params);
  /// A size x size map (size odd) centred on the lattice cell holding (x, y).
  static NeuralMap centred(int size, double x, double y, const ShuntingParams& params);

  ShuntingGrid& grid() { return grid_; }
  const ShuntingGrid& grid() const { return grid_; }
  Cell first_cell() const { return first_; }
  double cell_size() const { return grid_.params().cell_size; }

  /// Lattice index of the cell holding world position (x, y).
  Cell lattice_cell(double x, double y) const;
  /// Local cell holding (x, y), if it lies on this map.
  std::optional<Cell> cell_at(double x, double y) const;
  /// World position of the neuron of local cell c [m].
  Eigen::Vector2d position(Cell c) const;

  /// Recentres a robot-centred map on the lattice cell holding (x, y),
  /// shifting the activity so each neuron keeps its place in the world.
  void recentre(double x, double y);

  /// Sets I at the cell holding (x, y) (if on the map).
  void set_point_input(double x, double y, double value);
  /// Sets I on every cell whose square meets the open disk (x, y, r); when the
  /// disk meets no cell square's interior (r tiny), the cell holding its centre.
  void set_disk_input(double x, double y, double r, double value);
  /// Sets I on every cell whose square (half-open, as above) holds a point of the
  /// segment (x0, y0)-(x1, y1): a sensed piece of obstacle boundary. A segment
  /// along a cell line marks the cells on its upper side only, as lattice_cell
  /// assigns a point on the line.
  void set_segment_input(double x0, double y0, double x1, double y1, double value);
  /// Sets I on cells lying outside the arena.
  void set_outside_input(const Arena& arena, double value);

 private:
  ShuntingGrid grid_;
  Cell first_;
};

}  // namespace shoal::agent
