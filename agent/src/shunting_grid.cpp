#include "shoal/agent/shunting_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shoal::agent {
namespace {

// One step over raw column-major storage, as plain loops the compiler
// vectorises (the Eigen expression form took 8 passes over the grid). Every
// cell does the floating-point operations of total_inputs() and of the update
// formula in the same order, so the results are bit-identical to them; the
// AVX2 clone changes the vector width only. Never add a clone with FMA: GCC
// contracts a*b+c into one rounding even in ISO mode, which changes results.
// Columns of cells per block, so that a block's scratch (two padded arrays)
// stays in L1: a small map is one block, a large one goes 8 columns at a time.
int block_columns(int w, int h) {
  constexpr std::size_t kScratchBytes = 24 * 1024;
  const auto whole = static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(h + 2) * 2 * sizeof(double);
  return whole <= kScratchBytes ? h : std::min(h, 8);
}

struct StepBuffers {
  const double* x;          // padded activity, (w+2) x (h+2), column-major
  const double* input_pos;  // [I]+, padded like x
  const double* input_neg;  // [I]-, padded like x
  double* pos;              // block scratch, (w+2) x (block_columns+2): [x]+
  double* neg;              // block scratch: [x - sigma]-
  double* next;             // padded output
  int w, h;
};

struct StepConstants {
  double A, B, D, beta, sigma, w_orth, w_diag, dt;
};

// The cells of a block of columns, walked as one vector from its first to its
// last cell: every neighbour is then at a fixed offset (+-1, +-ld, +-ld+-1)
// and there is no per-column remainder. The border cells walked over are
// computed too and zeroed afterwards. Arrays are block-local except x, the
// inputs and out. Unit: B = D = beta = 1 (the paper's values), where the
// products by them are exact and are left out.
template <bool Diagonal, bool Unit>
inline void block_cells(int w, int columns, const double* __restrict x, const double* __restrict pos,
                        const double* __restrict neg, const double* __restrict in_pos,
                        const double* __restrict in_neg, double* __restrict out, const StepConstants& k) {
  const int ld = w + 2;
  const int first = ld + 1, last = ld * columns + w;
  for (int i = first; i <= last; ++i) {
    double se = k.w_orth * (((pos[i - 1] + pos[i + 1]) + pos[i - ld]) + pos[i + ld]);
    double si = k.w_orth * (((neg[i - 1] + neg[i + 1]) + neg[i - ld]) + neg[i + ld]);
    if constexpr (Diagonal) {
      se = se + k.w_diag * (((pos[i - ld - 1] + pos[i - ld + 1]) + pos[i + ld - 1]) + pos[i + ld + 1]);
      si = si + k.w_diag * (((neg[i - ld - 1] + neg[i - ld + 1]) + neg[i + ld - 1]) + neg[i + ld + 1]);
    }
    se = se + in_pos[i];
    double drive;
    if constexpr (Unit) {
      si = si + in_neg[i];
      drive = se - si;
    } else {
      si = k.beta * si + in_neg[i];
      drive = k.B * se - k.D * si;
    }
    const double v = (x[i] + k.dt * drive) / (1.0 + k.dt * ((k.A + se) + si));
    out[i] = std::abs(v) < ShuntingGrid::kFlushBelow ? 0.0 : v;
  }
  for (int c = 1; c < columns; ++c) {
    out[c * ld + ld - 1] = 0.0;
    out[(c + 1) * ld] = 0.0;
  }
}

inline void rectify(int n, const double* __restrict x, double* __restrict pos, double* __restrict neg, double sigma) {
  for (int i = 0; i < n; ++i) {
    pos[i] = std::max(x[i], 0.0);  // (x < 0 ? 0 : x), as Eigen's max(0.0)
    neg[i] = std::max(sigma - x[i], 0.0);
  }
}

template <bool Diagonal, bool Unit>
inline void sweep(const StepBuffers& b, const StepConstants& k) {
  const int ld = b.w + 2;
  const int block = block_columns(b.w, b.h);
  for (int c0 = 0; c0 < b.h; c0 += block) {
    const int columns = std::min(block, b.h - c0);
    const int at = c0 * ld;
    // padded columns c0 .. c0+columns+1 hold the block and its two neighbours
    rectify((columns + 2) * ld, b.x + at, b.pos, b.neg, k.sigma);
    block_cells<Diagonal, Unit>(b.w, columns, b.x + at, b.pos, b.neg, b.input_pos + at, b.input_neg + at,
                                b.next + at, k);
  }
}

[[gnu::target_clones("avx512f", "avx2", "default"), gnu::optimize("fp-contract=off")]] void step_cells(
    const StepBuffers& b, const StepConstants& k) {
  const bool unit = k.B == 1.0 && k.D == 1.0 && k.beta == 1.0;
  if (k.w_diag != 0.0) {
    unit ? sweep<true, true>(b, k) : sweep<true, false>(b, k);
  } else {
    unit ? sweep<false, true>(b, k) : sweep<false, false>(b, k);
  }
}

}  // namespace

