#include "calibration_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace shoal::study {
namespace {

double round_significant(double v) {
  if (v == 0.0) return 0.0;
  return std::stod(fmt::format("{:.4g}", v));
}

double clamp01(double u) { return std::isnan(u) ? 0.0 : std::clamp(u, 0.0, 1.0); }

}  // namespace

const std::vector<Dimension>& calibration_space() {
  static const std::vector<Dimension> space{
      {"binn.beta", 0.0, 1.0, Scale::Linear, "inhibitory lateral scale beta, g = beta w (eq. 6)"},
      {"adaptive.stride", 0.01, 0.5, Scale::Log, "stride U of alpha_A per control step (Algorithm 1)"},
      {"forces.C_A", 0.5, 10.0, Scale::Log, "attractive force gain C_A (eq. 12)"},
      {"forces.C_R", 0.5, 10.0, Scale::Log, "repulsive force gain C_R (eq. 15, 16)"},
      {"forces.safe_distance", 15.0, 60.0, Scale::Linear, "d_s [m]: the threat repels while nearer (eq. 16)"},
      {"binn.dt", 0.002, 0.05, Scale::Log, "neural integration step [s]"},
      {"binn.iterations", 1.0, 50.0, Scale::Integer, "neural integration steps per control step"},
      {"adaptive.average_over", 0.0, 6.0, Scale::Integer, "Avr(i) over the k nearest robots seen; 0: all within R_s"},
      {"forces.robot_obstacle_distance", 0.0, 2.0, Scale::Linear,
       "robots nearer than this [m] are -E bodies on the robot's maps; 0: never"},
  };
  return space;
}

Setting decode(const std::vector<Dimension>& space, const std::vector<double>& u) {
  if (u.size() != space.size()) {
    throw std::invalid_argument(fmt::format("box point has {} coordinates, the space {}", u.size(), space.size()));
  }
  Setting out;
  for (std::size_t i = 0; i < space.size(); ++i) {
    const Dimension& d = space[i];
    const double x = clamp01(u[i]);
    switch (d.scale) {
      case Scale::Linear:
        out.push_back(std::clamp(round_significant(d.lo + x * (d.hi - d.lo)), d.lo, d.hi));
        break;
      case Scale::Log:
        out.push_back(std::clamp(round_significant(d.lo * std::pow(d.hi / d.lo, x)), d.lo, d.hi));
        break;
      case Scale::Integer: {
        const double cells = d.hi - d.lo + 1.0;
        out.push_back(d.lo + std::min(cells - 1.0, std::floor(x * cells)));
        break;
      }
    }
  }
  return out;
}

std::vector<double> encode(const std::vector<Dimension>& space, const Setting& values) {
  if (values.size() != space.size()) {
    throw std::invalid_argument(fmt::format("setting has {} values, the space {}", values.size(), space.size()));
  }
  std::vector<double> u;
  for (std::size_t i = 0; i < space.size(); ++i) {
    const Dimension& d = space[i];
    const double v = std::clamp(values[i], d.lo, d.hi);
    switch (d.scale) {
      case Scale::Linear:
        u.push_back((v - d.lo) / (d.hi - d.lo));
        break;
      case Scale::Log:
        u.push_back(std::log(v / d.lo) / std::log(d.hi / d.lo));
        break;
      case Scale::Integer:
        u.push_back((std::round(v) - d.lo + 0.5) / (d.hi - d.lo + 1.0));
        break;
    }
    u.back() = clamp01(u.back());
  }
  return u;
}

Setting setting_of(const std::vector<Dimension>& space, const agent::AgentParams& p) {
  Setting out;
  for (const auto& d : space) {
    if (d.key == "binn.beta") out.push_back(p.binn.beta);
    else if (d.key == "adaptive.stride") out.push_back(p.adaptive.stride);
    else if (d.key == "forces.C_A") out.push_back(p.forces.C_A);
    else if (d.key == "forces.C_R") out.push_back(p.forces.C_R);
    else if (d.key == "forces.safe_distance") out.push_back(p.forces.safe_distance);
    else if (d.key == "binn.dt") out.push_back(p.binn.dt);
    else if (d.key == "binn.iterations") out.push_back(p.binn.iterations);
    else if (d.key == "adaptive.average_over") out.push_back(p.adaptive.average_over);
    else if (d.key == "forces.robot_obstacle_distance") out.push_back(p.forces.robot_obstacle_distance);
    else throw std::invalid_argument("calibration space: no parameter " + d.key);
  }
  return out;
}

std::string format_value(const Dimension& d, double v) {
  if (d.scale == Scale::Integer) return fmt::format("{}", static_cast<long long>(std::llround(v)));
  return fmt::format("{}", v);
}

std::vector<agent::ParamOverride> setting_overrides(const std::vector<Dimension>& space, const Setting& values) {
  std::vector<agent::ParamOverride> out;
  for (std::size_t i = 0; i < space.size() && i < values.size(); ++i) {
    out.push_back({space[i].key, format_value(space[i], values[i])});
  }
  return out;
}

}  // namespace shoal::study
