// Plain configuration structs of the snake, its physics and its gaits (config/snake.yaml, config/gaits.yaml).
#ifndef SNAKE_DDQN_SIM_SNAKE_CONFIG_H
#define SNAKE_DDQN_SIM_SNAKE_CONFIG_H

#include <string>
#include <vector>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
/// Fixed physics settings of the world.
struct PhysicsConfig
{
  double time_step = 1.0 / 120.0;  ///< fixed physics step [s]
  int solver_iterations = 5;       ///< constraint solver iterations per step
  double gravity = 9.81;           ///< magnitude of gravity [m/s^2]
  double max_link_speed = 20.0;    ///< a link faster than this [m/s] means the simulation blew up
  /// After each step, remove the horizontal momentum, the vertical angular momentum and the COM displacement
  /// that Bullet's first-order integration adds when contacts change velocities within a step (SnakeWorld).
  bool momentum_correction = true;
};

/// The robot's body: 11 box links joined by 10 revolute joints, alternating pitch and yaw.
struct SnakeBodyConfig
{
  int link_count = 11;              ///< links (head, body, tail); joints = links - 1
  double link_length = 0.10;        ///< along the body [m]
  double link_width = 0.06;         ///< sideways [m]
  double link_height = 0.06;        ///< vertical [m]
  double link_mass = 0.2;           ///< [kg]
  double joint_limit = 1.2;         ///< |angle| limit of every joint [rad]
  double motor_torque_limit = 2.5;  ///< [N m]
  double motor_position_gain = 1.0; ///< Bullet joint motor position gain (kp): error share corrected per step [1]
  double motor_velocity_gain = 1.0; ///< Bullet joint motor velocity gain (kd) [1]
  double motor_max_velocity = 6.0;  ///< [rad/s]
  bool first_joint_is_pitch = true; ///< joint 0 (head side) pitch, then alternating yaw, pitch, ...

  /// Where the range sensor sits ahead of the head link's centre, on its axis [m]: the nose, its front face.
  double rangeSensorOffset() const { return link_length / 2; }
};

/// config/snake.yaml as a whole.
struct SnakeConfig
{
  PhysicsConfig physics;
  SnakeBodyConfig body;

  int jointCount() const { return body.link_count - 1; }
  double bodyLength() const { return body.link_count * body.link_length; }  ///< head to tail, straight [m]
};

/// One gait of the compound serpenoid family (Tesch et al. 2009): joint k of a group (pitch or yaw)
/// follows offset + amplitude * sin(omega * t + k * phase_lag).
struct SerpenoidWave
{
  double amplitude = 0.0;  ///< [rad]; negative = the mirrored wave (shifted by half a period)
  double offset = 0.0;     ///< [rad]
  double phase_lag = 0.0;  ///< spatial phase between successive joints of the group [rad]
};

struct GaitDefinition
{
  std::string name;
  SerpenoidWave pitch;  ///< the vertical wave (pitch joints)
  SerpenoidWave yaw;    ///< the horizontal wave (yaw joints)
};

/// config/gaits.yaml: the action space and how long one action runs.
struct GaitConfig
{
  double frequency = 1.0;          ///< temporal frequency of every gait [Hz]
  double action_duration = 1.0;    ///< one action executes a gait this long [s]
  double transition_time = 0.5;    ///< parameters blend from the previous gait over this time [s]
  std::vector<GaitDefinition> gaits;  ///< in action order: rectilinear, left_serpentine, right_serpentine
};

SnakeConfig snakeConfigFromYaml(const YAML::Node& root, const std::string& source);
SnakeConfig loadSnakeConfig(const std::string& path);
GaitConfig gaitConfigFromYaml(const YAML::Node& root, const std::string& source);
GaitConfig loadGaitConfig(const std::string& path);
/// The values in effect, in the layout of snake.yaml and gaits.yaml (read back by the functions above).
YAML::Node snakeConfigToYaml(const SnakeConfig& config);
YAML::Node gaitConfigToYaml(const GaitConfig& config);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_SNAKE_CONFIG_H
