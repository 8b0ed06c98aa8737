#pragma once
// The bio-inspired neural network (BINN): a W x H grid of Grossberg shunting
// neurons at spacing L_n with lateral connections to the 8 neighbours,
// eq. (5)-(8):
//   dx_k/dt = -A x_k + (B - x_k) S_e - (D + x_k) S_i
//   S_e = [I_k]+ + sum_l w_kl [x_l]+,   S_i = [I_k]- + sum_l g_kl [x_l - sigma]-
//   w_kl = mu/|kl| for 0 < |kl| <= r0, g_kl = beta w_kl.
// Cells are addressed (ix, iy); ix grows along x, iy along y.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace shoal::agent {

struct ShuntingParams {
  double A = 15.0;
  double B = 1.0;
  double D = 1.0;
  double mu = 1.0;
  double beta = 1.0;
  double sigma = -0.5;  ///< must be <= 0 (cells outside the grid read as activity 0)
  double cell_size = 1.0;
  double r0 = 1.4142135623730951;
  /// Integrate a map of at most ShuntingGrid::kTrackChangesAbove cells in
  /// float (activity still read and written as double). A 17 x 17 map spans
  /// a factor of about 13^16 in activity, well inside float's range; the
  /// arena map (about 1e-71 across 70 cells) is always double.
  bool single_precision = false;
};

class ShuntingGrid {
 public:
  /// Activity below this magnitude is flushed to 0 so that decaying activity
  /// never enters the (slow) denormal range.
  static constexpr double kFlushBelow = 1e-280;
  /// The same in single precision: far above float's smallest normal (1.2e-38).
  static constexpr float kFlushBelowFloat = 1e-30f;
  /// Maps of more cells than this compute only the cells that can change
  /// (bit-identical to computing all); smaller ones compute every cell.
  static constexpr int kTrackChangesAbove = 1024;

  ShuntingGrid(int width, int height, const ShuntingParams& params);

  int width() const { return width_; }
  int height() const { return height_; }
  const ShuntingParams& params() const { return params_; }
  /// Lateral weights of eq. (7): orthogonal and diagonal neighbours.
  double weight_orthogonal() const { return w_orth_; }
  double weight_diagonal() const { return w_diag_; }

  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  double activity(int ix, int iy) const { return x_(ix + 1, iy + 1); }
  void set_activity(int ix, int iy, double v);
  double input(int ix, int iy) const { return input_(ix, iy); }
  void set_input(int ix, int iy, double v) {
    input_(ix, iy) = v;
    input_changed_ = true;
  }
  void clear_input() {
    input_.setZero();
    input_changed_ = true;
  }

  /// Activity as a width x height array (ix, iy), without the padding.
  Eigen::ArrayXXd activity_array() const { return x_.block(1, 1, width_, height_); }

  /// One linearly-implicit step of length dt (double-buffered Jacobi):
  ///   x <- (x + dt (B S_e - D S_i)) / (1 + dt (A + S_e + S_i)),
  /// with S_e, S_i from the previous activity. Stays in [-D, B] for any dt > 0
  /// (it is a convex combination of x and the equilibrium value).
  void step(double dt);
  /// step(dt) n times (with single_precision, n steps in float between one
  /// conversion from and one back to double: the same result).
  void integrate(double dt, int n);

  /// Excitatory and inhibitory inputs of eq. (6) for the current activity.
  void total_inputs(Eigen::ArrayXXd& s_e, Eigen::ArrayXXd& s_i) const;
  /// Largest |x - (B S_e - D S_i)/(A + S_e + S_i)| over the grid.
  double equilibrium_residual() const;

  /// Rows [lo, hi] of one column of the padded grid (empty when lo > hi).
  struct Rows {
    int lo = 1;
    int hi = 0;
    bool empty() const { return lo > hi; }
    Rows merged(Rows o) const {
      if (o.empty()) return *this;
      if (empty()) return o;
      return Rows{std::min(lo, o.lo), std::max(hi, o.hi)};
    }
    friend bool operator==(const Rows&, const Rows&) = default;
  };

  /// Moves the content by (dx, dy) cells: the activity at (ix, iy) goes to
  /// (ix - dx, iy - dy); cells shifted in are 0. Used when a robot-centred
  /// map recentres after its robot moved dx, dy cells. Inputs are cleared.
  void shift(int dx, int dy);

 private:
  /// Rectifies a changed input and notes the rows where it changed.
  void take_input();
  void lateral_sums(const Eigen::ArrayXXd& p, Eigen::ArrayXXd& out) const;

  int width_;
  int height_;
  ShuntingParams params_;
  double w_orth_;
  double w_diag_;
  Eigen::ArrayXXd x_;      ///< (width+2) x (height+2), zero border
  Eigen::ArrayXXd next_;   ///< double buffer, same shape
  Eigen::ArrayXXd input_;  ///< width x height external input I
  // [I]+ and [I]- padded like x_: the input is held over the `iterations`
  // steps of a control step, so it is rectified once, not in every step.
  Eigen::ArrayXXd input_pos_, input_neg_;
  Eigen::ArrayXXd new_input_pos_, new_input_neg_;  ///< scratch of take_input(), width x height
  bool input_changed_ = true;
  // [x]+ and [x - sigma]- of x_ and of next_, kept with them (each step writes
  // them with the activity, so no pass rectifies the whole grid)
  Eigen::ArrayXXd pos_, neg_, next_pos_, next_neg_;
  // What changed: per padded column, the rows whose activity changed in the
  // last step and those whose input changed since; and the rows to compute.
  std::vector<Rows> changed_, input_rows_, compute_;
  bool tracks_changes_;
  struct Single {  ///< the float copies of a map integrated in single precision
    Eigen::ArrayXXf x, next, pos, neg, input_pos, input_neg;
  };
  std::optional<Single> single_;
  bool everything_changed_ = true;  ///< the state is not the last step's result (new, shifted, set)
  double last_dt_ = 0.0;
};

/// Lateral weight of eq. (7) for neurons at distance d.
double lateral_weight(double distance, double mu, double r0);

}  // namespace shoal::agent
