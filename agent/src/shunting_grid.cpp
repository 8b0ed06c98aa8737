#include "shoal/agent/shunting_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace shoal::agent {
namespace {

// One step over raw column-major storage, as plain loops the compiler
// vectorises (the Eigen expression form took 8 passes over the grid). Every
// cell does the floating-point operations of total_inputs() and of the update
// formula in the same order, so the results are bit-identical to them; the
// AVX2 clone changes the vector width only. Never add a clone with FMA: GCC
// contracts a*b+c into one rounding even in ISO mode, which changes results.
//
// A large map computes only the cells whose result can differ from their
// present value. A cell's next value is a function of its own and its 8
// neighbours' activity and of its input: when none of them changed in the
// last step, the next value is the present one, bit for bit. Both buffers then
// already hold it (the cell was unchanged), so the cell is skipped. On a small
// map nearly every cell changes in every step (a robot-centred map moves with
// its robot), and there every cell is computed without looking for changes.
template <class T>
struct Constants {
  T A, B, D, beta, sigma, w_orth, w_diag, dt;
};
using StepConstants = Constants<double>;

/// Activity below this magnitude is flushed to 0 (ShuntingGrid::kFlushBelow in double).
template <class T>
constexpr T flush_below() {
  if constexpr (std::is_same_v<T, float>) {
    return ShuntingGrid::kFlushBelowFloat;
  } else {
    return ShuntingGrid::kFlushBelow;
  }
}

// The next activity of padded cell i (row stride ld): the update formula on its own activity,
// its 8 neighbours' [x]+ and [x - sigma]- and its rectified input, flushed to 0 below
// flush_below<T>(). Both kernels (every cell, changed cells) compute a cell with it. Unit:
// B = D = beta = 1 (the paper's values), where the products by them are exact and are left out.
// No __restrict on its pointers: the callers' own make the loops vectorise, and with these too
// GCC compiled the kernels to 12% more code.
template <class T, bool Diagonal, bool Unit>
[[gnu::always_inline]] inline T next_activity(int i, int ld, const T* x, const T* pos, const T* neg, const T* in_pos,
                                              const T* in_neg, const Constants<T>& k) {
  T se = k.w_orth * (((pos[i - 1] + pos[i + 1]) + pos[i - ld]) + pos[i + ld]);
  T si = k.w_orth * (((neg[i - 1] + neg[i + 1]) + neg[i - ld]) + neg[i + ld]);
  if constexpr (Diagonal) {
    se = se + k.w_diag * (((pos[i - ld - 1] + pos[i - ld + 1]) + pos[i + ld - 1]) + pos[i + ld + 1]);
    si = si + k.w_diag * (((neg[i - ld - 1] + neg[i - ld + 1]) + neg[i + ld - 1]) + neg[i + ld + 1]);
  }
  se = se + in_pos[i];
  T drive;
  if constexpr (Unit) {
    si = si + in_neg[i];
    drive = se - si;
  } else {
    si = k.beta * si + in_neg[i];
    drive = k.B * se - k.D * si;
  }
  const T v = (x[i] + k.dt * drive) / (T(1) + k.dt * ((k.A + se) + si));
  return std::abs(v) < flush_below<T>() ? T(0) : v;
}

// --- Every cell (maps of up to kTrackChangesAbove cells), in double or float ---
template <class T>
int block_columns(int w, int h) {
  constexpr std::size_t kScratchBytes = 24 * 1024;
  const auto whole = static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(h + 2) * 2 * sizeof(T);
  return whole <= kScratchBytes ? h : std::min(h, 8);
}

template <class T>
struct AllCellsBuffers {
  const T* x;          // padded activity, (w+2) x (h+2), column-major
  const T* input_pos;  // [I]+, padded like x
  const T* input_neg;  // [I]-, padded like x
  T* pos;              // block scratch, (w+2) x (block_columns+2): [x]+
  T* neg;              // block scratch: [x - sigma]-
  T* next;             // padded output
  int w, h;
};

// The cells of a block of columns, walked as one vector from its first to its
// last cell: every neighbour is then at a fixed offset (+-1, +-ld, +-ld+-1)
// and there is no per-column remainder. The border cells walked over are
// computed too and zeroed afterwards. Arrays are block-local except x, the
// inputs and out.
template <class T, bool Diagonal, bool Unit>
[[gnu::always_inline]] inline void block_cells(int w, int columns, const T* __restrict x, const T* __restrict pos, const T* __restrict neg,
                        const T* __restrict in_pos, const T* __restrict in_neg, T* __restrict out,
                        const Constants<T>& k) {
  const int ld = w + 2;
  const int first = ld + 1, last = ld * columns + w;
  for (int i = first; i <= last; ++i) {
    out[i] = next_activity<T, Diagonal, Unit>(i, ld, x, pos, neg, in_pos, in_neg, k);
  }
  for (int c = 1; c < columns; ++c) {
    out[c * ld + ld - 1] = T(0);
    out[(c + 1) * ld] = T(0);
  }
}

template <class T>
[[gnu::always_inline]] inline void rectify(int n, const T* __restrict x, T* __restrict pos, T* __restrict neg, T sigma) {
  for (int i = 0; i < n; ++i) {
    pos[i] = std::max(x[i], T(0));  // (x < 0 ? 0 : x), as Eigen's max(0.0)
    neg[i] = std::max(sigma - x[i], T(0));
  }
}

template <class T, bool Diagonal, bool Unit>
[[gnu::always_inline]] inline void sweep_all(const AllCellsBuffers<T>& b, const Constants<T>& k) {
  const int ld = b.w + 2;
  const int block = block_columns<T>(b.w, b.h);
  for (int c0 = 0; c0 < b.h; c0 += block) {
    const int columns = std::min(block, b.h - c0);
    const int at = c0 * ld;
    // padded columns c0 .. c0+columns+1 hold the block and its two neighbours
    rectify<T>((columns + 2) * ld, b.x + at, b.pos, b.neg, k.sigma);
    block_cells<T, Diagonal, Unit>(b.w, columns, b.x + at, b.pos, b.neg, b.input_pos + at, b.input_neg + at,
                                   b.next + at, k);
  }
}

template <class T>
[[gnu::always_inline]] inline void sweep_all(const AllCellsBuffers<T>& b, const Constants<T>& k) {
  const bool unit = k.B == T(1) && k.D == T(1) && k.beta == T(1);
  if (k.w_diag != T(0)) {
    unit ? sweep_all<T, true, true>(b, k) : sweep_all<T, true, false>(b, k);
  } else {
    unit ? sweep_all<T, false, true>(b, k) : sweep_all<T, false, false>(b, k);
  }
}

[[gnu::target_clones("avx512f", "avx2", "default"), gnu::optimize("fp-contract=off")]] void step_all_cells(
    const AllCellsBuffers<double>& b, const Constants<double>& k) {
  sweep_all<double>(b, k);
}

// Single precision (ShuntingParams::single_precision): twice the lanes per
// vector and a faster division; the same operations in the same order.
[[gnu::target_clones("avx512f", "avx2", "default"), gnu::optimize("fp-contract=off")]] void step_all_cells(
    const AllCellsBuffers<float>& b, const Constants<float>& k) {
  sweep_all<float>(b, k);
}

// --- Changed cells only (larger maps) ---
// [x]+ and [x - sigma]- are kept with the activity (each computed cell writes
// them too), so no pass rectifies the whole grid.
struct ChangedCellsBuffers {
  const double* x;          // padded activity, (w+2) x (h+2), column-major
  const double* pos;        // [x]+, padded like x
  const double* neg;        // [x - sigma]-, padded like x
  const double* input_pos;  // [I]+, padded like x
  const double* input_neg;  // [I]-, padded like x
  double* next;             // padded output and its [.]+ and [. - sigma]-
  double* next_pos;
  double* next_neg;
  int w, h;
};

// Cells first..last (padded indices), walked as one vector: every neighbour
// is at a fixed offset (+-1, +-ld, +-ld+-1).
template <bool Diagonal, bool Unit>
[[gnu::always_inline]] inline void cells(int ld, int first, int last, const double* __restrict x,
                                         const double* __restrict pos, const double* __restrict neg,
                                         const double* __restrict in_pos, const double* __restrict in_neg,
                                         double* __restrict out, double* __restrict out_pos,
                                         double* __restrict out_neg, const StepConstants& k) {
  for (int i = first; i <= last; ++i) {
    out[i] = next_activity<double, Diagonal, Unit>(i, ld, x, pos, neg, in_pos, in_neg, k);
  }
  // (a loop of its own: with it in the loop above, GCC does not vectorise that one for AVX2)
  for (int i = first; i <= last; ++i) {
    out_pos[i] = std::max(out[i], 0.0);  // (o < 0 ? 0 : o), as Eigen's max(0.0)
    out_neg[i] = std::max(k.sigma - out[i], 0.0);
  }
}

// The rows (padded, 1..w) of column c whose new value differs in any bit from
// the old one: [lo, hi], empty when lo > hi.
[[gnu::always_inline]] inline ShuntingGrid::Rows changed_rows(int ld, int c, ShuntingGrid::Rows computed,
                                                              const double* old_x, const double* new_x) {
  const std::uint64_t* a = reinterpret_cast<const std::uint64_t*>(old_x) + static_cast<std::ptrdiff_t>(c) * ld;
  const std::uint64_t* n = reinterpret_cast<const std::uint64_t*>(new_x) + static_cast<std::ptrdiff_t>(c) * ld;
  int lo = computed.lo, hi = computed.hi;
  while (lo <= hi && a[lo] == n[lo]) ++lo;
  while (hi >= lo && a[hi] == n[hi]) --hi;
  return {lo, hi};
}

template <bool Diagonal, bool Unit>
[[gnu::always_inline]] inline void sweep_changed(const ChangedCellsBuffers& b, const StepConstants& k, const ShuntingGrid::Rows* compute,
                  ShuntingGrid::Rows* changed) {
  const int ld = b.w + 2;
  const ShuntingGrid::Rows whole{1, b.w};
  for (int c = 1; c <= b.h;) {
    if (compute[c].empty()) {
      changed[c] = ShuntingGrid::Rows{};
      ++c;
      continue;
    }
    int d = c;  // a run of whole columns c..d is one walk; the border cells between them are zeroed after
    if (compute[c] == whole) {
      while (d < b.h && compute[d + 1] == whole) ++d;
    }
    cells<Diagonal, Unit>(ld, c * ld + compute[c].lo, d * ld + compute[d].hi, b.x, b.pos, b.neg, b.input_pos,
                          b.input_neg, b.next, b.next_pos, b.next_neg, k);
    for (int e = c; e < d; ++e) {
      for (int i : {e * ld + ld - 1, (e + 1) * ld}) b.next[i] = b.next_pos[i] = b.next_neg[i] = 0.0;
    }
    for (int e = c; e <= d; ++e) changed[e] = changed_rows(ld, e, compute[e], b.x, b.next);
    c = d + 1;
  }
}

[[gnu::target_clones("avx512f", "avx2", "default"), gnu::optimize("fp-contract=off")]] void step_changed_cells(
    const ChangedCellsBuffers& b, const StepConstants& k, const ShuntingGrid::Rows* compute, ShuntingGrid::Rows* changed) {
  const bool unit = k.B == 1.0 && k.D == 1.0 && k.beta == 1.0;
  if (k.w_diag != 0.0) {
    unit ? sweep_changed<true, true>(b, k, compute, changed) : sweep_changed<true, false>(b, k, compute, changed);
  } else {
    unit ? sweep_changed<false, true>(b, k, compute, changed) : sweep_changed<false, false>(b, k, compute, changed);
  }
}

std::uint64_t bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

}  // namespace

