// The world's mailbox: the lock-step barrier keeps exactly the answers to the
// expected step and wakes the loop when the last needed one arrives; one
// writer per robot id speaks for it, and a released robot can be claimed again.

#include "agent_inbox.hpp"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace shoal::world_app {
namespace {

using namespace std::chrono_literals;

Command answer(std::uint32_t id, std::int64_t step, double speed = 1.0) {
  Command c;
  c.robot_id = id;
  c.step = step;
  c.speed = speed;
  return c;
}

// Writers as DDS GUIDs would tell them apart.
WriterId writer(std::uint8_t n) {
  WriterId w{};
  w[0] = n;
  w[15] = 3;
  return w;
}

std::vector<std::uint32_t> ids(std::size_t n) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(static_cast<std::uint32_t>(i + 1));
  return out;
}

AgentInbox::Clock::time_point soon() { return AgentInbox::Clock::now() + 2s; }
AgentInbox::Clock::time_point now() { return AgentInbox::Clock::now(); }

TEST(AgentInbox, GivenEveryNeededAnswerWhenWaitingThenTheStepCloses) {
  AgentInbox inbox(ids(3));
  inbox.expect(4, {true, true, true});
  inbox.post_command(0, writer(1), answer(1, 4));
  inbox.post_command(2, writer(3), answer(3, 4));
  EXPECT_FALSE(inbox.wait_for_answers(now()));
  inbox.post_command(1, writer(2), answer(2, 4));
  EXPECT_TRUE(inbox.wait_for_answers(soon()));
  const auto answers = inbox.take_answers();
  ASSERT_EQ(answers.size(), 3u);
  for (const auto& a : answers) ASSERT_TRUE(a.has_value());
  EXPECT_EQ(answers[1]->robot_id, 2u);
}

TEST(AgentInbox, GivenAnAnswerFromAnotherThreadWhenWaitingThenTheWaitEndsEarly) {
  AgentInbox inbox(ids(1));
  inbox.expect(0, {true});
  std::thread agent([&] {
    std::this_thread::sleep_for(20ms);
    inbox.post_command(0, writer(1), answer(1, 0));
  });
  const auto begin = now();
  EXPECT_TRUE(inbox.wait_for_answers(begin + 5s));
  EXPECT_LT(now() - begin, 2s);
  agent.join();
}

TEST(AgentInbox, GivenALostRobotWhenOthersAnswerThenTheStepClosesWithoutIt) {
  AgentInbox inbox(ids(2));
  inbox.expect(7, {true, false});
  inbox.post_command(0, writer(1), answer(1, 7));
  EXPECT_TRUE(inbox.wait_for_answers(soon()));
  const auto answers = inbox.take_answers();
  EXPECT_TRUE(answers[0].has_value());
  EXPECT_FALSE(answers[1].has_value());
}

TEST(AgentInbox, GivenALostRobotThatAnswersWhenTakingThenItsAnswerIsThere) {
  AgentInbox inbox(ids(2));
  inbox.expect(7, {true, false});
  inbox.post_command(1, writer(2), answer(2, 7));
  inbox.post_command(0, writer(1), answer(1, 7));
  ASSERT_TRUE(inbox.wait_for_answers(soon()));
  EXPECT_TRUE(inbox.take_answers()[1].has_value());  // the loop may mark it rejoined
}

TEST(AgentInbox, GivenAnswersToOtherStepsWhenWaitingThenTheyDoNotCountAndLateOnesAreCounted) {
  AgentInbox inbox(ids(1));
  inbox.expect(5, {true});
  inbox.post_command(0, writer(1), answer(1, 4));  // late
  inbox.post_command(0, writer(1), answer(1, 6));  // from the future
  EXPECT_FALSE(inbox.wait_for_answers(now() + 10ms));
  EXPECT_EQ(inbox.late_commands(), 1);
  EXPECT_FALSE(inbox.take_answers()[0].has_value());
}

TEST(AgentInbox, GivenTwoAnswersToOneStepWhenTakingThenTheFirstIsKept) {
  AgentInbox inbox(ids(1));
  inbox.expect(2, {true});
  inbox.post_command(0, writer(1), answer(1, 2, 0.5));
  inbox.post_command(0, writer(1), answer(1, 2, 0.9));
  ASSERT_TRUE(inbox.wait_for_answers(soon()));
  EXPECT_DOUBLE_EQ(inbox.take_answers()[0]->speed, 0.5);
}

TEST(AgentInbox, GivenANewStepWhenExpectedThenThePreviousAnswersAreGone) {
  AgentInbox inbox(ids(1));
  inbox.expect(1, {true});
  inbox.post_command(0, writer(1), answer(1, 1));
  inbox.expect(2, {true});
  EXPECT_FALSE(inbox.wait_for_answers(now()));
  EXPECT_FALSE(inbox.take_answers()[0].has_value());
}

