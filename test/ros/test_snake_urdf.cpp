// The generated URDF and the frame names: one link per body link, one revolute joint per joint with the
// configured limits, pitch and yaw alternating, every frame carrying the base frame's prefix.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "snake_ddqn/ros/snake_urdf.h"
#include "snake_ddqn/sim/snake_world.h"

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
  EXPECT_EQ(count(urdf, "<link name="), 6) << "5 body links and the camera's optical frame";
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

// The camera's optical frame (REP 103: z forward, x right, y down) on a fixed joint off the head at the mount:
// with the view pitched 20 deg down, the URDF's rpy turns the optical z to (cos 20, 0, -sin 20) in the head frame.
TEST(SnakeUrdf, TheCamerasOpticalFrameHangsOffTheHeadAtItsMount)
{
  SnakeConfig snake;
  CameraMountConfig mount;
  mount.x = 0.04;
  mount.z = 0.01;
  mount.pitch = 20.0;
  EXPECT_EQ(cameraOpticalFrame("mud/base_link"), "mud/camera_optical_frame");
  const std::string urdf = snakeUrdf(snake, "mud/base_link", mount);
  const std::regex joint("<joint name=\"camera_optical_joint\" type=\"fixed\">\\s*<parent link=\"mud/base_link\"/>"
                         "\\s*<child link=\"mud/camera_optical_frame\"/>\\s*<origin xyz=\"([^ ]+) ([^ ]+) ([^ ]+)\" "
                         "rpy=\"([^ ]+) ([^ ]+) ([^ ]+)\"/>");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(urdf, m, joint)) << urdf;
  EXPECT_NEAR(std::stod(m[1]), 0.04, 1e-12);
  EXPECT_NEAR(std::stod(m[2]), 0.0, 1e-12);
  EXPECT_NEAR(std::stod(m[3]), 0.01, 1e-12);
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(std::stod(m[6]), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(std::stod(m[5]), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(std::stod(m[4]), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const double c = std::cos(20.0 * M_PI / 180.0), s = std::sin(20.0 * M_PI / 180.0);
  EXPECT_TRUE((r * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(c, 0, -s), 1e-9)) << r;
  EXPECT_TRUE((r * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(0, -1, 0), 1e-9)) << r;
  EXPECT_TRUE((r * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d(-s, 0, -c), 1e-9)) << r;
}

/// A joint of the URDF as robot_state_publisher reads it: origin in the parent's frame, axis.
struct UrdfJoint
{
  Eigen::Vector3d origin;
  Eigen::Vector3d axis;
};

std::vector<UrdfJoint> parseJoints(const std::string& urdf)
{
  const std::regex joint_re("<joint name=\"joint_[0-9]+\" type=\"revolute\">[^]*?<origin xyz=\"([^ ]+) ([^ ]+) "
                            "([^\"]+)\"[^]*?<axis xyz=\"([^ ]+) ([^ ]+) ([^\"]+)\"");
  std::vector<UrdfJoint> joints;
  for (auto it = std::sregex_iterator(urdf.begin(), urdf.end(), joint_re); it != std::sregex_iterator(); ++it)
  {
    const std::smatch& m = *it;
    joints.push_back({ Eigen::Vector3d(std::stod(m[1]), std::stod(m[2]), std::stod(m[3])),
                       Eigen::Vector3d(std::stod(m[4]), std::stod(m[5]), std::stod(m[6])) });
  }
  return joints;
}

Eigen::Isometry3d poseOf(const LinkPose& p)
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p.x, p.y, p.z));
  t.rotate(Eigen::Quaterniond(p.qw, p.qx, p.qy, p.qz));
  return t;
}

// The URDF's chain, driven by jointAngles() from the head link's pose (what robot_state_publisher does with
// joint_states and our TF), puts every link where the simulation has it.
TEST(SnakeUrdf, ItsKinematicsFromJointAnglesMatchTheSimulatedLinks)
{
  SnakeConfig snake;
  SnakeWorld world(snake, TerrainConfig());
  world.reset(0.0, 0.0, 0.3);
  std::vector<double> targets;
  for (int j = 0; j < snake.jointCount(); ++j)
    targets.push_back(j % 3 == 0 ? 0.5 : (j % 3 == 1 ? -0.35 : 0.2));
  world.setJointTargets(targets);
  for (int k = 0; k < 240; ++k)
    world.step();
  const std::vector<double> q = world.jointAngles();
  const std::vector<LinkPose> links = world.linkPoses();
  ASSERT_EQ(static_cast<int>(links.size()), snake.body.link_count);
  ASSERT_GT(std::abs(q[0]), 0.2);  // the body is bent, so a wrong sign or axis shows

  const std::vector<UrdfJoint> joints = parseJoints(snakeUrdf(snake, "base_link"));
  ASSERT_EQ(static_cast<int>(joints.size()), snake.jointCount());
  Eigen::Isometry3d frame = poseOf(links[0]);  // the TF world -> base_link
  for (int j = 0; j < snake.jointCount(); ++j)
  {
    frame = frame * Eigen::Translation3d(joints[j].origin) * Eigen::AngleAxisd(q[j], joints[j].axis);
    // Every link but the head has its frame at its head-side joint, the box centre half a link behind.
    const Eigen::Isometry3d centre = frame * Eigen::Translation3d(-0.5 * snake.body.link_length, 0.0, 0.0);
    const Eigen::Isometry3d simulated = poseOf(links[j + 1]);
    EXPECT_LT((centre.translation() - simulated.translation()).norm(), 2e-3) << "link " << j + 1;
    const Eigen::AngleAxisd error(centre.rotation().transpose() * simulated.rotation());
    EXPECT_LT(std::abs(error.angle()), 0.02) << "link " << j + 1;
  }
}

}  // namespace
}  // namespace snake_ddqn