double lateral_weight(double distance, double mu, double r0) {
  if (distance <= 0.0 || distance > r0 * (1.0 + 1e-12)) return 0.0;
  return mu / distance;
}

ShuntingGrid::ShuntingGrid(int width, int height, const ShuntingParams& params)
    : width_(width), height_(height), params_(params), tracks_changes_(width * height > kTrackChangesAbove) {
  if (width < 1 || height < 1) throw std::invalid_argument("ShuntingGrid: size must be positive");
  if (params.sigma > 0.0) throw std::invalid_argument("ShuntingGrid: sigma must be <= 0");
  w_orth_ = lateral_weight(params.cell_size, params.mu, params.r0);
  w_diag_ = lateral_weight(params.cell_size * std::sqrt(2.0), params.mu, params.r0);
  x_ = Eigen::ArrayXXd::Zero(width + 2, height + 2);
  next_ = x_;
  input_ = Eigen::ArrayXXd::Zero(width, height);
  pos_ = x_;
  neg_ = x_;
  next_pos_ = x_;
  next_neg_ = x_;
  input_pos_ = x_;
  input_neg_ = x_;
  new_input_pos_ = input_;
  new_input_neg_ = input_;
  if (params.single_precision && !tracks_changes_) {
    const Eigen::ArrayXXf zero = Eigen::ArrayXXf::Zero(width + 2, height + 2);
    single_ = Single{zero, zero, zero, zero, zero, zero};
  }
  // columns 0 and h+1 (the border) stay empty: never computed, never changed
  changed_.assign(static_cast<std::size_t>(height + 2), Rows{});
  input_rows_ = changed_;
  compute_ = changed_;
}