TEST(AgentInbox, GivenAnInterruptWhenWaitingThenEveryWaitReturnsAtOnce) {
  AgentInbox inbox(ids(1));
  inbox.expect(0, {true});
  std::thread stopper([&] {
    std::this_thread::sleep_for(20ms);
    inbox.interrupt();
  });
  const auto begin = now();
  EXPECT_FALSE(inbox.wait_for_answers(begin + 10s));
  EXPECT_LT(now() - begin, 5s);
  stopper.join();
  EXPECT_FALSE(inbox.wait_until_ready(now() + 10s));
  EXPECT_FALSE(inbox.sleep_until(now() + 10s));
  EXPECT_TRUE(inbox.interrupted());
}

TEST(AgentInbox, GivenHellosAndMatchesWhenAllArrivedThenTheStartBarrierOpens) {
  AgentInbox inbox(ids(2));
  inbox.post_hello(0, writer(1), Hello{"proposed", "aa"});
  inbox.post_sensor_matched(0, true);
  inbox.post_hello(1, writer(2), Hello{"proposed", "aa"});
  EXPECT_FALSE(inbox.wait_until_ready(now()));
  EXPECT_EQ(inbox.not_ready(), std::vector<std::size_t>{1});
  inbox.post_sensor_matched(1, true);
  EXPECT_TRUE(inbox.wait_until_ready(soon()));
  EXPECT_TRUE(inbox.not_ready().empty());
  EXPECT_EQ(inbox.hellos()[1]->method, "proposed");
}

TEST(AgentInbox, GivenCommandsWhenAskingForTheLatestThenTheNewestOfEachRobotComes) {
  AgentInbox inbox(ids(2));
  inbox.post_command(0, writer(1), answer(1, 3));
  inbox.post_command(0, writer(1), answer(1, 5));
  const auto latest = inbox.latest();
  EXPECT_EQ(latest[0]->step, 5);
  EXPECT_FALSE(latest[1].has_value());
}

TEST(AgentInbox, GivenNoInterruptWhenSleepingThenItSleepsUntilTheDeadline) {
  AgentInbox inbox(ids(1));
  const auto deadline = now() + 30ms;
  inbox.post_command(0, writer(1), answer(1, 0));  // a notification must not end the sleep
  EXPECT_TRUE(inbox.sleep_until(deadline));
  EXPECT_GE(now(), deadline);
}

TEST(AgentInbox, GivenAnOwnerWhenASecondWriterSpeaksForTheSameIdThenItIsRefusedOnceWithAReason) {
  AgentInbox inbox(ids(1));
  EXPECT_EQ(inbox.post_hello(0, writer(1), Hello{"proposed", "aa"}), Admission::Claimed);
  EXPECT_EQ(inbox.post_hello(0, writer(1), Hello{"proposed", "aa"}), Admission::Owner);
  inbox.expect(3, {true});
  EXPECT_EQ(inbox.post_command(0, writer(2), answer(1, 3, 1.4)), Admission::FirstRefusal);
  EXPECT_EQ(inbox.post_command(0, writer(2), answer(1, 3, 1.4)), Admission::Refused);
  EXPECT_EQ(inbox.post_hello(0, writer(2), Hello{"x", "y"}), Admission::Refused);
  EXPECT_FALSE(inbox.wait_for_answers(now()));
  EXPECT_EQ(inbox.post_command(0, writer(1), answer(1, 3, 0.2)), Admission::Owner);
  ASSERT_TRUE(inbox.wait_for_answers(soon()));
  EXPECT_DOUBLE_EQ(inbox.take_answers()[0]->speed, 0.2);
  EXPECT_EQ(inbox.hellos()[0]->method, "proposed");
  EXPECT_EQ(inbox.ignored().foreign_writer, 3);
  const auto notices = inbox.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0].kind, EventKind::CommandRejected);
  EXPECT_EQ(notices[0].robot_id, 1u);
  EXPECT_NE(notices[0].detail.find("one writer per robot id"), std::string::npos);
  EXPECT_NE(notices[0].detail.find(to_string(writer(1))), std::string::npos);
  EXPECT_TRUE(inbox.take_notices().empty());
}

TEST(AgentInbox, GivenTheOwnersWriterGoneWhenAnotherWriterSpeaksThenItOwnsTheRobot) {
  AgentInbox inbox(ids(1));
  inbox.post_hello(0, writer(1), Hello{});
  EXPECT_FALSE(inbox.post_writer_gone(0, writer(2)));  // not the owner
  EXPECT_TRUE(inbox.post_writer_gone(0, writer(1)));
  EXPECT_EQ(inbox.post_hello(0, writer(2), Hello{}), Admission::Claimed);
  EXPECT_EQ(inbox.post_command(0, writer(1), answer(1, 0)), Admission::FirstRefusal);
}

TEST(AgentInbox, GivenAReleasedRobotWhenANewWriterClaimsItThenARejoinIsPendingUntilItEnds) {
  AgentInbox inbox(ids(1));
  inbox.post_hello(0, writer(1), Hello{});
  EXPECT_FALSE(inbox.rejoin_pending(0));
  inbox.release(0);  // declared lost
  EXPECT_FALSE(inbox.rejoin_pending(0));
  EXPECT_EQ(inbox.post_hello(0, writer(2), Hello{}), Admission::Claimed);
  EXPECT_TRUE(inbox.rejoin_pending(0));
  inbox.end_rejoin(0, true);
  EXPECT_FALSE(inbox.rejoin_pending(0));
  EXPECT_EQ(inbox.post_command(0, writer(2), answer(1, 0)), Admission::Owner);
}

