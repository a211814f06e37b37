// The Bullet physics world of one snake robot on one terrain. Bullet types stay out of this header.
#ifndef SNAKE_DDQN_SIM_SNAKE_WORLD_H
#define SNAKE_DDQN_SIM_SNAKE_WORLD_H

#include <memory>
#include <string>
#include <vector>

#include "snake_ddqn/sim/camera.h"
#include "snake_ddqn/sim/camera_appearance.h"
#include "snake_ddqn/sim/obstacle.h"
#include "snake_ddqn/sim/snake_config.h"
#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
/// Pose of one link for display: position [m] and orientation quaternion (x, y, z, w).
struct LinkPose
{
  double x, y, z;
  double qx, qy, qz, qw;
};

/// Owns the Bullet world (ground plane + btMultiBody snake with position motors + obstacles); steps it with a
/// fixed dt. Locomotion only ever comes from motor torques and contact friction (ground and obstacles).
class SnakeWorld
{
public:
  SnakeWorld(const SnakeConfig& snake, const TerrainConfig& terrain);
  ~SnakeWorld();
  SnakeWorld(const SnakeWorld&) = delete;
  SnakeWorld& operator=(const SnakeWorld&) = delete;

  /// Puts the snake at rest, straight, with its head at (x, y) [m] heading `yaw` [rad]; time back to 0.
  void reset(double x, double y, double yaw);
  /// The ground of every reset() from now on (the running episode keeps its ground). Throws ConfigError for
  /// a terrain that validateTerrain refuses.
  void setTerrain(const TerrainConfig& terrain);
  /// The obstacles from now on (replacing the previous ones at once, at their poses of time() on their
  /// paths) and after every reset(); none by default. Moving ones follow their paths in simulated time; the
  /// snake cannot move them. Throws ConfigError for an obstacle that validateObstacle refuses.
  void setObstacles(const std::vector<Obstacle>& obstacles);
  const std::vector<Obstacle>& obstacles() const;
  /// Every obstacle's pose now, in obstacles() order.
  std::vector<ObstaclePose> obstaclePoses() const;
  /// Links in contact with an obstacle after the last step (penetrating or within 1 mm) [1].
  int obstacleContactLinks() const;
  /// The range sensor's reading now: per ray the distance from the head's nose to the first obstacle [m],
  /// +infinity when none is within sensor.range_max (REP 117). Rays see obstacles only (not the ground, not
  /// the snake). Throws ConfigError for a sensor that validateRangeSensor refuses.
  std::vector<double> rangeScan(const RangeSensorConfig& sensor) const;
  /// Puts the plant (the goal as a camera sees it) upright on the ground at (x, y) [m] from now on, through
  /// resets, until clearPlant(). It is drawn by renderCamera only: not a Bullet body, so nothing collides with
  /// it and rangeScan does not see it. Throws ConfigError for a plant that PlantConfig::validate refuses.
  void setPlant(const PlantConfig& plant, double x, double y);
  void clearPlant();
  /// The frame of `camera` (CameraConfig::validate first, else ConfigError) mounted on the head link now:
  /// the ground, every link (a camera inside the head does not see it), the obstacles at their poses now
  /// and the plant; `frame` is resized and overwritten, its stamp set to time().
  void renderCamera(const CameraConfig& camera, CameraFrame& frame) const;
  /// The same drawn as `appearance` says (CameraAppearance::validate first, else ConfigError): its ground,
  /// light, obstacle, sky and plant colours, and its distractors (visual only, label kLabelDistractor). The
  /// default appearance draws the frame of the overload above, bit for bit.
  void renderCamera(const CameraConfig& camera, const CameraAppearance& appearance, CameraFrame& frame) const;
  /// Sets the target angle [rad] of every joint's position motor (clamped to +-joint_limit), with zero
  /// target velocity. Throws std::invalid_argument for a wrong count or a non-finite value.
  void setJointTargets(const std::vector<double>& angles);
  /// Same with a feed-forward target velocity [rad/s] per joint (empty = all zero). Each servo (Bullet's
  /// btMultiBodyJointMotor) asks for the joint velocity kp * (angle - q) / time_step + qdot
  /// + kd * (velocity - qdot), with kp = motor_position_gain, kd = motor_velocity_gain, clamped to
  /// +-motor_max_velocity, using at most motor_torque_limit.
  void setJointTargets(const std::vector<double>& angles, const std::vector<double>& velocities);
  /// Advances by one physics step of PhysicsConfig::time_step. With PhysicsConfig::momentum_correction, the
  /// horizontal momentum, the vertical angular momentum and the COM displacement that Bullet's first-order
  /// integration added beyond the medium's drag are then removed as a rigid motion of the whole body (the
  /// constraint solve, which applies contacts, friction and the motors, conserves them already).
  void step();

  double headX() const;    ///< [m]
  double headY() const;    ///< [m]
  double headYaw() const;  ///< heading of the head link about the vertical axis [rad], in (-pi, pi]
  /// [rad], joint 0 next to the head. Positive = the head-side link rotated positively about the tail-side
  /// link's y axis (pitch joints: head side nose-down) or z axis (yaw joints: the body bends to the left,
  /// head side counter-clockwise seen from above).
  std::vector<double> jointAngles() const;
  /// Torque [N m] each joint's servo applied in the last step (its impulse / time_step), joint 0 next to the
  /// head; the sign of jointAngles(); |torque| <= motor_torque_limit.
  std::vector<double> jointTorques() const;
  std::vector<LinkPose> linkPoses() const;
  double time() const;  ///< simulated time since reset [s]
  /// True once any state went NaN/Inf or a link exceeded PhysicsConfig::max_link_speed.
  bool blownUp() const;

  const SnakeConfig& snakeConfig() const;
  const TerrainConfig& terrainConfig() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_SNAKE_WORLD_H
