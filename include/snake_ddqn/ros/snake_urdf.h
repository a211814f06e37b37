// The URDF of the snake (robot_description) and its frame and joint names, from the SnakeConfig. ROS-free.
#ifndef SNAKE_DDQN_ROS_SNAKE_URDF_H
#define SNAKE_DDQN_ROS_SNAKE_URDF_H

#include <string>

#include "snake_ddqn/sim/camera.h"
#include "snake_ddqn/sim/snake_config.h"

namespace snake_ddqn
{
/// Frame of link `link` (0 = head .. link_count - 1 = tail): the head is `base_frame` itself; link k > 0 is
/// "<prefix>link_<k>", where <prefix> is `base_frame` up to and including its last '/' (none for "base_link",
/// "mud/" for "mud/base_link"), so that each snake's namespace prefix names all of its frames.
std::string linkFrame(const std::string& base_frame, int link);
/// The range sensor's frame (snake/scan), "<prefix>scan_link" with linkFrame's prefix.
std::string scanFrame(const std::string& base_frame);
/// The camera's optical frame (snake/camera/*), "<prefix>camera_optical_frame" with linkFrame's prefix (REP 103:
/// z forward, x right, y down).
std::string cameraOpticalFrame(const std::string& base_frame);
/// Name of joint `joint` (0 = at the head): "joint_<joint + 1>", as in sensor_msgs/JointState and the URDF.
std::string jointName(int joint);

/// A URDF of the body of `snake`: box links (head frame at the head's centre, every other link's frame at its
/// joint with the link ahead of it), one revolute joint per pair, pitch (about y) and yaw (about z) as in
/// SnakeWorld, limits ±joint_limit [rad], effort motor_torque_limit [N m], velocity motor_max_velocity [rad/s].
/// The joint's positive direction is SnakeWorld::jointAngles()': the head-side link turns positively about the
/// tail-side link's axis, so the URDF axis (tail-side child relative to head-side parent) is -y or -z.
/// The camera's optical frame hangs off the head on a fixed joint at `camera`'s mount (opticalPose).
std::string snakeUrdf(const SnakeConfig& snake, const std::string& base_frame,
                      const CameraMountConfig& camera = CameraMountConfig());

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_SNAKE_URDF_H
