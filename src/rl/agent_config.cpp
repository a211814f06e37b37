#include "snake_ddqn/rl/agent_config.h"

#include <iomanip>
#include <limits>
#include <sstream>

namespace snake_ddqn
{
namespace
{
// Ranges shared by the YAML reader and validate(), so that both report the same expected range.
constexpr int kMaxCount = 100000000;
constexpr long long kMaxSteps = 1000000000000LL;

std::string number(double value)
{
  std::ostringstream out;
  out << std::setprecision(17) << value;
  return out.str();
}

[[noreturn]] void failKey(const std::string& context, const std::string& key, const std::string& value,
                          const std::string& expected)
{
  throw ConfigError(context + ": key '" + key + "': value '" + value + "' is invalid: expected " + expected);
}

void checkRange(const std::string& context, const std::string& key, double value, double lo, double hi)
{
  if (!(value >= lo && value <= hi))
    failKey(context, key, number(value), "a number in [" + number(lo) + ", " + number(hi) + "]");
}

void checkInt(const std::string& context, const std::string& key, long long value, long long lo, long long hi)
{
  if (value < lo || value > hi)
    failKey(context, key, std::to_string(value),
            "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

const std::vector<std::string> kTargetNames = { "double_dqn", "dqn" };
const std::vector<std::string> kLossNames = { "mse", "huber" };
}  // namespace

const char* targetTypeName(TargetType type)
{
  return type == TargetType::DQN ? "dqn" : "double_dqn";
}

const char* lossTypeName(LossType type)
{
  return type == LossType::HUBER ? "huber" : "mse";
}

void AgentConfig::validate() const
{
  const std::string c = "agent";
  checkInt(c + ": network", "conv_channels", network.conv_channels, 1, 4096);
  checkInt(c + ": network", "kernel_size", network.kernel_size, 1, 6);
  checkInt(c + ": network", "stride", network.stride, 1, 6);
  checkInt(c + ": network", "hidden_units", network.hidden_units, 1, 65536);
  checkRange(c, "gamma", gamma, 0.0, 1.0);
  checkRange(c, "learning_rate", learning_rate, 1e-12, 1.0);
  checkRange(c, "adam_beta1", adam_beta1, 0.0, 0.999999);
  checkRange(c, "adam_beta2", adam_beta2, 0.0, 0.999999999);
  checkRange(c, "adam_epsilon", adam_epsilon, 1e-16, 1.0);
  checkRange(c, "epsilon_initial", epsilon_initial, 0.0, 1.0);
  checkRange(c, "epsilon_final", epsilon_final, 0.0, epsilon_initial);
  checkInt(c, "epsilon_decay_steps", epsilon_decay_steps, 1, kMaxSteps);
  checkInt(c, "epsilon_update_every", epsilon_update_every, 1, kMaxCount);
  checkInt(c, "target_update_episodes", target_update_episodes, 1, kMaxCount);
  checkInt(c, "replay_capacity", replay_capacity, 1, kMaxCount);
  checkInt(c, "batch_size", batch_size, 1, kMaxCount);
  if (min_replay_size < batch_size || min_replay_size > replay_capacity)
    failKey(c, "min_replay_size", std::to_string(min_replay_size),
            "an integer in [batch_size = " + std::to_string(batch_size) + ", replay_capacity = " +
                std::to_string(replay_capacity) + "]");
  checkInt(c, "gradient_steps_per_env_step", gradient_steps_per_env_step, 1, 1000);
  checkRange(c, "huber_delta", huber_delta, 1e-9, 1e9);
  checkRange(c, "grad_clip_norm", grad_clip_norm, 0.0, 1e9);
  // The kernel must fit the 6-row input (rows 6, 121 bins).
  if (network.kernel_size > 6)
    failKey(c + ": network", "kernel_size", std::to_string(network.kernel_size), "at most 6 (the input rows)");
}

void TrainingConfig::validate() const
{
  const std::string c = "training";
  checkInt(c, "episodes", episodes, 1, kMaxCount);
  checkInt(c, "max_total_steps", max_total_steps, 0, kMaxSteps);
  checkInt(c, "max_episode_steps", max_episode_steps, 1, kMaxCount);
  checkInt(c, "checkpoint_every", checkpoint_every, 1, kMaxCount);
  checkInt(c, "rolling_window", rolling_window, 1, kMaxCount);
  if (output_dir.empty())
    failKey(c, "output_dir", output_dir, "a non-empty directory path");
  checkInt(c, "threads", threads, 1, 256);
  checkInt(c, "interop_threads", interop_threads, 1, 256);
  if (seed > static_cast<std::uint64_t>(std::numeric_limits<long long>::max()))
    failKey(c, "seed", std::to_string(seed), "an integer in [0, 9223372036854775807]");
}

namespace
{
AgentConfig readAgent(ConfigReader reader, const std::string& source)
{
  AgentConfig a;
  {
    ConfigReader n = reader.child("network");
    NetworkConfig& net = a.network;
    net.conv_channels = n.getInt("conv_channels", net.conv_channels, 1, 4096);
    net.kernel_size = n.getInt("kernel_size", net.kernel_size, 1, 6);
    net.stride = n.getInt("stride", net.stride, 1, 6);
    net.hidden_units = n.getInt("hidden_units", net.hidden_units, 1, 65536);
    // Table I: the activations are part of the architecture; only the paper's are implemented.
    n.getString("hidden_activation", "relu", { "relu" });
    n.getString("output_activation", "linear", { "linear" });
    n.finish();
  }
  reader.getString("optimizer", "adam", { "adam" });
  a.gamma = reader.getDouble("gamma", a.gamma, 0.0, 1.0);
  a.learning_rate = reader.getDouble("learning_rate", a.learning_rate, 1e-12, 1.0);
  a.adam_beta1 = reader.getDouble("adam_beta1", a.adam_beta1, 0.0, 0.999999);
  a.adam_beta2 = reader.getDouble("adam_beta2", a.adam_beta2, 0.0, 0.999999999);
  a.adam_epsilon = reader.getDouble("adam_epsilon", a.adam_epsilon, 1e-16, 1.0);
  a.epsilon_initial = reader.getDouble("epsilon_initial", a.epsilon_initial, 0.0, 1.0);
  a.epsilon_final = reader.getDouble("epsilon_final", a.epsilon_final, 0.0, 1.0);
  a.epsilon_decay_steps = reader.getInt64("epsilon_decay_steps", a.epsilon_decay_steps, 1, kMaxSteps);
  a.epsilon_update_every = reader.getInt("epsilon_update_every", a.epsilon_update_every, 1, kMaxCount);
  a.target_update_episodes = reader.getInt("target_update_episodes", a.target_update_episodes, 1, kMaxCount);
  a.min_replay_size = reader.getInt("min_replay_size", a.min_replay_size, 1, kMaxCount);
  a.replay_capacity = reader.getInt("replay_capacity", a.replay_capacity, 1, kMaxCount);
  a.batch_size = reader.getInt("batch_size", a.batch_size, 1, kMaxCount);
  a.gradient_steps_per_env_step =
      reader.getInt("gradient_steps_per_env_step", a.gradient_steps_per_env_step, 1, 1000);
  const std::string target = reader.getString("target", targetTypeName(a.target), kTargetNames);
  a.target = target == "dqn" ? TargetType::DQN : TargetType::DOUBLE_DQN;
  const std::string loss = reader.getString("loss", lossTypeName(a.loss), kLossNames);
  a.loss = loss == "huber" ? LossType::HUBER : LossType::MSE;
  a.huber_delta = reader.getDouble("huber_delta", a.huber_delta, 1e-9, 1e9);
  a.grad_clip_norm = reader.getDouble("grad_clip_norm", a.grad_clip_norm, 0.0, 1e9);
  reader.finish();
  try
  {
    a.validate();
  }
  catch (const ConfigError& e)
  {
    throw ConfigError(source + ": " + e.what());
  }
  return a;
}

TrainingConfig readTraining(ConfigReader reader, const std::string& source)
{
  TrainingConfig t;
  t.episodes = reader.getInt("episodes", t.episodes, 1, kMaxCount);
  t.max_total_steps = reader.getInt64("max_total_steps", t.max_total_steps, 0, kMaxSteps);
  t.max_episode_steps = reader.getInt("max_episode_steps", t.max_episode_steps, 1, kMaxCount);
  t.seed = static_cast<std::uint64_t>(
      reader.getInt64("seed", static_cast<long long>(t.seed), 0, std::numeric_limits<long long>::max()));
  t.checkpoint_every = reader.getInt("checkpoint_every", t.checkpoint_every, 1, kMaxCount);
  t.rolling_window = reader.getInt("rolling_window", t.rolling_window, 1, kMaxCount);
  t.output_dir = reader.getString("output_dir", t.output_dir);
  t.step_log = reader.getBool("step_log", t.step_log);
  t.overlap_physics = reader.getBool("overlap_physics", t.overlap_physics);
  t.threads = reader.getInt("threads", t.threads, 1, 256);
  t.interop_threads = reader.getInt("interop_threads", t.interop_threads, 1, 256);
  reader.finish();
  try
  {
    t.validate();
  }
  catch (const ConfigError& e)
  {
    throw ConfigError(source + ": " + e.what());
  }
  return t;
}
}  // namespace

AgentConfig agentConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  ConfigReader top(root, source);
  return readAgent(top.child("agent"), source);
}

TrainingConfig trainingConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  ConfigReader top(root, source);
  return readTraining(top.child("training"), source);
}

void ddqnConfigFromYaml(const YAML::Node& root, const std::string& source, AgentConfig& agent,
                        TrainingConfig& training)
{
  ConfigReader top(root, source);
  AgentConfig a = readAgent(top.child("agent"), source);
  TrainingConfig t = readTraining(top.child("training"), source);
  top.finish();
  agent = a;
  training = t;
}

void loadDdqnConfig(const std::string& path, AgentConfig& agent, TrainingConfig& training)
{
  ddqnConfigFromYaml(loadYamlFile(path), path, agent, training);
}

std::string ddqnConfigToYaml(const AgentConfig& a, const TrainingConfig& t)
{
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "agent" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "network" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "conv_channels" << YAML::Value << a.network.conv_channels;
  out << YAML::Key << "kernel_size" << YAML::Value << a.network.kernel_size;
  out << YAML::Key << "stride" << YAML::Value << a.network.stride;
  out << YAML::Key << "hidden_units" << YAML::Value << a.network.hidden_units;
  out << YAML::Key << "hidden_activation" << YAML::Value << "relu";
  out << YAML::Key << "output_activation" << YAML::Value << "linear";
  out << YAML::EndMap;
  out << YAML::Key << "optimizer" << YAML::Value << "adam";
  out << YAML::Key << "gamma" << YAML::Value << a.gamma;
  out << YAML::Key << "learning_rate" << YAML::Value << a.learning_rate;
  out << YAML::Key << "adam_beta1" << YAML::Value << a.adam_beta1;
  out << YAML::Key << "adam_beta2" << YAML::Value << a.adam_beta2;
  out << YAML::Key << "adam_epsilon" << YAML::Value << a.adam_epsilon;
  out << YAML::Key << "epsilon_initial" << YAML::Value << a.epsilon_initial;
  out << YAML::Key << "epsilon_final" << YAML::Value << a.epsilon_final;
  out << YAML::Key << "epsilon_decay_steps" << YAML::Value << a.epsilon_decay_steps;
  out << YAML::Key << "epsilon_update_every" << YAML::Value << a.epsilon_update_every;
  out << YAML::Key << "target_update_episodes" << YAML::Value << a.target_update_episodes;
  out << YAML::Key << "min_replay_size" << YAML::Value << a.min_replay_size;
  out << YAML::Key << "replay_capacity" << YAML::Value << a.replay_capacity;
  out << YAML::Key << "batch_size" << YAML::Value << a.batch_size;
  out << YAML::Key << "gradient_steps_per_env_step" << YAML::Value << a.gradient_steps_per_env_step;
  out << YAML::Key << "target" << YAML::Value << targetTypeName(a.target);
  out << YAML::Key << "loss" << YAML::Value << lossTypeName(a.loss);
  out << YAML::Key << "huber_delta" << YAML::Value << a.huber_delta;
  out << YAML::Key << "grad_clip_norm" << YAML::Value << a.grad_clip_norm;
  out << YAML::EndMap;
  out << YAML::Key << "training" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "episodes" << YAML::Value << t.episodes;
  out << YAML::Key << "max_total_steps" << YAML::Value << t.max_total_steps;
  out << YAML::Key << "max_episode_steps" << YAML::Value << t.max_episode_steps;
  out << YAML::Key << "seed" << YAML::Value << static_cast<long long>(t.seed);
  out << YAML::Key << "checkpoint_every" << YAML::Value << t.checkpoint_every;
  out << YAML::Key << "rolling_window" << YAML::Value << t.rolling_window;
  out << YAML::Key << "output_dir" << YAML::Value << YAML::DoubleQuoted << t.output_dir;
  out << YAML::Key << "step_log" << YAML::Value << t.step_log;
  out << YAML::Key << "overlap_physics" << YAML::Value << t.overlap_physics;
  out << YAML::Key << "threads" << YAML::Value << t.threads;
  out << YAML::Key << "interop_threads" << YAML::Value << t.interop_threads;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace snake_ddqn
