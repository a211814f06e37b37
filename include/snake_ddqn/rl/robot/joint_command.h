// The joint targets a robot's controllers get: the gait's command in the model's joints (SnakeWorld's angles
// and signs, joint 0 at the head) mapped onto the robot's names, signs and zeros, inside the joint and speed
// limits on every command.
#ifndef SNAKE_DDQN_RL_ROBOT_JOINT_COMMAND_H
#define SNAKE_DDQN_RL_ROBOT_JOINT_COMMAND_H

#include <string>
#include <vector>

namespace snake_ddqn
{
/// One model joint on the robot: robot angle = sign * model angle + offset.
struct JointMapping
{
  std::string name;     ///< the robot's joint name (sensor_msgs/JointState, the controllers)
  double sign = 1.0;    ///< +1 or -1 [1]
  double offset = 0.0;  ///< the robot's angle at the model's zero [rad]
};

/// Targets for one command period, in the robot's joints (JointMapping order = model order).
struct JointCommand
{
  std::vector<std::string> names;
  std::vector<double> positions;   ///< [rad]
  std::vector<double> velocities;  ///< [rad/s], feed-forward; all zero in a hold
  bool hold = false;               ///< frozen where the last command left the joints
  bool limited = false;            ///< a position or the speed limit cut this command
};

struct JointLimits
{
  double position = 1.2;  ///< |model angle| at most [rad] (SnakeBodyConfig::joint_limit)
  double speed = 10.0;    ///< |change of a target| at most this per second [rad/s] (RobotControllerConfig::limits)
};

/// Maps and limits every command; remembers the last one for holds and the speed limit.
class JointCommandShaper
{
public:
  /// Throws std::invalid_argument for an empty map, an empty or repeated name, a sign other than +-1, a
  /// non-finite offset, or limits that are not positive and finite (each named, with its value).
  JointCommandShaper(std::vector<JointMapping> joints, JointLimits limits);

  /// The targets of a command period of `period` [s] > 0 from the model's `positions` [rad] and `velocities`
  /// [rad/s] (joint 0 at the head): each position clamped to +-limits.position, then moved at most
  /// limits.speed * period from the last target (the first command: from `positions` itself), the velocity
  /// cut to limits.speed; then mapped. Throws std::invalid_argument for a wrong count or a non-finite value.
  JointCommand shape(const std::vector<double>& positions, const std::vector<double>& velocities, double period);
  /// The last targets again with zero velocity (a straight body, mapped, before any command).
  JointCommand hold() const;
  /// Model angles [rad] of robot angles in the map's order (the inverse map: what a robot's joint_states mean).
  std::vector<double> toModel(const std::vector<double>& robot_positions) const;
  const std::vector<JointMapping>& joints() const { return joints_; }
  const JointLimits& limits() const { return limits_; }
  void reset() { last_.clear(); }

private:
  JointCommand mapped(const std::vector<double>& model_positions, const std::vector<double>& model_velocities) const;
  std::vector<JointMapping> joints_;
  JointLimits limits_;
  std::vector<double> last_;  ///< the last targets in model angles [rad]; empty before the first
};

/// The identity map (sign 1, offset 0) onto joints named `names`, model order.
std::vector<JointMapping> identityJointMapping(const std::vector<std::string>& names);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_ROBOT_JOINT_COMMAND_H
