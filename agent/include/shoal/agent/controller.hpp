#pragma once
// A robot's controller: one explicit step from what it senses to what it does.
// It holds the robot's own state (mode, hierarchy, alpha, its BINN maps,
// remembered threats) and nothing else; it never sees transport types.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "shoal/agent/params.hpp"
#include "shoal/contract/command.hpp"
#include "shoal/contract/sensor_view.hpp"

namespace shoal::agent {

/// The landscape a robot steers by, for debugging and the replay viewer.
struct DebugSnapshot {
  int width = 0;           ///< cells along x
  int height = 0;          ///< cells along y
  double origin_x = 0.0;   ///< world position of the centre of cell (0,0) [m]
  double origin_y = 0.0;
  double cell_size = 0.0;  ///< [m]
  std::vector<double> activity;  ///< row-major by y: activity[iy*width + ix]
  double alpha_attraction = 0.5;
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// One control step.
  /// @param view what the robot senses now (its own pose included)
  /// @return heading [rad], speed [m/s] and the mode/index the body shows
  virtual Command step(const SensorView& view) = 0;
  /// The map the robot currently steers by (empty when it has none).
  virtual DebugSnapshot debug() const { return {}; }
};

/// The methods --method names. `paper` is the paper's method as written (every
/// shoal rule off, paper_params()); `shoal` is the same controller with
/// shoal's rules (ShoalRules). fixed-ratio and zhao are shoal's controller
/// with the ratio rule replaced (the ablation of Sec. IV-D-1; Zhao et al.
/// 2018's distance-only ratio); novak and berlinger are the baselines.
enum class Method { Paper, Shoal, FixedRatio, Zhao, Novak, Berlinger };

/// The method named `name`; "proposed" (what the paper proposes) is `paper`.
std::optional<Method> method_from_string(std::string_view name);
std::string_view to_string(Method m);
/// Names accepted by --method, for help texts.
std::string_view method_names();
/// Every method, in the order of method_names().
std::vector<Method> all_methods();

/// The parameters a method runs with when no file or override says otherwise.
AgentParams default_params(Method method);
/// Why `params` do not fit `method` (empty when they do): `paper` runs with
/// every shoal rule off, so a params file that switches one on is refused
/// rather than reported under the paper's name.
std::string method_params_conflict(Method method, const AgentParams& params);

/// The parameters `method` runs with: default_params(method), overridden by
/// `file` when it is not empty.
/// @throws ParamsError on a bad file, or when the result does not fit the method
AgentParams load_method_params(Method method, const std::filesystem::path& file);

std::unique_ptr<Controller> make_controller(Method method, const AgentParams& params);

}  // namespace shoal::agent
