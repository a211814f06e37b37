#include "snake_ddqn/sim/snake_config.h"

#include <cmath>

#include "snake_ddqn/common/config_fields.h"
#include "snake_ddqn/sim/gait_generator.h"

namespace snake_ddqn
{
namespace
{
const FieldTable<PhysicsConfig>& physicsFields()
{
  using P = PhysicsConfig;
  static const FieldTable<P> table = {
    field("time_step", &P::time_step, 1e-4, 0.05, "s", "fixed physics step"),
    field("solver_iterations", &P::solver_iterations, 1, 1000, "", "constraint solver iterations per step"),
    field("gravity", &P::gravity, 0.0, 100.0, "m/s^2", "magnitude of gravity"),
    field("max_link_speed", &P::max_link_speed, 0.1, 1000.0, "m/s", "faster means the simulation blew up"),
    field("momentum_correction", &P::momentum_correction, "remove the momentum the integration adds"),
  };
  return table;
}

const FieldTable<SnakeBodyConfig>& bodyFields()
{
  using B = SnakeBodyConfig;
  static const FieldTable<B> table = {
    field("link_count", &B::link_count, 2, 64, "", "links; joints = links - 1"),
    field("link_length", &B::link_length, 0.01, 2.0, "m", "along the body"),
    field("link_width", &B::link_width, 0.005, 1.0, "m", "sideways"),
    field("link_height", &B::link_height, 0.005, 1.0, "m", "vertical"),
    field("link_mass", &B::link_mass, 0.001, 100.0, "kg", "per link"),
    field("joint_limit", &B::joint_limit, 0.01, M_PI, "rad", "|angle| limit of every joint"),
    field("motor_torque_limit", &B::motor_torque_limit, 1e-4, 1000.0, "N m", "per joint motor"),
    field("motor_position_gain", &B::motor_position_gain, 0.0, 1000.0, "", "Bullet joint motor kp"),
    field("motor_velocity_gain", &B::motor_velocity_gain, 0.0, 1000.0, "", "Bullet joint motor kd"),
    field("motor_max_velocity", &B::motor_max_velocity, 0.01, 1000.0, "rad/s", "per joint motor"),
    field("first_joint_is_pitch", &B::first_joint_is_pitch, "joint 0 pitch, then alternating yaw, pitch, ..."),
  };
  return table;
}

const FieldTable<GaitConfig>& gaitFields()
{
  using G = GaitConfig;
  static const FieldTable<G> table = {
    field("frequency", &G::frequency, 0.01, 20.0, "Hz", "temporal frequency of every gait"),
    field("action_duration", &G::action_duration, 0.01, 60.0, "s", "one action runs a gait this long"),
    field("transition_time", &G::transition_time, 0.0, 60.0, "s", "blend from the previous gait; <= action_duration"),
  };
  return table;
}

const FieldTable<SerpenoidWave>& waveFields()
{
  using W = SerpenoidWave;
  // A negative amplitude is the mirror image of the positive one (half a period out of phase); the
  // shipped right_serpentine is the exact mirror of left_serpentine that way.
  static const FieldTable<W> table = {
    field("amplitude", &W::amplitude, -M_PI, M_PI, "rad", "negative = the mirrored wave"),
    field("offset", &W::offset, -M_PI, M_PI, "rad", "constant added to every joint of the group"),
    field("phase_lag", &W::phase_lag, -2.0 * M_PI, 2.0 * M_PI, "rad", "between successive joints of the group"),
  };
  return table;
}

/// A section of `top` read through `table`, unknown keys rejected.
template <class S>
void readChild(ConfigReader& top, const std::string& key, const FieldTable<S>& table, S& s)
{
  ConfigReader child = top.child(key);
  readFields(child, table, s);
  child.finish();
}
}  // namespace

SnakeConfig snakeConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  SnakeConfig config;
  ConfigReader top(root, source);
  readChild(top, "physics", physicsFields(), config.physics);
  readChild(top, "body", bodyFields(), config.body);
  top.finish();
  return config;
}

SnakeConfig loadSnakeConfig(const std::string& path)
{
  return snakeConfigFromYaml(loadYamlFile(path), path);
}

YAML::Node snakeConfigToYaml(const SnakeConfig& config)
{
  YAML::Node node(YAML::NodeType::Map);
  node["physics"] = fieldsToYaml(physicsFields(), config.physics);
  node["body"] = fieldsToYaml(bodyFields(), config.body);
  return node;
}

GaitConfig gaitConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  GaitConfig config;
  ConfigReader top(root, source);
  readFields(top, gaitFields(), config);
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
    readChild(definition, "pitch", waveFields(), gait.pitch);
    readChild(definition, "yaw", waveFields(), gait.yaw);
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

YAML::Node gaitConfigToYaml(const GaitConfig& config)
{
  YAML::Node node = fieldsToYaml(gaitFields(), config);
  YAML::Node gaits(YAML::NodeType::Map);
  for (const GaitDefinition& gait : config.gaits)
  {
    YAML::Node definition(YAML::NodeType::Map);
    definition["pitch"] = fieldsToYaml(waveFields(), gait.pitch);
    definition["yaw"] = fieldsToYaml(waveFields(), gait.yaw);
    gaits[gait.name] = definition;
  }
  node["gaits"] = gaits;
  return node;
}

}  // namespace snake_ddqn
