#include "debug_frame_check.hpp"

#include <gtest/gtest.h>

namespace shoal::observer_app {
namespace {

wire::DebugFrame frame(std::uint32_t robot, int width, int height) {
  wire::DebugFrame f;
  f.robot_id(robot);
  f.step(40);
  f.width(width);
  f.height(height);
  f.cell_size(1.0);
  f.activity(std::vector<double>(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.5));
  return f;
}

TEST(DebugFrameCheck, AWellFormedFrameOnItsOwnTopicIsAccepted) {
  EXPECT_FALSE(refuse_debug_frame(frame(3, 10, 8), 3).has_value());
}

TEST(DebugFrameCheck, AFrameNamingAnotherRobotIsRefused) {
  // agent 3 may write its own topic only, but could put robot 5's id inside.
  const auto why = refuse_debug_frame(frame(5, 10, 8), 3);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("robot 5"), std::string::npos) << *why;
}

TEST(DebugFrameCheck, AnActivityArrayThatDoesNotFitTheMapIsRefused) {
  wire::DebugFrame f = frame(3, 10, 8);
  f.activity().push_back(1.0);
  EXPECT_TRUE(refuse_debug_frame(f, 3).has_value());
  f.activity().clear();
  EXPECT_TRUE(refuse_debug_frame(f, 3).has_value());
}

TEST(DebugFrameCheck, AMapBeyondTheMaximumIsRefusedBeforeItsArrayIsLookedAt) {
  wire::DebugFrame f = frame(3, 1, 1);
  f.width(1 << 15);
  f.height(1 << 15);  // 2^30 cells: the array is not even that long
  const auto why = refuse_debug_frame(f, 3);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("more than"), std::string::npos) << *why;
  const int side = 1 << 10;  // exactly kMaxMapCells
  EXPECT_FALSE(refuse_debug_frame(frame(3, side, side), 3).has_value());
  EXPECT_TRUE(refuse_debug_frame(frame(3, side + 1, side), 3).has_value());
}

TEST(DebugFrameCheck, BadGeometryIsRefused) {
  wire::DebugFrame f = frame(3, 2, 2);
  f.width(-2);
  f.height(-2);
  EXPECT_TRUE(refuse_debug_frame(f, 3).has_value());
  f = frame(3, 2, 2);
  f.cell_size(0.0);
  EXPECT_TRUE(refuse_debug_frame(f, 3).has_value());
  f = frame(3, 2, 2);
  f.origin_x(std::nan(""));
  EXPECT_TRUE(refuse_debug_frame(f, 3).has_value());
  f = frame(3, 2, 2);
  f.step(-1);
  EXPECT_TRUE(refuse_debug_frame(f, 3).has_value());
}

}  // namespace
}  // namespace shoal::observer_app
