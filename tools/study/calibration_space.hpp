#pragma once
// The parameters the paper leaves open, as a calibration searches them: each
// a documented range, continuous (linear or logarithmic) or integer, mapped
// onto [0, 1] so that an optimiser sees the unit box [0, 1]^n.

#include <string>
#include <vector>

#include "shoal/agent/param_overrides.hpp"
#include "shoal/agent/params.hpp"

namespace shoal::study {

enum class Scale {
  Linear,   ///< value = lo + u (hi - lo)
  Log,      ///< value = lo (hi / lo)^u: ranges spanning more than a decade
  Integer,  ///< hi - lo + 1 equal cells of u, one per integer
};

struct Dimension {
  std::string key;   ///< parameter key, as --set takes it
  double lo = 0.0;
  double hi = 1.0;
  Scale scale = Scale::Linear;
  std::string what;  ///< what the parameter is (report, --help)
};

/// The calibration space, in its fixed order (docs/calibration.md).
const std::vector<Dimension>& calibration_space();

/// One point of the space: a value per dimension, in space order. Continuous
/// values are rounded to 4 significant digits and integers to integers, so
/// the value logged is exactly the value run.
using Setting = std::vector<double>;

/// The setting at box point `u` (each coordinate clamped to [0, 1]).
/// @throws std::invalid_argument when `u` has the wrong size
Setting decode(const std::vector<Dimension>& space, const std::vector<double>& u);

/// A box point that decodes to `values` (clamped to the ranges); for an
/// integer, the centre of its cell.
std::vector<double> encode(const std::vector<Dimension>& space, const Setting& values);

/// The values `params` has for the space's keys.
/// @throws std::invalid_argument for a key the space does not know
Setting setting_of(const std::vector<Dimension>& space, const agent::AgentParams& params);

/// The setting as --set overrides, e.g. binn.beta=0.25, binn.iterations=12.
std::vector<agent::ParamOverride> setting_overrides(const std::vector<Dimension>& space, const Setting& values);

/// One value as written in overrides and logs ("0.07", "12").
std::string format_value(const Dimension& d, double v);

}  // namespace shoal::study