void ShuntingGrid::set_activity(int ix, int iy, double v) {
  x_(ix + 1, iy + 1) = v;
  everything_changed_ = true;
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
  const Eigen::ArrayXXd pos = x_.max(0.0);
  const Eigen::ArrayXXd neg = (params_.sigma - x_).max(0.0);
  lateral_sums(pos, s_e);
  lateral_sums(neg, s_i);
  s_e += input_.max(0.0);
  s_i = params_.beta * s_i + (-input_).max(0.0);
}

void ShuntingGrid::step(double dt) {
  const StepConstants constants{params_.A, params_.B, params_.D, params_.beta, params_.sigma, w_orth_, w_diag_, dt};
  if (single_) {
    integrate(dt, 1);
    return;
  }
  if (!tracks_changes_) {
    if (input_changed_) take_input();
    // pos_ and neg_ are the kernel's scratch here; the border of next_ stays zero
    step_all_cells(AllCellsBuffers<double>{x_.data(), input_pos_.data(), input_neg_.data(), pos_.data(), neg_.data(),
                                           next_.data(), width_, height_},
                   constants);
    x_.swap(next_);
    return;
  }
  if (dt != last_dt_) everything_changed_ = true;  // the same state gives another result
  last_dt_ = dt;
  const Rows whole{1, width_};
  if (everything_changed_) {
    // the state did not come from the last step: rectify it and compute every cell
    const auto n = static_cast<std::size_t>(x_.size());
    for (std::size_t i = 0; i < n; ++i) {
      pos_.data()[i] = std::max(x_.data()[i], 0.0);
      neg_.data()[i] = std::max(params_.sigma - x_.data()[i], 0.0);
    }
    for (int c = 1; c <= height_; ++c) compute_[c] = whole;
    everything_changed_ = false;
  } else {
    // a cell is computed when it, a neighbour or its input changed
    for (int c = 1; c <= height_; ++c) {
      const Rows near = changed_[c - 1].merged(changed_[c]).merged(changed_[c + 1]);
      compute_[c] = near.empty() ? Rows{} : Rows{std::max(near.lo - 1, 1), std::min(near.hi + 1, width_)};
    }
  }
  if (input_changed_) take_input();
  for (int c = 1; c <= height_; ++c) compute_[c] = compute_[c].merged(input_rows_[c]);
  std::fill(input_rows_.begin(), input_rows_.end(), Rows{});
  step_changed_cells(ChangedCellsBuffers{x_.data(), pos_.data(), neg_.data(), input_pos_.data(), input_neg_.data(),
                                         next_.data(), next_pos_.data(), next_neg_.data(), width_, height_},
                     constants, compute_.data(), changed_.data());
  x_.swap(next_);
  pos_.swap(next_pos_);
  neg_.swap(next_neg_);
}

