#pragma once
// The truth: poses, obstacles, threats and time. Each step it senses for
// every robot (only what lies within R_s), takes one command per robot
// (never trusting it), integrates eq. (1)-(2) and reports what happened.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <span>
#include <vector>

#include "shoal/contract/command.hpp"
#include "shoal/contract/sensor_view.hpp"
#include "shoal/contract/world_state.hpp"
#include "shoal/world/scenario.hpp"

namespace shoal::world {

enum class SensingIndex { Grid, BruteForce };

class World {
 public:
  explicit World(Scenario scenario, SensingIndex index = SensingIndex::Grid);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const Scenario& scenario() const;
  RunInfo run_info() const;
  std::int64_t step() const;
  double time() const;
  std::size_t robot_count() const;
  std::uint32_t robot_id(std::size_t index) const;
  /// Index of a robot id in scenario order, if it exists.
  std::optional<std::size_t> index_of(std::uint32_t id) const;

  /// What robot `index` senses at the current step.
  SensorView sense(std::size_t index) const;
  /// The same into `view`, reusing its storage: a loop that senses every
  /// robot every step allocates nothing once the lists have grown.
  void sense_into(std::size_t index, SensorView& view) const;

  /// Applies one command per robot (in scenario order; nullopt: stands still),
  /// integrates one step and returns the state of the step just completed.
  /// Commands are validated: non-finite values or a wrong step give zero speed
  /// and a CommandRejected event; speeds outside [0, V_max] are clamped.
  WorldState advance(std::span<const std::optional<Command>> commands);

  /// A lost robot stands still, stays a visible body, and is reported lost.
  void mark_lost(std::size_t index, std::string reason);
  void mark_rejoined(std::size_t index);
  bool is_lost(std::size_t index) const;

  /// Run over: t_max reached, or (once every threat has appeared) escaped
  /// for end_after_escape seconds.
  bool finished() const;
  /// Why the run is over ("escaped" or "t_max"); empty while running.
  std::string finish_reason() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shoal::world