double lateral_weight(double distance, double mu, double r0) {
  if (distance <= 0.0 || distance > r0 * (1.0 + 1e-12)) return 0.0;
  return mu / distance;
}

ShuntingGrid::ShuntingGrid(int width, int height, const ShuntingParams& params)
    : width_(width), height_(height), params_(params) {
  if (width < 1 || height < 1) throw std::invalid_argument("ShuntingGrid: size must be positive");
  if (params.sigma > 0.0) throw std::invalid_argument("ShuntingGrid: sigma must be <= 0");
  w_orth_ = lateral_weight(params.cell_size, params.mu, params.r0);
  w_diag_ = lateral_weight(params.cell_size * std::sqrt(2.0), params.mu, params.r0);
  x_ = Eigen::ArrayXXd::Zero(width + 2, height + 2);
  next_ = x_;
  input_ = Eigen::ArrayXXd::Zero(width, height);
  pos_ = x_;
  neg_ = x_;
  input_pos_ = x_;
  input_neg_ = x_;
}

// out = w_orth * (4 orthogonal neighbours of p) + w_diag * (4 diagonal ones),
// for the interior cells of the padded array p.
void ShuntingGrid::lateral_sums(const Eigen::ArrayXXd& p, Eigen::ArrayXXd& out) const {
  const int w = width_, h = height_;
  out = w_orth_ * (p.block(0, 1, w, h) + p.block(2, 1, w, h) + p.block(1, 0, w, h) + p.block(1, 2, w, h));
  if (w_diag_ != 0.0) {
    out += w_diag_ * (p.block(0, 0, w, h) + p.block(2, 0, w, h) + p.block(0, 2, w, h) + p.block(2, 2, w, h));
  }
}

void ShuntingGrid::total_inputs(Eigen::ArrayXXd& s_e, Eigen::ArrayXXd& s_i) const {
  // The zero border reads as [0]+ = 0 and [0 - sigma]- = 0 (sigma <= 0): no neighbour.
  pos_ = x_.max(0.0);
  neg_ = (params_.sigma - x_).max(0.0);
  lateral_sums(pos_, s_e);
  lateral_sums(neg_, s_i);
  s_e += input_.max(0.0);
  s_i = params_.beta * s_i + (-input_).max(0.0);
}

void ShuntingGrid::step(double dt) {
  if (input_changed_) {
    // the same operations as total_inputs(); the padding stays 0
    input_pos_.block(1, 1, width_, height_) = input_.max(0.0);
    input_neg_.block(1, 1, width_, height_) = (-input_).max(0.0);
    input_changed_ = false;
  }
  // The border of next_ stays zero: only interior cells are written.
  step_cells(StepBuffers{x_.data(), input_pos_.data(), input_neg_.data(), pos_.data(), neg_.data(), next_.data(),
                         width_, height_},
             StepConstants{params_.A, params_.B, params_.D, params_.beta, params_.sigma, w_orth_, w_diag_, dt});
  x_.swap(next_);
}

void ShuntingGrid::integrate(double dt, int n) {
  for (int i = 0; i < n; ++i) step(dt);
}

double ShuntingGrid::equilibrium_residual() const {
  Eigen::ArrayXXd s_e, s_i;
  total_inputs(s_e, s_i);
  const double A = params_.A, B = params_.B, D = params_.D;
  const Eigen::ArrayXXd eq = (B * s_e - D * s_i) / (A + s_e + s_i);
  return (x_.block(1, 1, width_, height_) - eq).abs().maxCoeff();
}

void ShuntingGrid::shift(int dx, int dy) {
  next_.setZero();
  const int w = width_, h = height_;
  const int cols = w - std::abs(dx), rows = h - std::abs(dy);
  if (cols > 0 && rows > 0) {
    // destination cell ix receives source ix + dx
    const int src_x = std::max(dx, 0), dst_x = std::max(-dx, 0);
    const int src_y = std::max(dy, 0), dst_y = std::max(-dy, 0);
    next_.block(1 + dst_x, 1 + dst_y, cols, rows) = x_.block(1 + src_x, 1 + src_y, cols, rows);
  }
  x_.swap(next_);
  input_.setZero();
  input_changed_ = true;
}

}  // namespace shoal::agent
