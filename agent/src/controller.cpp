#include "shoal/agent/controller.hpp"

#include <fmt/format.h>

#include "shoal/agent/berlinger_controller.hpp"
#include "shoal/agent/binn_controller.hpp"
#include "shoal/agent/novak_controller.hpp"
#include "shoal/agent/params_io.hpp"

namespace shoal::agent {

std::optional<Method> method_from_string(std::string_view name) {
  if (name == "paper" || name == "proposed") return Method::Paper;
  if (name == "shoal") return Method::Shoal;
  if (name == "fixed-ratio") return Method::FixedRatio;
  if (name == "zhao") return Method::Zhao;
  if (name == "novak") return Method::Novak;
  if (name == "berlinger") return Method::Berlinger;
  return std::nullopt;
}

std::string_view to_string(Method m) {
  switch (m) {
    case Method::Paper: return "paper";
    case Method::Shoal: return "shoal";
    case Method::FixedRatio: return "fixed-ratio";
    case Method::Zhao: return "zhao";
    case Method::Novak: return "novak";
    case Method::Berlinger: return "berlinger";
  }
  return "?";
}

std::string_view method_names() { return "paper (alias proposed), shoal, fixed-ratio, zhao, novak, berlinger"; }

std::vector<Method> all_methods() {
  return {Method::Paper, Method::Shoal, Method::FixedRatio, Method::Zhao, Method::Novak, Method::Berlinger};
}

AgentParams default_params(Method method) { return method == Method::Paper ? paper_params() : AgentParams{}; }

std::string method_params_conflict(Method method, const AgentParams& params) {
  if (method != Method::Paper) return {};
  for (const auto& s : kRuleSwitches) {
    if (params.rules.*s.member) {
      return fmt::format("rules.{} is on, but the paper's method has none of shoal's rules (use --method shoal, "
                         "or start from deploy/params/paper.yaml)",
                         s.name);
    }
  }
  return {};
}

AgentParams load_method_params(Method method, const std::filesystem::path& file) {
  AgentParams p = file.empty() ? default_params(method) : load_params(file, default_params(method));
  validate(p, file.empty() ? "defaults" : file.string());
  if (const auto why = method_params_conflict(method, p); !why.empty()) {
    throw ParamsError(file.empty() ? std::string("defaults") : file.string(), "--method " + std::string(to_string(method)), why);
  }
  return p;
}

std::unique_ptr<Controller> make_controller(Method method, const AgentParams& params) {
  switch (method) {
    case Method::Paper:
    case Method::Shoal: return std::make_unique<BinnController>(params, RatioRule::Neurodynamic);
    case Method::FixedRatio: return std::make_unique<BinnController>(params, RatioRule::Fixed);
    case Method::Zhao: return std::make_unique<BinnController>(params, RatioRule::DistanceOnly);
    case Method::Novak:
      return std::make_unique<NovakController>(params.novak, params.max_speed, params.forces.desired_distance);
    case Method::Berlinger:
      return std::make_unique<BerlingerController>(params.berlinger, params.max_speed,
                                                   params.forces.desired_distance, params.forces.safe_distance);
  }
  return nullptr;
}

}  // namespace shoal::agent
