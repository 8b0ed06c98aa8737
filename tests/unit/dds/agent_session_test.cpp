// The session of an agent process: every transition of the state diagram in
// shoal/dds/agent_session.hpp, the exit code of each end, and that the first
// end wins.

#include "shoal/dds/agent_session.hpp"

#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "shoal/dds/exit_codes.hpp"

namespace shoal::dds {
namespace {

using State = AgentSession::State;
using namespace std::chrono_literals;

TEST(AgentSession, GivenANewSessionThenItWaitsForTheWorldWithNoExitCode) {
  const AgentSession s;
  EXPECT_EQ(s.state(), State::WaitingForWorld);
  EXPECT_FALSE(s.world_seen());
  EXPECT_FALSE(s.exit_code().has_value());
}

TEST(AgentSession, GivenViewsThenOnlyTheFirstStartsAnswering) {
  AgentSession s;
  EXPECT_TRUE(s.view_arrived());
  EXPECT_EQ(s.state(), State::Answering);
  EXPECT_FALSE(s.view_arrived());
  EXPECT_EQ(s.state(), State::Answering);
  EXPECT_FALSE(s.exit_code().has_value());
}

TEST(AgentSession, GivenTheEndMarkerWhileAnsweringThenItEndsWithExitZero) {
  AgentSession s;
  s.view_arrived();
  s.end_marker_arrived();
  EXPECT_EQ(s.state(), State::Ended);
  EXPECT_EQ(s.exit_code(), kExitOk);
  EXPECT_EQ(s.wait_until_over(), kExitOk);
}

TEST(AgentSession, GivenTheWorldLeavesAfterItWasSeenThenTheWorldIsLostWithExitOne) {
  AgentSession s;
  s.world_matched();
  EXPECT_TRUE(s.world_seen());
  s.view_arrived();
  ASSERT_TRUE(s.world_left());
  EXPECT_TRUE(s.world_lost());
  EXPECT_EQ(s.state(), State::WorldLost);
  EXPECT_EQ(s.exit_code(), kExitFailure);
}

TEST(AgentSession, GivenTheFirstViewDisagreesWithTheParametersWhenRefusedThenItEndsWithExitTwo) {
  AgentSession s;
  s.world_matched();
  EXPECT_TRUE(s.view_arrived());
  s.refuse();
  EXPECT_EQ(s.state(), State::Refused);
  EXPECT_EQ(s.exit_code(), kExitUsage);
  EXPECT_EQ(s.wait_until_over(), kExitUsage);
  s.end_marker_arrived();  // the first terminal state wins
  EXPECT_EQ(s.state(), State::Refused);
  EXPECT_FALSE(s.world_left());
}

TEST(AgentSession, GivenAWriterLeavesBeforeTheWorldWasSeenThenNothingEnds) {
  const AgentSession s;
  EXPECT_FALSE(s.world_left());
  EXPECT_EQ(s.state(), State::WaitingForWorld);
}

TEST(AgentSession, GivenTheEndMarkerWaitedInTheReaderWhenTheWorldLeftThenTheRunEndedNormally) {
  AgentSession s;
  s.world_matched();
  s.view_arrived();
  ASSERT_TRUE(s.world_left());
  s.end_marker_arrived();  // taken from the reader after the world left
  EXPECT_FALSE(s.world_lost());
  EXPECT_EQ(s.state(), State::Ended);
  EXPECT_FALSE(s.world_left());
}

TEST(AgentSession, GivenAStopThenItIsInterruptedWithExit130AndLaterEventsChangeNothing) {
  AgentSession s;
  s.view_arrived();
  s.interrupt();
  EXPECT_EQ(s.state(), State::Interrupted);
  EXPECT_EQ(s.exit_code(), kExitInterrupted);
  s.end_marker_arrived();
  s.world_matched();
  EXPECT_FALSE(s.world_left());
  EXPECT_FALSE(s.world_lost());
  EXPECT_EQ(s.state(), State::Interrupted);
}

TEST(AgentSession, GivenTheRunEndedThenAStopDoesNotChangeItsExitCode) {
  AgentSession s;
  s.view_arrived();
  s.end_marker_arrived();
  s.interrupt();
  EXPECT_EQ(s.exit_code(), kExitOk);
}

TEST(AgentSession, GivenNoViewBeforeTheStartTimeoutThenItTimesOutWithExitOneAfterAnnouncing) {
  AgentSession s;
  int announced = 0;
  s.wait_for_first_view(50ms, 5ms, [&] { ++announced; });
  EXPECT_EQ(s.state(), State::StartTimedOut);
  EXPECT_EQ(s.exit_code(), kExitFailure);
  EXPECT_GE(announced, 1);
  EXPECT_FALSE(s.view_arrived());  // a late view does not revive it
  EXPECT_EQ(s.state(), State::StartTimedOut);
}

TEST(AgentSession, GivenAViewWhileAnnouncingThenWaitingStopsAndTheSessionAnswers) {
  AgentSession s;
  std::atomic<int> announced{0};
  s.wait_for_first_view(0s, 1ms, [&] {
    if (++announced == 3) s.view_arrived();  // as the receive thread would
  });
  EXPECT_EQ(s.state(), State::Answering);
  EXPECT_EQ(announced.load(), 3);
}

TEST(AgentSession, GivenAStopFromAnotherThreadThenWaitingEnds) {
  AgentSession s;
  std::thread stopper([&] {
    std::this_thread::sleep_for(20ms);
    s.interrupt();
  });
  s.wait_for_first_view(0s, 5ms, [] {});
  EXPECT_EQ(s.wait_until_over(), kExitInterrupted);
  stopper.join();
}

TEST(AgentSession, GivenAWorldGraceWhenTheWorldStaysAwayThenTheSessionIsLostOnceTheGraceIsOver) {
  AgentSession s;
  s.set_world_grace(50ms);
  s.world_matched();
  s.view_arrived();
  const auto t0 = std::chrono::steady_clock::now();
  s.world_absent();
  EXPECT_EQ(s.state(), State::Answering);  // not yet: the world may come back
  EXPECT_EQ(s.wait_until_over(), kExitFailure);
  EXPECT_EQ(s.state(), State::WorldLost);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 50ms);
}

TEST(AgentSession, GivenAWorldGraceWhenTheWorldComesBackWithinItThenTheSessionGoesOn) {
  AgentSession s;
  s.set_world_grace(10s);
  s.world_matched();
  s.view_arrived();
  s.world_absent();
  std::thread back([&] {
    std::this_thread::sleep_for(20ms);
    const auto away = s.world_matched();
    EXPECT_TRUE(away.has_value());
    std::this_thread::sleep_for(20ms);
    s.end_marker_arrived();
  });
  EXPECT_EQ(s.wait_until_over(), kExitOk);  // ended by the end marker, not by the grace
  back.join();
  EXPECT_FALSE(s.world_matched().has_value());  // it was not away any more
}

}  // namespace
}  // namespace shoal::dds
