// The generated URDF and the frame names: one link per body link, one revolute joint per joint with the
// configured limits, pitch and yaw alternating, every frame carrying the base frame's prefix.
#include <gtest/gtest.h>

#include <string>

#include "snake_ddqn/ros/snake_urdf.h"

namespace snake_ddqn
{
namespace
{
int count(const std::string& text, const std::string& what)
{
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

TEST(SnakeUrdf, FrameNamesTakeTheBaseFramesPrefix)
{
  EXPECT_EQ(linkFrame("base_link", 0), "base_link");
  EXPECT_EQ(linkFrame("base_link", 3), "link_3");
  EXPECT_EQ(linkFrame("mud/base_link", 0), "mud/base_link");
  EXPECT_EQ(linkFrame("mud/base_link", 10), "mud/link_10");
  EXPECT_EQ(linkFrame("a/b/head", 2), "a/b/link_2");
  EXPECT_EQ(jointName(0), "joint_1");
  EXPECT_EQ(jointName(9), "joint_10");
}

TEST(SnakeUrdf, OneLinkPerBodyLinkAndOneLimitedJointPerJoint)
{
  SnakeConfig snake;
  snake.body.link_count = 5;
  snake.body.joint_limit = 0.75;
  snake.body.first_joint_is_pitch = true;
  const std::string urdf = snakeUrdf(snake, "w/base_link");
  EXPECT_EQ(count(urdf, "<link name="), 5);
  EXPECT_EQ(count(urdf, "type=\"revolute\""), 4);
  EXPECT_NE(urdf.find("<link name=\"w/base_link\">"), std::string::npos);
  EXPECT_NE(urdf.find("<link name=\"w/link_4\">"), std::string::npos);
  EXPECT_NE(urdf.find("<parent link=\"w/link_3\"/>\n    <child link=\"w/link_4\"/>"), std::string::npos);
  EXPECT_EQ(count(urdf, "lower=\"-0.75\" upper=\"0.75\""), 4);
  // joint_1 pitch, then yaw, pitch, yaw: two of each.
  EXPECT_EQ(count(urdf, "<axis xyz=\"0 -1 0\"/>"), 2);
  EXPECT_EQ(count(urdf, "<axis xyz=\"0 0 -1\"/>"), 2);
  const std::size_t joint_1 = urdf.find("<joint name=\"joint_1\"");
  ASSERT_NE(joint_1, std::string::npos);
  EXPECT_LT(urdf.find("0 -1 0", joint_1), urdf.find("0 0 -1", joint_1));
}

}  // namespace
}  // namespace snake_ddqn
