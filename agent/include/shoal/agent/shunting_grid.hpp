#pragma once
// The bio-inspired neural network (BINN): a W x H grid of Grossberg shunting
// neurons at spacing L_n with lateral connections to the 8 neighbours,
// eq. (5)-(8):
//   dx_k/dt = -A x_k + (B - x_k) S_e - (D + x_k) S_i
//   S_e = [I_k]+ + sum_l w_kl [x_l]+,   S_i = [I_k]- + sum_l g_kl [x_l - sigma]-
//   w_kl = mu/|kl| for 0 < |kl| <= r0, g_kl = beta w_kl.
// Cells are addressed (ix, iy); ix grows along x, iy along y.

#include <cstdint>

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
};

class ShuntingGrid {
 public:
  /// Activity below this magnitude is flushed to 0 so that decaying activity
  /// never enters the (slow) denormal range.
  static constexpr double kFlushBelow = 1e-280;

  ShuntingGrid(int width, int height, const ShuntingParams& params);

  int width() const { return width_; }
  int height() const { return height_; }
  const ShuntingParams& params() const { return params_; }
  /// Lateral weights of eq. (7): orthogonal and diagonal neighbours.
  double weight_orthogonal() const { return w_orth_; }
  double weight_diagonal() const { return w_diag_; }

  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  double activity(int ix, int iy) const { return x_(ix + 1, iy + 1); }
  void set_activity(int ix, int iy, double v) { x_(ix + 1, iy + 1) = v; }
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
  /// step(dt) n times.
  void integrate(double dt, int n);

  /// Excitatory and inhibitory inputs of eq. (6) for the current activity.
  void total_inputs(Eigen::ArrayXXd& s_e, Eigen::ArrayXXd& s_i) const;
  /// Largest |x - (B S_e - D S_i)/(A + S_e + S_i)| over the grid.
  double equilibrium_residual() const;

  /// Moves the content by (dx, dy) cells: the activity at (ix, iy) goes to
  /// (ix - dx, iy - dy); cells shifted in are 0. Used when a robot-centred
  /// map recentres after its robot moved dx, dy cells. Inputs are cleared.
  void shift(int dx, int dy);

 private:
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
  bool input_changed_ = true;
  // scratch, allocated once
  mutable Eigen::ArrayXXd pos_, neg_;
};

/// Lateral weight of eq. (7) for neurons at distance d.
double lateral_weight(double distance, double mu, double r0);

}  // namespace shoal::agent
