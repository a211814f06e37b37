#include "snake_ddqn/rl/training/agent_config.h"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "snake_ddqn/common/config_fields.h"

namespace snake_ddqn
{
namespace
{
constexpr int kMaxCount = 100000000;
constexpr long long kMaxSteps = 1000000000000LL;
const std::vector<std::string> kTargetNames = { "double_dqn", "dqn" };
const std::vector<std::string> kLossNames = { "mse", "huber" };
const std::vector<std::string> kSelectionNames = { "episode_reward", "validation" };
const std::vector<std::string> kDemonstratorNames = { "heuristic", "avoider" };

/// A constant of Table I that is part of the architecture: only the paper's choice is implemented.
template <class S, const char* kName>
NamedMember<S> fixed()
{
  return { [](const S&) { return std::string(kName); }, [](S&, const std::string&) {} };
}
constexpr char kRelu[] = "relu";
constexpr char kLinear[] = "linear";
constexpr char kAdam[] = "adam";

const FieldTable<NetworkConfig>& networkFields()
{
  using N = NetworkConfig;
  static const FieldTable<N> table = {
    field("conv_channels", &N::conv_channels, 1, 4096, "", "Conv2d kernels"),
    // The kernel must fit the 6-row input (rows 6, 121 bins).
    field("kernel_size", &N::kernel_size, 1, 6, "cells", "square kernel, at most the input's 6 rows"),
    field("stride", &N::stride, 1, 6, "cells", "square stride"),
    field("hidden_units", &N::hidden_units, 1, 65536, "", "fully connected layer"),
    field("hidden_activation", fixed<N, kRelu>(), { kRelu }, "Table I"),
    field("output_activation", fixed<N, kLinear>(), { kLinear }, "Table I"),
  };
  return table;
}

const FieldTable<AgentConfig>& agentFields()
{
  using A = AgentConfig;
  static const FieldTable<A> table = {
    field("optimizer", fixed<A, kAdam>(), { kAdam }, "Table I"),
    field("gamma", &A::gamma, 0.0, 1.0, "", "discount factor"),
    field("learning_rate", &A::learning_rate, 1e-12, 1.0, "", "Adam step size"),
    field("adam_beta1", &A::adam_beta1, 0.0, 0.999999, "", "Adam"),
    field("adam_beta2", &A::adam_beta2, 0.0, 0.999999999, "", "Adam"),
    field("adam_epsilon", &A::adam_epsilon, 1e-16, 1.0, "", "Adam"),
    field("epsilon_initial", &A::epsilon_initial, 0.0, 1.0, "", "epsilon_i"),
    field("epsilon_final", &A::epsilon_final, 0.0, 1.0, "", "epsilon_f, at most epsilon_initial"),
    field("epsilon_decay_steps", &A::epsilon_decay_steps, 1, kMaxSteps, "steps", "from epsilon_i to epsilon_f"),
    field("epsilon_update_every", &A::epsilon_update_every, 1, kMaxCount, "steps", "epsilon recomputed this often"),
    field("target_update_episodes", &A::target_update_episodes, 1, kMaxCount, "episodes", "target net sync"),
    field("min_replay_size", &A::min_replay_size, 1, kMaxCount, "transitions",
          "no gradient step before; in [batch_size, replay_capacity]"),
    field("replay_capacity", &A::replay_capacity, 1, kMaxCount, "transitions", "replay ring"),
    field("batch_size", &A::batch_size, 1, kMaxCount, "transitions", "uniform sample per gradient step"),
    field("gradient_steps_per_env_step", &A::gradient_steps_per_env_step, 1, 1000, "", "per environment step"),
    field("target",
          NamedMember<A>{ [](const A& a) { return std::string(targetTypeName(a.target)); },
                          [](A& a, const std::string& v) { a.target = v == "dqn" ? TargetType::DQN : TargetType::DOUBLE_DQN; } },
          kTargetNames, "bootstrap target: double_dqn (Eq. 7) or dqn (Eq. 6)"),
    field("loss",
          NamedMember<A>{ [](const A& a) { return std::string(lossTypeName(a.loss)); },
                          [](A& a, const std::string& v) { a.loss = v == "huber" ? LossType::HUBER : LossType::MSE; } },
          kLossNames, "TD loss"),
    field("huber_delta", &A::huber_delta, 1e-9, 1e9, "", "with loss huber"),
    field("grad_clip_norm", &A::grad_clip_norm, 0.0, 1e9, "", "max global L2 norm of the gradient; 0 = none"),
  };
  return table;
}

const FieldTable<TrainingConfig>& trainingFields()
{
  using T = TrainingConfig;
  static const FieldTable<T> table = {
    field("episodes", &T::episodes, 1, kMaxCount, "episodes", "stop after this many"),
    field("max_total_steps", &T::max_total_steps, 0, kMaxSteps, "steps", "also stop after this many; 0 = no limit"),
    field("max_episode_steps", &T::max_episode_steps, 1, kMaxCount, "steps", "an episode is truncated after"),
    field("seed", &T::seed, 0, std::numeric_limits<long long>::max(), "", "drives every random draw"),
    field("checkpoint_every", &T::checkpoint_every, 1, kMaxCount, "episodes", "latest.pt this often"),
    field("rolling_window", &T::rolling_window, 1, kMaxCount, "episodes", "of the rolling means"),
    field("output_dir", &T::output_dir, "run directory"),
    field("step_log", &T::step_log, "write steps.csv"),
    field("overlap_physics", &T::overlap_physics, "next action's physics during the gradient step"),
    field("threads", &T::threads, 1, 256, "threads", "torch intra-op"),
    field("interop_threads", &T::interop_threads, 1, 256, "threads", "torch inter-op"),
    field("model_selection",
          NamedMember<T>{ [](const T& t) { return std::string(modelSelectionName(t.model_selection)); },
                          [](T& t, const std::string& v) {
                            t.model_selection = v == "validation" ? ModelSelection::VALIDATION
                                                                  : ModelSelection::EPISODE_REWARD;
                          } },
          kSelectionNames, "what best.pt holds"),
    field("validation_every", &T::validation_every, 1, kMaxCount, "episodes", "a validation this often"),
    field("validation_episodes", &T::validation_episodes, 1, kMaxCount, "episodes", "greedy episodes per validation"),
    field("validation_seed", &T::validation_seed, 0, std::numeric_limits<long long>::max(), "",
          "seeds the validation episodes"),
    field("demonstration_episodes", &T::demonstration_episodes, 0, kMaxCount, "episodes",
          "the first ones acted by the demonstrator"),
    field("demonstrator",
          NamedMember<T>{ [](const T& t) { return t.demonstrator; },
                          [](T& t, const std::string& v) { t.demonstrator = v; } },
          kDemonstratorNames, "the baseline policy of the demonstration episodes"),
    field("init_weights", &T::init_weights, "checkpoint or policy file whose weights start the run; \"\" = drawn"),
  };
  return table;
}

[[noreturn]] void failKey(const std::string& context, const std::string& key, const std::string& value,
                          const std::string& expected)
{
  throw ConfigError(context + ": key '" + key + "': value '" + value + "' is invalid: expected " + expected);
}
}  // namespace

const char* targetTypeName(TargetType type)
{
  return type == TargetType::DQN ? "dqn" : "double_dqn";
}

const char* lossTypeName(LossType type)
{
  return type == LossType::HUBER ? "huber" : "mse";
}

const char* modelSelectionName(ModelSelection selection)
{
  return selection == ModelSelection::VALIDATION ? "validation" : "episode_reward";
}

void AgentConfig::validate() const
{
  checkFields("agent: network", networkFields(), network);
  checkFields("agent", agentFields(), *this);
  // The rules between fields.
  if (epsilon_final > epsilon_initial)
    failKey("agent", "epsilon_final", doubleToYamlText(epsilon_final),
            describeRange(0.0, epsilon_initial) + " (at most epsilon_initial)");
  if (min_replay_size < batch_size || min_replay_size > replay_capacity)
    failKey("agent", "min_replay_size", std::to_string(min_replay_size),
            "an integer in [batch_size = " + std::to_string(batch_size) + ", replay_capacity = " +
                std::to_string(replay_capacity) + "]");
}

void TrainingConfig::validate() const
{
  checkFields("training", trainingFields(), *this);
  if (output_dir.empty())
    failKey("training", "output_dir", output_dir, "a non-empty directory path");
  if (std::find(kDemonstratorNames.begin(), kDemonstratorNames.end(), demonstrator) == kDemonstratorNames.end())
    failKey("training", "demonstrator", demonstrator, "one of " + describeChoices(kDemonstratorNames));
  if (demonstration_episodes > 0 && overlap_physics)
    failKey("training", "demonstration_episodes", std::to_string(demonstration_episodes),
            "0 with overlap_physics true (its early step acts before the demonstrator could)");
}

namespace
{
/// Reads a section through its table, rejects unknown keys, then validates (the rules between fields).
template <class S>
S readSection(ConfigReader reader, const std::string& source, void (*read_nested)(ConfigReader&, S&),
              const FieldTable<S>& table)
{
  S s;
  if (read_nested)
    read_nested(reader, s);
  readFields(reader, table, s);
  reader.finish();
  validateFrom(source, s);
  return s;
}

void readNetwork(ConfigReader& reader, AgentConfig& a)
{
  readChildFields(reader, "network", networkFields(), a.network);
}

AgentConfig readAgent(ConfigReader reader, const std::string& source)
{
  return readSection<AgentConfig>(reader, source, readNetwork, agentFields());
}

TrainingConfig readTraining(ConfigReader reader, const std::string& source)
{
  return readSection<TrainingConfig>(reader, source, nullptr, trainingFields());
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
  out << YAML::BeginMap << YAML::Key << "agent" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "network" << YAML::Value << YAML::BeginMap;
  emitFields(out, networkFields(), a.network);
  out << YAML::EndMap;
  emitFields(out, agentFields(), a);
  out << YAML::EndMap;
  out << YAML::Key << "training" << YAML::Value << YAML::BeginMap;
  emitFields(out, trainingFields(), t);
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace snake_ddqn
