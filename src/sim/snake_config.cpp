#include "snake_ddqn/sim/snake_config.h"

#include <cmath>

#include "snake_ddqn/sim/gait_generator.h"

namespace snake_ddqn
{
SnakeConfig snakeConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  SnakeConfig config;
  ConfigReader top(root, source);

  ConfigReader physics = top.child("physics");
  PhysicsConfig& p = config.physics;
  p.time_step = physics.getDouble("time_step", p.time_step, 1e-4, 0.05);
  p.solver_iterations = physics.getInt("solver_iterations", p.solver_iterations, 1, 1000);
  p.gravity = physics.getDouble("gravity", p.gravity, 0.0, 100.0);
  p.max_link_speed = physics.getDouble("max_link_speed", p.max_link_speed, 0.1, 1000.0);
  physics.finish();

  ConfigReader body = top.child("body");
  SnakeBodyConfig& b = config.body;
  b.link_count = body.getInt("link_count", b.link_count, 2, 64);
  b.link_length = body.getDouble("link_length", b.link_length, 0.01, 2.0);
  b.link_width = body.getDouble("link_width", b.link_width, 0.005, 1.0);
  b.link_height = body.getDouble("link_height", b.link_height, 0.005, 1.0);
  b.link_mass = body.getDouble("link_mass", b.link_mass, 0.001, 100.0);
  b.joint_limit = body.getDouble("joint_limit", b.joint_limit, 0.01, M_PI);
  b.motor_torque_limit = body.getDouble("motor_torque_limit", b.motor_torque_limit, 1e-4, 1000.0);
  b.motor_position_gain = body.getDouble("motor_position_gain", b.motor_position_gain, 0.0, 1000.0);
  b.motor_velocity_gain = body.getDouble("motor_velocity_gain", b.motor_velocity_gain, 0.0, 1000.0);
  b.motor_max_velocity = body.getDouble("motor_max_velocity", b.motor_max_velocity, 0.01, 1000.0);
  b.first_joint_is_pitch = body.getBool("first_joint_is_pitch", b.first_joint_is_pitch);
  body.finish();

  top.finish();
  return config;
}

SnakeConfig loadSnakeConfig(const std::string& path)
{
  return snakeConfigFromYaml(loadYamlFile(path), path);
}

namespace
{
SerpenoidWave waveFromYaml(ConfigReader reader)
{
  SerpenoidWave wave;
  // A negative amplitude is the mirror image of the positive one (half a period out of phase); the
  // shipped right_serpentine is the exact mirror of left_serpentine that way.
  wave.amplitude = reader.getDouble("amplitude", wave.amplitude, -M_PI, M_PI);
  wave.offset = reader.getDouble("offset", wave.offset, -M_PI, M_PI);
  wave.phase_lag = reader.getDouble("phase_lag", wave.phase_lag, -2.0 * M_PI, 2.0 * M_PI);
  reader.finish();
  return wave;
}
}  // namespace

GaitConfig gaitConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  GaitConfig config;
  ConfigReader top(root, source);
  config.frequency = top.getDouble("frequency", config.frequency, 0.01, 20.0);
  config.action_duration = top.getDouble("action_duration", config.action_duration, 0.01, 60.0);
  config.transition_time = top.getDouble("transition_time", config.transition_time, 0.0, 60.0);
  if (config.transition_time > config.action_duration)
    top.fail("transition_time", std::to_string(config.transition_time),
             "at most action_duration (" + std::to_string(config.action_duration) + " s)");

  // The action space is fixed: the paper's three gaits, in action order.
  ConfigReader gaits = top.child("gaits");
  for (int action = 0; action < kGaitCount; ++action)
  {
    GaitDefinition gait;
    gait.name = gaitName(static_cast<Gait>(action));
    if (!gaits.has(gait.name))
      throw ConfigError(gaits.context() + ": missing gait '" + gait.name +
                        "': expected the three gaits rectilinear, left_serpentine, right_serpentine");
    ConfigReader definition = gaits.child(gait.name);
    gait.pitch = waveFromYaml(definition.child("pitch"));
    gait.yaw = waveFromYaml(definition.child("yaw"));
    definition.finish();
    config.gaits.push_back(gait);
  }
  gaits.finish();
  top.finish();
  return config;
}

GaitConfig loadGaitConfig(const std::string& path)
{
  return gaitConfigFromYaml(loadYamlFile(path), path);
}

}  // namespace snake_ddqn
