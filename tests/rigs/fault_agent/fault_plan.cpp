#include "fault_plan.hpp"

#include <array>
#include <limits>

#include "shoal/agent_app/convert.hpp"

namespace shoal::fault_agent {
namespace {

constexpr std::array<std::string_view, 12> kNames{
    "nan-heading", "inf-speed", "nan-alpha",  "oversized-speed", "negative-speed", "bad-mode",
    "future-step", "past-step", "foreign-id", "other-robot-id",  "huge-sample", "late"};

constexpr std::uint32_t kOutsideId = 999;  // no paper scenario has a robot 999
constexpr std::size_t kHugeBytes = 200 * 1024;

wire::Command full_speed(wire::Command c, double max_speed) {
  c.speed(max_speed);
  c.heading(0.0);
  return c;
}

}  // namespace

std::string_view to_string(Fault f) { return kNames.at(static_cast<std::size_t>(f)); }

std::optional<Fault> fault_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Fault>(i);
  }
  return std::nullopt;
}

std::string fault_names() {
  std::string out;
  for (auto n : kNames) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

std::optional<Fault> fault_at(std::int64_t step, const std::vector<Fault>& faults, std::int64_t every,
                              std::int64_t from_step) {
  if (faults.empty() || every <= 0 || step < from_step || (step - from_step) % every != 0) return std::nullopt;
  const auto turn = static_cast<std::size_t>((step - from_step) / every);
  return faults[turn % faults.size()];
}

std::vector<wire::Command> answers(const Command& honest, std::optional<Fault> fault, double max_speed,
                                   std::uint32_t other_robot) {
  const wire::Command good = agent_app::to_wire(honest);
  if (!fault) return {good};
  wire::Command bad = good;
  switch (*fault) {
    case Fault::NanHeading: bad.heading(std::numeric_limits<double>::quiet_NaN()); return {bad};
    case Fault::InfSpeed: bad.speed(std::numeric_limits<double>::infinity()); return {bad};
    case Fault::NanAlpha: bad.alpha_attraction(std::numeric_limits<double>::quiet_NaN()); return {bad};
    case Fault::OversizedSpeed: bad.speed(1e6); return {bad};
    case Fault::NegativeSpeed: bad.speed(-5.0); return {bad};
    case Fault::BadMode: bad.mode(static_cast<wire::Mode>(77)); return {bad};
    case Fault::FutureStep:
      bad = full_speed(bad, max_speed);
      bad.step(good.step() + 1);
      return {bad, good};
    case Fault::PastStep:
      bad = full_speed(bad, max_speed);
      bad.step(good.step() - 1);
      return {good, bad};
    case Fault::ForeignId:
      bad = full_speed(bad, max_speed);
      bad.robot_id(kOutsideId);
      return {bad, good};
    case Fault::OtherRobotId:
      bad = full_speed(bad, max_speed);
      bad.robot_id(other_robot);
      return {bad, good};
    case Fault::HugeSample: bad.method(std::string(kHugeBytes, 'x')); return {bad};
    case Fault::Late: bad.step(good.step() - 1); return {bad};
  }
  return {good};
}

wire::Command impostor_answer(std::uint32_t robot_id, std::int64_t step, double max_speed) {
  Command c;
  c.robot_id = robot_id;
  c.step = step;
  wire::Command w = agent_app::to_wire(c);
  return full_speed(w, max_speed);
}

}  // namespace shoal::fault_agent
