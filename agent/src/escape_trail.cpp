#include "shoal/agent/escape_trail.hpp"

namespace shoal::agent {

std::optional<Cell> EscapeTrail::step(Cell here) {
  if (cell_ && !(*cell_ == here)) came_from_ = cell_;
  cell_ = here;
  return came_from_;
}

void EscapeTrail::reset() {
  cell_.reset();
  came_from_.reset();
}

}  // namespace shoal::agent