TEST(AgentInbox, GivenAClaimantThatNeverAnsweredWhenItSpeaksAgainThenItIsRefused) {
  AgentInbox inbox(ids(1));
  inbox.post_hello(0, writer(1), Hello{});
  inbox.release(0);
  inbox.post_hello(0, writer(2), Hello{});
  inbox.end_rejoin(0, false);
  EXPECT_EQ(inbox.post_hello(0, writer(2), Hello{}), Admission::FirstRefusal);
  EXPECT_EQ(inbox.post_hello(0, writer(3), Hello{}), Admission::Claimed);  // someone else may
}

TEST(AgentInbox, GivenAReleasedRobotWhenAskingForTheLatestThenTheOldOwnersCommandIsGone) {
  AgentInbox inbox(ids(1));
  inbox.post_command(0, writer(1), answer(1, 3));
  inbox.release(0);
  EXPECT_FALSE(inbox.latest()[0].has_value());
}

TEST(AgentInbox, GivenRealTimeWhenACommandAnswersAViewNotYetSentThenItIsIgnoredAndNoted) {
  AgentInbox inbox(ids(1));
  inbox.set_current_step(10);
  inbox.post_command(0, writer(1), answer(1, 9));
  inbox.post_command(0, writer(1), answer(1, 11));
  EXPECT_EQ(inbox.latest()[0]->step, 9);
  EXPECT_EQ(inbox.ignored().future_step, 1);
  const auto notices = inbox.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0].other, 11);
}

TEST(AgentInbox, GivenACommandNamingAnotherRobotWhenPostedThenItIsNotTheAnswer) {
  AgentInbox inbox(ids(2));
  inbox.expect(4, {true, false});
  inbox.post_command(0, writer(1), answer(999, 4, 1.4));  // outside the scenario
  inbox.post_command(0, writer(1), answer(2, 4, 1.4));    // another robot of the scenario
  EXPECT_FALSE(inbox.wait_for_answers(now()));
  inbox.post_command(0, writer(1), answer(1, 4, 0.3));
  ASSERT_TRUE(inbox.wait_for_answers(soon()));
  const auto answers = inbox.take_answers();
  EXPECT_DOUBLE_EQ(answers[0]->speed, 0.3);
  EXPECT_FALSE(answers[1].has_value());
  EXPECT_EQ(inbox.ignored().wrong_id, 2);
  EXPECT_EQ(inbox.take_notices().size(), 2u);
}

TEST(AgentInbox, GivenAFloodOfBadCommandsWhenTakingNoticesThenTheyAreCappedButAllCounted) {
  AgentInbox inbox(ids(1));
  inbox.expect(0, {true});
  for (int i = 0; i < 1000; ++i) inbox.post_command(0, writer(1), answer(1, 1 + i));
  EXPECT_EQ(inbox.ignored().future_step, 1000);
  const auto notices = inbox.take_notices();
  EXPECT_GT(notices.size(), 0u);
  EXPECT_LE(notices.size(), 64u);
}

TEST(AgentInbox, RevokedRobotRefusesEveryWriterForGood) {
  AgentInbox inbox(ids(2));
  inbox.expect(0, {true, true});
  EXPECT_EQ(inbox.post_command(0, writer(1), answer(1, 0)), Admission::Claimed);
  inbox.revoke(0);
  EXPECT_TRUE(inbox.revoked(0));
  EXPECT_FALSE(inbox.revoked(1));
  inbox.expect(1, {false, true});
  EXPECT_EQ(inbox.post_command(0, writer(1), answer(1, 1)), Admission::Refused) << "its owner";
  EXPECT_EQ(inbox.post_hello(0, writer(2), Hello{}), Admission::Refused) << "a new participant";
  inbox.release(0);  // declared lost too: still nobody may claim it
  EXPECT_EQ(inbox.post_command(0, writer(3), answer(1, 1)), Admission::Refused);
  EXPECT_FALSE(inbox.rejoin_pending(0));
  EXPECT_FALSE(inbox.take_answers()[0].has_value());
  EXPECT_EQ(inbox.ignored().revoked, 3);
  EXPECT_EQ(inbox.post_command(1, writer(4), answer(2, 1)), Admission::Claimed) << "the other robot is unaffected";
  const auto notices = inbox.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0].robot_id, 1u);
}

TEST(AgentInbox, WriterOfAnotherIdentityIsCountedAndNotedOnce) {
  AgentInbox inbox(ids(1));
  inbox.refuse_identity(0, writer(7));
  inbox.refuse_identity(0, writer(7));
  EXPECT_EQ(inbox.ignored().foreign_identity, 2);
  EXPECT_EQ(inbox.take_notices().size(), 1u);
}

}  // namespace
}  // namespace shoal::world_app
