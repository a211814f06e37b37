// snake_robot_sim: the Bullet snake behind only a robot's interfaces, the stand-in for the hardware that
// snake_controller drives. In: trajectory_msgs/JointTrajectory on joint_trajectory or std_msgs/Float64MultiArray
// on joint_group_command (the robot's joint names, signs and zeros: ~joint_names, ~joint_signs,
// ~joint_offsets). Out, after every physics step: /clock, sensor_msgs/JointState on joint_states, the head's
// pose as a motion-capture system gives it (geometry_msgs/PoseStamped on pose and the TF world_frame ->
// base_frame) and, when the task has obstacles, the range sensor's sensor_msgs/LaserScan on scan (in
// <prefix>scan_link, on TF). ~reset_episode (snake_ddqn/ResetEpisode, simulation only) places the snake, the
// goal and the obstacles of an evaluation episode. ~faults (LabFaultsConfig) puts a lab's faults between the
// snake and its controller: on the pose (topic and TF alike) and on the commands before the servos.
#ifndef SNAKE_DDQN_ROS_ROBOT_ROBOT_SIM_NODE_H
#define SNAKE_DDQN_ROS_ROBOT_ROBOT_SIM_NODE_H

#include <ros/ros.h>
#include <std_msgs/Float64MultiArray.h>
#include <tf2_ros/transform_broadcaster.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "snake_ddqn/ResetEpisode.h"
#include "snake_ddqn/rl/robot/joint_command.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/ros/node_params.h"
#include "snake_ddqn/ros/sim_clock.h"
#include "snake_ddqn/sim/lab_faults.h"

namespace snake_ddqn
{
class RobotSimNode
{
public:
  /// Builds the task and resets it with seed 0; advertises /clock (a ConfigError if /clock has another source).
  RobotSimNode(const ros::NodeHandle& nh, const RobotSimNodeParams& params);
  RobotSimNode(const RobotSimNode&) = delete;
  RobotSimNode& operator=(const RobotSimNode&) = delete;
  /// Steps the physics (per command, or in real time) until `should_stop` says so.
  void run(const std::function<bool()>& should_stop);

private:
  void onTrajectory(const trajectory_msgs::JointTrajectory::ConstPtr& msg);
  void onArray(const std_msgs::Float64MultiArray::ConstPtr& msg);
  /// A command in the robot's joints, answering the state stamped `answers` (zero: any); false (and a
  /// throttled warning) for one that does not fit them, false for one answering an earlier state in lockstep.
  bool setCommand(const std::vector<std::string>& names, const std::vector<double>& positions,
                  const std::vector<double>& velocities, const ros::Time& answers);
  bool onReset(snake_ddqn::ResetEpisode::Request& request, snake_ddqn::ResetEpisode::Response& response);
  /// One physics step with what the servos act on; then the pose that arrives after it.
  void step();
  /// The pose of this step through the faults (stored for publishState, which may repeat it).
  void measurePose();
  void publishState();

  ros::NodeHandle nh_;
  RobotSimNodeParams params_;
  std::unique_ptr<SnakeTask> task_;
  JointCommandShaper joints_;  ///< the robot's joint map (its inverse turns commands into model angles)
  std::mutex mutex_;
  std::condition_variable command_arrived_;
  LabFaults faults_;                ///< between the world and the controller (all off: pass-through)
  long long episode_step_ = 0;      ///< physics steps since the episode's reset
  std::optional<MeasuredPose> arrived_pose_;  ///< the pose that arrived at this step, if any
  long long commands_ = 0;          ///< commands received
  long long stepped_commands_ = 0;  ///< ... of which a lockstep step was taken
  SimClock clock_;
  std::string scan_frame_;
  ros::Time last_tf_stamp_;  ///< of the last TF sent
  std::vector<std::string> joint_names_;
  ros::Publisher joint_states_pub_, pose_pub_, scan_pub_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Subscriber command_sub_, array_sub_;
  ros::ServiceServer reset_srv_;
};

/// snake_robot_sim's main after ros::init (NoSigintHandler); the exit codes of common/exit_codes.h.
int runRobotSimNode();

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_ROBOT_ROBOT_SIM_NODE_H
