#include "world_loop.hpp"

#include "silence_watch.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

namespace shoal::world_app {
namespace {

using Clock = std::chrono::steady_clock;
using Seconds = std::chrono::duration<double>;

Clock::duration to_clock(double seconds) {
  return std::chrono::duration_cast<Clock::duration>(Seconds(seconds));
}

/// The method and parameter digest all agents reported ("mixed" if they
/// differ); a warning for each agent whose R_s or V_max is not the
/// scenario's (the agent refuses to run at its first view).
void agree_on_agents(const world::World& world, const std::vector<std::optional<Hello>>& hellos, LoopResult& result) {
  const auto& sc = world.scenario();
  for (std::size_t i = 0; i < hellos.size(); ++i) {
    const Hello& h = *hellos[i];
    if (h.sensing_range != sc.sensing_range || h.max_speed != sc.max_speed) {
      spdlog::warn("agent {}: its parameters say sensing_range {} m, max_speed {} m/s; the scenario {} m, {} m/s: "
                   "it will refuse to run",
                   world.robot_id(i), h.sensing_range, h.max_speed, sc.sensing_range, sc.max_speed);
    }
    if (i == 0) {
      result.method = h.method;
      result.params_sha256 = h.params_sha256;
      continue;
    }
    if (h.method != result.method) result.method = "mixed";
    if (h.params_sha256 != result.params_sha256) result.params_sha256 = "mixed";
  }
  if (result.method == "mixed" || result.params_sha256 == "mixed") {
    spdlog::warn("the agents run different methods or parameters");
  }
}

bool start_barrier(world::World& world, AgentInbox& inbox, const LoopOptions& options, LoopResult& result) {
  const auto begin = Clock::now();
  const auto deadline = begin + to_clock(options.start_timeout_s);
  spdlog::info("waiting up to {:.1f} s for {} agents", options.start_timeout_s, world.robot_count());
  bool ready = false;
  while (!ready && !inbox.interrupted() && Clock::now() < deadline) {
    ready = inbox.wait_until_ready(std::min(deadline, Clock::now() + std::chrono::seconds(5)));
    if (!ready && !inbox.interrupted()) {
      spdlog::info("still waiting for {} agent(s)", inbox.not_ready().size());
    }
  }
  result.start_wait_s = Seconds(Clock::now() - begin).count();
  if (ready) {
    agree_on_agents(world, inbox.hellos(), result);
    spdlog::info("all {} agents ready after {:.2f} s (method {}, params {})", world.robot_count(),
                 result.start_wait_s, result.method, result.params_sha256);
    return true;
  }
  for (std::size_t i : inbox.not_ready()) result.missing_at_start.push_back(world.robot_id(i));
  if (inbox.interrupted()) {
    result.reason = "interrupted";
  } else {
    result.reason = "start_timeout";
    spdlog::error("start timeout after {:.1f} s: no agent answered for robot id(s) {}", options.start_timeout_s,
                  fmt::join(result.missing_at_start, ", "));
  }
  return false;
}

// Lock-step: how long to wait for an answer before sending the view again.
constexpr Clock::duration kFirstResend = std::chrono::milliseconds(20);
constexpr Clock::duration kMaxResend = std::chrono::milliseconds(500);

void note_lost(LoopResult& result, std::uint32_t id, std::int64_t step, double time_s) {
  result.losses.push_back(AgentLoss{id, step, time_s, std::nullopt, std::nullopt});
}

void note_rejoined(LoopResult& result, std::uint32_t id, std::int64_t step, double time_s) {
  for (auto it = result.losses.rbegin(); it != result.losses.rend(); ++it) {
    if (it->robot == id && !it->rejoined_step) {
      it->rejoined_step = step;
      it->rejoined_time_s = time_s;
      break;
    }
  }
  ++result.rejoins;
}

/// The robots whose last loss has no rejoin, in the order they were first lost.
std::vector<std::uint32_t> still_lost(const std::vector<AgentLoss>& losses) {
  std::vector<std::uint32_t> ids;
  for (const auto& l : losses) {
    if (std::find(ids.begin(), ids.end(), l.robot) == ids.end()) ids.push_back(l.robot);
  }
  std::erase_if(ids, [&](std::uint32_t id) {
    const auto last = std::find_if(losses.rbegin(), losses.rend(), [&](const AgentLoss& l) { return l.robot == id; });
    return last->rejoined_step.has_value();
  });
  return ids;
}

/// A revoked robot gets no more views: its agent learns nothing more of the world.
void publish_step_views(world::World& world, WorldBus& bus, const AgentInbox& inbox, SensorView& view) {
  for (std::size_t i = 0; i < world.robot_count(); ++i) {
    if (inbox.revoked(i)) continue;
    world.sense_into(i, view);
    bus.publish_view(i, view);
  }
}

/// Reads the CRL again if it changed; a newly revoked robot is lost for good.
void apply_revocations(world::World& world, AgentInbox& inbox, const LoopOptions& options, LoopResult& result) {
  if (!options.revocations) return;
  for (const Revocation& r : options.revocations->poll()) {
    const std::uint32_t id = world.robot_id(r.index);
    const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    spdlog::warn("step {}: agent {}: certificate {} ({}) revoked: its commands are refused from now on", world.step(),
                 id, r.serial, r.subject);
    inbox.revoke(r.index);
    if (!world.is_lost(r.index)) {
      world.mark_lost(r.index, fmt::format("certificate revoked (serial {}, {})", r.serial, r.subject));
      note_lost(result, id, world.step(), world.time());
    }
    result.revocations.push_back({id, r.subject, r.serial, world.step(), world.time(), now});
  }
}

/// The world's record of what it refused, with the state it publishes.
void publish_with_notices(WorldState state, WorldBus& bus, AgentInbox& inbox) {
  std::vector<WorldEvent> notices = inbox.take_notices();
  for (auto& e : notices) {
    spdlog::warn("step {}: agent {}: {}", state.step, e.robot_id, e.detail);
    state.events.push_back(std::move(e));
  }
  bus.publish_state(state);
}

void lockstep(world::World& world, WorldBus& bus, AgentInbox& inbox, const LoopOptions& options,
              LoopResult& result) {
  const std::size_t n = world.robot_count();
  std::vector<bool> needed(n);
  SensorView view;  // reused for every view of the run
  Clock::duration clean_step{};  // the last step that needed no resend
  while (!world.finished() && !inbox.interrupted()) {
    apply_revocations(world, inbox, options, result);
    const std::int64_t k = world.step();
    const auto step_begin = Clock::now();
    // A lost robot whose id a new writer claimed gets one step's wait to answer.
    for (std::size_t i = 0; i < n; ++i) needed[i] = !world.is_lost(i) || inbox.rejoin_pending(i);
    inbox.expect(k, needed);
    publish_step_views(world, bus, inbox, view);
    // Views and commands may be best-effort samples: when answers are late, the
    // same views again (a repeated view gets the same answer), every
    // resend_after until the step timeout. resend_after is twice the last step
    // that needed no resend (large swarms, whose steps are slow, resend less),
    // within [kFirstResend, kMaxResend]. It does not grow with the losses: under
    // steady loss a growing wait slowed every step (30 % loss: 1.9 steps/s with
    // doubling waits) and, measured from the previous step, outgrew the timeout.
    const auto deadline = step_begin + to_clock(options.step_timeout_s);
    const auto resend_after = std::clamp(2 * clean_step, kFirstResend, kMaxResend);
    const std::int64_t resent_before = result.resent_views;
    bool answered = false;
    while (!(answered = inbox.wait_for_answers(std::min(deadline, Clock::now() + resend_after))) &&
           !inbox.interrupted() && Clock::now() < deadline) {
      for (std::size_t i : inbox.unanswered()) {
        world.sense_into(i, view);
        bus.publish_view(i, view);
        ++result.resent_views;
      }
    }
    if (!answered && inbox.interrupted()) break;
    std::vector<std::optional<Command>> commands = inbox.take_answers();
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t id = world.robot_id(i);
      const bool lost = world.is_lost(i);
      if (needed[i] && !commands[i]) {
        if (lost) {
          spdlog::warn("step {}: a new writer for agent {} sent no command within {:.1f} s: still lost", k, id,
                       options.step_timeout_s);
          inbox.end_rejoin(i, false);
        } else {
          spdlog::warn("step {}: agent {} sent no command within {:.1f} s: declared lost", k, id,
                       options.step_timeout_s);
          world.mark_lost(i, fmt::format("no command for step {} within {} s", k, options.step_timeout_s));
          inbox.release(i);
          note_lost(result, id, k, world.time());
        }
        ++result.missing_commands;
      } else if (lost && commands[i]) {
        spdlog::info("step {}: agent {} answered again: rejoined", k, id);
        world.mark_rejoined(i);
        inbox.end_rejoin(i, true);
        note_rejoined(result, id, k, world.time());
      } else if (!commands[i]) {
        ++result.missing_commands;
      } else if (inbox.rejoin_pending(i)) {
        inbox.end_rejoin(i, true);  // a new writer took over a robot that was never declared lost
      }
    }
    publish_with_notices(world.advance(commands), bus, inbox);
    ++result.steps;
    if (result.resent_views == resent_before) clean_step = Clock::now() - step_begin;
  }
}

void realtime(world::World& world, WorldBus& bus, AgentInbox& inbox, const LoopOptions& options,
              LoopResult& result) {
  const std::size_t n = world.robot_count();
  const auto period = to_clock(world.scenario().dt / options.rate);
  const auto silence = to_clock(options.step_timeout_s);
  SilenceWatch watch(n);
  // The step each robot was last declared lost at: any answer to a later view is a rejoin,
  // fresh or a tick late, by the same rule that kept it live before (an agent that answers
  // every view one tick late is slow, not lost; it must not stay lost for good).
  std::vector<std::int64_t> lost_at(n, -1);
  SensorView view;  // reused for every view of the run
  auto tick = Clock::now();
  while (!world.finished() && !inbox.interrupted()) {
    apply_revocations(world, inbox, options, result);
    const std::int64_t k = world.step();
    inbox.set_current_step(k);
    publish_step_views(world, bus, inbox, view);
    watch.views_sent(k, Clock::now());
    tick += period;
    if (!inbox.sleep_until(tick)) break;
    const auto now = Clock::now();
    std::vector<std::optional<Command>> commands = inbox.latest();
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t id = world.robot_id(i);
      auto& c = commands[i];
      const bool fresh = c && c->step == k;
      if (c) watch.answered(i, c->step);
      if (c && world.is_lost(i) && c->step > lost_at[i]) {
        spdlog::info("step {}: agent {} answers again: rejoined{}", k, id, fresh ? "" : " (a tick late)");
        world.mark_rejoined(i);
        note_rejoined(result, id, k, world.time());
        inbox.end_rejoin(i, true);
      }
      if (fresh) {
        inbox.end_rejoin(i, true);
      } else if (c) {
        ++result.stale_commands;
        c->step = k;  // the latest command stands for this step
      } else {
        ++result.missing_commands;
      }
      if (!fresh && !world.is_lost(i) && watch.silent_for(i, now) > silence) {
        spdlog::warn("step {}: agent {} silent for {:.1f} s: declared lost", k, id, options.step_timeout_s);
        world.mark_lost(i, fmt::format("no fresh command for {} s", options.step_timeout_s));
        lost_at[i] = k;
        inbox.release(i);
        note_lost(result, id, k, world.time());
      }
      if (world.is_lost(i)) c.reset();  // a lost robot stands still
    }
    publish_with_notices(world.advance(commands), bus, inbox);
    ++result.steps;
    if (Clock::now() > tick + period) tick = Clock::now();  // overrun: do not try to catch up
  }
  if (result.stale_commands > 0 || result.missing_commands > 0) {
    spdlog::info("real time: {} stale and {} missing command(s) over {} steps", result.stale_commands,
                 result.missing_commands, result.steps);
  }
}

}  // namespace