void ShuntingGrid::take_input() {
  input_changed_ = false;
  if (single_) {
    single_->input_pos.block(1, 1, width_, height_) = input_.max(0.0).cast<float>();
    single_->input_neg.block(1, 1, width_, height_) = (-input_).max(0.0).cast<float>();
    input_pos_.block(1, 1, width_, height_) = input_.max(0.0);  // as in double: total_inputs() reads input_
    input_neg_.block(1, 1, width_, height_) = (-input_).max(0.0);
    return;
  }
  // the same operations as total_inputs(); the padding stays 0
  if (!tracks_changes_) {
    input_pos_.block(1, 1, width_, height_) = input_.max(0.0);
    input_neg_.block(1, 1, width_, height_) = (-input_).max(0.0);
    return;
  }
  new_input_pos_ = input_.max(0.0);
  new_input_neg_ = (-input_).max(0.0);
  for (int iy = 0; iy < height_; ++iy) {
    Rows& rows = input_rows_[iy + 1];
    for (int ix = 0; ix < width_; ++ix) {
      double& p = input_pos_(ix + 1, iy + 1);
      double& n = input_neg_(ix + 1, iy + 1);
      if (bits(p) != bits(new_input_pos_(ix, iy)) || bits(n) != bits(new_input_neg_(ix, iy))) {
        rows = rows.merged(Rows{ix + 1, ix + 1});
        p = new_input_pos_(ix, iy);
        n = new_input_neg_(ix, iy);
      }
    }
  }
}

void ShuntingGrid::integrate(double dt, int n) {
  if (!single_) {
    for (int i = 0; i < n; ++i) step(dt);
    return;
  }
  // In float from the double activity and back: a float widened to double and
  // narrowed again is itself, so n steps here equal n calls of step().
  if (input_changed_) take_input();
  single_->x = x_.cast<float>();
  const auto f = [](double v) { return static_cast<float>(v); };
  const Constants<float> k{f(params_.A), f(params_.B), f(params_.D), f(params_.beta), f(params_.sigma), f(w_orth_),
                           f(w_diag_), f(dt)};
  auto& s = *single_;
  for (int i = 0; i < n; ++i) {
    step_all_cells(AllCellsBuffers<float>{s.x.data(), s.input_pos.data(), s.input_neg.data(), s.pos.data(),
                                          s.neg.data(), s.next.data(), width_, height_},
                   k);
    s.x.swap(s.next);
  }
  x_ = s.x.cast<double>();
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
  everything_changed_ = true;
}

}  // namespace shoal::agent
