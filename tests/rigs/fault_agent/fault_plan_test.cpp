// The fault agent's plan: which step gets which fault, and what each fault
// sends, so the fault tests know what the world was given.

#include "fault_plan.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace shoal::fault_agent {
namespace {

Command honest(std::int64_t step) {
  Command c;
  c.robot_id = 5;
  c.step = step;
  c.heading = 0.3;
  c.speed = 0.7;
  c.alpha_attraction = 0.4;
  return c;
}

TEST(FaultPlan, GivenFaultsEveryThirdStepFromStepTwoWhenAskedPerStepThenTheyComeInTurn) {
  const std::vector<Fault> faults{Fault::NanHeading, Fault::InfSpeed};
  EXPECT_FALSE(fault_at(0, faults, 3, 2));
  EXPECT_FALSE(fault_at(1, faults, 3, 2));
  EXPECT_EQ(fault_at(2, faults, 3, 2), Fault::NanHeading);
  EXPECT_FALSE(fault_at(3, faults, 3, 2));
  EXPECT_EQ(fault_at(5, faults, 3, 2), Fault::InfSpeed);
  EXPECT_EQ(fault_at(8, faults, 3, 2), Fault::NanHeading);
  EXPECT_FALSE(fault_at(8, {}, 3, 2));
}

TEST(FaultPlan, GivenNoFaultWhenAnsweringThenOnlyTheHonestCommandGoes) {
  const auto out = answers(honest(7), std::nullopt, 1.4, 1);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].step(), 7);
  EXPECT_DOUBLE_EQ(out[0].speed(), 0.7);
  EXPECT_EQ(out[0].kind(), wire::COMMAND_STEP);
}

TEST(FaultPlan, GivenValueFaultsWhenAnsweringThenOneCorruptedCommandGoes) {
  EXPECT_TRUE(std::isnan(answers(honest(1), Fault::NanHeading, 1.4, 1).at(0).heading()));
  EXPECT_TRUE(std::isinf(answers(honest(1), Fault::InfSpeed, 1.4, 1).at(0).speed()));
  EXPECT_TRUE(std::isnan(answers(honest(1), Fault::NanAlpha, 1.4, 1).at(0).alpha_attraction()));
  EXPECT_GT(answers(honest(1), Fault::OversizedSpeed, 1.4, 1).at(0).speed(), 1.4);
  EXPECT_LT(answers(honest(1), Fault::NegativeSpeed, 1.4, 1).at(0).speed(), 0.0);
  EXPECT_GT(static_cast<int>(answers(honest(1), Fault::BadMode, 1.4, 1).at(0).mode()), 2);
  EXPECT_GE(answers(honest(1), Fault::HugeSample, 1.4, 1).at(0).method().size(), 100000u);
  for (Fault f : {Fault::NanHeading, Fault::InfSpeed, Fault::OversizedSpeed, Fault::BadMode, Fault::HugeSample}) {
    EXPECT_EQ(answers(honest(1), f, 1.4, 1).size(), 1u) << to_string(f);
  }
}

TEST(FaultPlan, GivenFaultsTheWorldMustIgnoreWhenAnsweringThenTheHonestCommandGoesToo) {
  const auto future = answers(honest(9), Fault::FutureStep, 1.4, 1);
  ASSERT_EQ(future.size(), 2u);
  EXPECT_EQ(future[0].step(), 10);  // first, so the world sees it before the honest answer
  EXPECT_DOUBLE_EQ(future[0].speed(), 1.4);
  EXPECT_EQ(future[1].step(), 9);
  const auto past = answers(honest(9), Fault::PastStep, 1.4, 1);
  ASSERT_EQ(past.size(), 2u);
  EXPECT_EQ(past[0].step(), 9);
  EXPECT_EQ(past[1].step(), 8);
  const auto late = answers(honest(9), Fault::Late, 1.4, 1);
  ASSERT_EQ(late.size(), 1u);  // only the late one: the world never sees a fresh answer
  EXPECT_EQ(late[0].step(), 8);
  EXPECT_DOUBLE_EQ(late[0].speed(), honest(9).speed);
  const auto foreign = answers(honest(9), Fault::ForeignId, 1.4, 1);
  ASSERT_EQ(foreign.size(), 2u);
  EXPECT_EQ(foreign[0].robot_id(), 999u);
  EXPECT_EQ(foreign[1].robot_id(), 5u);
  const auto other = answers(honest(9), Fault::OtherRobotId, 1.4, 3);
  EXPECT_EQ(other.at(0).robot_id(), 3u);
  EXPECT_EQ(other.at(1).robot_id(), 5u);
}

TEST(FaultPlan, GivenEveryFaultNameWhenParsedThenItComesBack) {
  for (int i = 0; i <= static_cast<int>(Fault::Late); ++i) {
    const auto f = static_cast<Fault>(i);
    EXPECT_EQ(fault_from_string(to_string(f)), f);
  }
  EXPECT_FALSE(fault_from_string("bogus"));
}

TEST(FaultPlan, GivenAnImpostorWhenAnsweringThenItDrivesAtFullSpeedForTheRightStep) {
  const auto c = impostor_answer(5, 12, 1.4);
  EXPECT_EQ(c.robot_id(), 5u);
  EXPECT_EQ(c.step(), 12);
  EXPECT_DOUBLE_EQ(c.speed(), 1.4);
}

}  // namespace
}  // namespace shoal::fault_agent