LoopResult run_world(world::World& world, WorldBus& bus, AgentInbox& inbox, const LoopOptions& options) {
  LoopResult result;
  result.started = start_barrier(world, inbox, options, result);
  if (result.started) {
    RunInfo info = world.run_info();
    info.method = result.method;
    info.params_sha256 = result.params_sha256;
    bus.publish_run_info(info);
    const auto begin = Clock::now();
    result.stepping_began_epoch_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    if (options.realtime) {
      realtime(world, bus, inbox, options, result);
    } else {
      lockstep(world, bus, inbox, options, result);
    }
    result.run_wall_s = Seconds(Clock::now() - begin).count();
    result.reason = world.finished() ? world.finish_reason() : "interrupted";
  }
  result.lost_robots = still_lost(result.losses);
  result.time_s = world.time();
  result.ignored = inbox.ignored();
  result.late_commands = result.ignored.late;
  bus.publish_end_views(world.step(), result.reason);
  bus.publish_run_end(RunEnd{result.steps, result.time_s, result.reason}, result.stale_commands, result.lost_robots,
                      result.started);
  spdlog::info("run over: {} after {} steps ({:.2f} s simulated, {:.2f} s wall, {:.0f} steps/s)", result.reason,
               result.steps, result.time_s, result.run_wall_s,
               result.run_wall_s > 0 ? static_cast<double>(result.steps) / result.run_wall_s : 0.0);
  return result;
}

}  // namespace shoal::world_app
