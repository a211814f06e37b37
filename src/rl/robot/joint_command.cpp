// Joint targets for a robot: limits, then the robot's names, signs and zeros.
#include "snake_ddqn/rl/robot/joint_command.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace snake_ddqn
{
namespace
{
void checkFinite(const std::vector<double>& values, const char* what)
{
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k]))
      throw std::invalid_argument(std::string("JointCommandShaper: ") + what + " of joint " + std::to_string(k) +
                                  " is not finite");
}
}  // namespace

std::vector<JointMapping> identityJointMapping(const std::vector<std::string>& names)
{
  std::vector<JointMapping> joints;
  for (const std::string& name : names)
    joints.push_back(JointMapping{ name, 1.0, 0.0 });
  return joints;
}

JointCommandShaper::JointCommandShaper(std::vector<JointMapping> joints, JointLimits limits)
  : joints_(std::move(joints)), limits_(limits)
{
  if (joints_.empty())
    throw std::invalid_argument("JointCommandShaper: no joints in the joint map");
  std::set<std::string> seen;
  for (std::size_t k = 0; k < joints_.size(); ++k)
  {
    const JointMapping& joint = joints_[k];
    const std::string which = "joint map entry " + std::to_string(k) + " ('" + joint.name + "')";
    if (joint.name.empty())
      throw std::invalid_argument("JointCommandShaper: " + which + ": empty name");
    if (!seen.insert(joint.name).second)
      throw std::invalid_argument("JointCommandShaper: " + which + ": the name appears twice");
    if (joint.sign != 1.0 && joint.sign != -1.0)
      throw std::invalid_argument("JointCommandShaper: " + which + ": sign " + std::to_string(joint.sign) +
                                  ", expected 1 or -1");
    if (!std::isfinite(joint.offset))
      throw std::invalid_argument("JointCommandShaper: " + which + ": offset is not finite");
  }
  if (!(limits_.position > 0.0) || !std::isfinite(limits_.position))
    throw std::invalid_argument("JointCommandShaper: position limit " + std::to_string(limits_.position) +
                                " rad, expected > 0 and finite");
  if (!(limits_.speed > 0.0) || !std::isfinite(limits_.speed))
    throw std::invalid_argument("JointCommandShaper: speed limit " + std::to_string(limits_.speed) +
                                " rad/s, expected > 0 and finite");
}

JointCommand JointCommandShaper::shape(const std::vector<double>& positions, const std::vector<double>& velocities,
                                       double period)
{
  if (positions.size() != joints_.size() || velocities.size() != joints_.size())
    throw std::invalid_argument("JointCommandShaper: " + std::to_string(positions.size()) + " positions and " +
                                std::to_string(velocities.size()) + " velocities for " +
                                std::to_string(joints_.size()) + " joints");
  if (!(period > 0.0) || !std::isfinite(period))
    throw std::invalid_argument("JointCommandShaper: command period " + std::to_string(period) +
                                " s, expected > 0 and finite");
  checkFinite(positions, "the position");
  checkFinite(velocities, "the velocity");
  bool limited = false;
  std::vector<double> target(positions.size()), speed(velocities.size());
  const double max_step = limits_.speed * period;
  for (std::size_t k = 0; k < positions.size(); ++k)
  {
    double p = std::clamp(positions[k], -limits_.position, limits_.position);
    if (!last_.empty())
      p = std::clamp(p, last_[k] - max_step, last_[k] + max_step);
    const double v = std::clamp(velocities[k], -limits_.speed, limits_.speed);
    limited = limited || p != positions[k] || v != velocities[k];
    target[k] = p;
    speed[k] = v;
  }
  last_ = target;
  JointCommand command = mapped(target, speed);
  command.limited = limited;
  return command;
}

JointCommand JointCommandShaper::hold() const
{
  const std::vector<double> straight(joints_.size(), 0.0);
  JointCommand command = mapped(last_.empty() ? straight : last_, straight);
  command.hold = true;
  return command;
}

JointCommand JointCommandShaper::mapped(const std::vector<double>& model_positions,
                                        const std::vector<double>& model_velocities) const
{
  JointCommand command;
  for (std::size_t k = 0; k < joints_.size(); ++k)
  {
    command.names.push_back(joints_[k].name);
    command.positions.push_back(joints_[k].sign * model_positions[k] + joints_[k].offset);
    command.velocities.push_back(joints_[k].sign * model_velocities[k]);
  }
  return command;
}

std::vector<double> JointCommandShaper::toModel(const std::vector<double>& robot_positions) const
{
  if (robot_positions.size() != joints_.size())
    throw std::invalid_argument("JointCommandShaper: " + std::to_string(robot_positions.size()) +
                                " robot joint angles for " + std::to_string(joints_.size()) + " joints");
  std::vector<double> model(robot_positions.size());
  for (std::size_t k = 0; k < joints_.size(); ++k)
    model[k] = (robot_positions[k] - joints_[k].offset) * joints_[k].sign;
  return model;
}

}  // namespace snake_ddqn
