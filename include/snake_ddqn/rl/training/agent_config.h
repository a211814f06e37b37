// Plain configuration of the Double-DQN agent (the paper's Table I) and of a training run (config/ddqn.yaml).
// Torch-free: the ROS nodes include this header.
#ifndef SNAKE_DDQN_RL_AGENT_CONFIG_H
#define SNAKE_DDQN_RL_AGENT_CONFIG_H

#include <cstdint>
#include <string>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
/// Which bootstrap target the TD update uses.
enum class TargetType : int
{
  DOUBLE_DQN = 0,  ///< Eq. 7: the online net picks argmax_a Q(s', a), the target net values it (the paper)
  DQN = 1          ///< Eq. 6: max_a of the target net (for comparison)
};
enum class LossType : int
{
  MSE = 0,   ///< mean squared TD error (the default; Keras "mse" as in the paper's set-up)
  HUBER = 1  ///< Huber loss with AgentConfig::huber_delta
};
/// Which checkpoint best.pt holds.
enum class ModelSelection : int
{
  EPISODE_REWARD = 0,  ///< the highest training episode reward so far (the paper's selection)
  VALIDATION = 1       ///< the highest mean reward of greedy validation episodes (TrainingConfig::validation_*)
};
const char* targetTypeName(TargetType type);  ///< "double_dqn" | "dqn"
const char* lossTypeName(LossType type);      ///< "mse" | "huber"
const char* modelSelectionName(ModelSelection selection);  ///< "episode_reward" | "validation"

/// The network of Fig. 6: input 1@rows x bins, Conv2d(1, conv_channels, kernel, stride) + ReLU, flatten,
/// Linear(hidden_units) + ReLU, Linear(actions) (linear output). Defaults give 32@3x60, 5760, 64, 3.
struct NetworkConfig
{
  int conv_channels = 32;  ///< Conv2d kernels
  int kernel_size = 2;     ///< square kernel [cells]
  int stride = 2;          ///< square stride [cells]
  int hidden_units = 64;   ///< fully connected layer
};

/// The `agent:` section: every hyper-parameter of Table I, with the paper's values as defaults.
struct AgentConfig
{
  NetworkConfig network;
  double gamma = 0.98;                   ///< discount factor, in [0, 1]
  double learning_rate = 0.00025;        ///< Adam step size
  double adam_beta1 = 0.9;               ///< Adam (Keras/torch default)
  double adam_beta2 = 0.999;             ///< Adam (Keras/torch default)
  double adam_epsilon = 1e-7;            ///< Adam epsilon (Keras default, the paper's framework)
  double epsilon_initial = 1.0;          ///< epsilon_i
  double epsilon_final = 0.1;            ///< epsilon_f
  long long epsilon_decay_steps = 20000; ///< environment steps from epsilon_i to epsilon_f (Fig. 7)
  int epsilon_update_every = 1;          ///< epsilon is recomputed every this many steps (Table I: 1)
  int target_update_episodes = 25;       ///< target net <- online net every this many episodes
  int min_replay_size = 500;             ///< no gradient step before the memory holds this many
  int replay_capacity = 30000;           ///< ring of transitions
  int batch_size = 64;                   ///< uniform sample per gradient step
  int gradient_steps_per_env_step = 1;   ///< gradient steps after each environment step
  TargetType target = TargetType::DOUBLE_DQN;
  LossType loss = LossType::MSE;
  double huber_delta = 1.0;              ///< with loss huber
  double grad_clip_norm = 0.0;           ///< max global L2 norm of the gradient; 0 = no clipping

  /// Throws ConfigError naming key, value and the expected range for the first invalid value
  /// (also the cross-field rules: batch_size <= min_replay_size <= replay_capacity, epsilon_final <=
  /// epsilon_initial).
  void validate() const;
};

/// The `training:` section: how long a run lasts, its seed, outputs and threads.
struct TrainingConfig
{
  int episodes = 662;                ///< stop after this many episodes (the paper stopped at 662)
  long long max_total_steps = 0;     ///< also stop after this many environment steps; 0 = no step limit
  int max_episode_steps = 100;       ///< Table I: an episode is truncated after this many steps
  std::uint64_t seed = 1;            ///< drives env resets, exploration, replay sampling, torch::manual_seed
  int checkpoint_every = 25;         ///< write latest.pt every this many episodes (and at the end)
  int rolling_window = 50;           ///< episodes in the rolling means reported per episode
  std::string output_dir = "results/train";  ///< run directory: best.pt, latest.pt, episodes.csv, steps.csv
  bool step_log = true;              ///< write steps.csv (one row per environment step)
  int threads = 1;                   ///< torch intra-op threads (1 = reproducible)
  int interop_threads = 1;           ///< torch inter-op threads
  /// Step the physics of the next action on a second thread during this step's gradient step (environments
  /// with Environment::deterministicReplay only). Results are bit-identical to false (see Trainer). Off by
  /// default: on the main job (three trainings sharing two cores) it was 3% slower (docs/performance.md).
  bool overlap_physics = false;
  /// What best.pt is. With VALIDATION, every validation_every episodes (and after the last) the online net
  /// runs validation_episodes greedy episodes on a validation environment of its own (the training task,
  /// episode i from episodeSeed(validation_seed, i): the same episodes every time, and with a terrain
  /// randomisation each on a terrain drawn from its seed); best.pt is written when their mean reward is the
  /// highest so far. Training itself (its records, weights and latest.pt) is the same with either selection.
  ModelSelection model_selection = ModelSelection::EPISODE_REWARD;
  int validation_every = 25;          ///< with model_selection VALIDATION [episodes]
  int validation_episodes = 20;       ///< greedy episodes per validation [episodes]
  std::uint64_t validation_seed = 7;  ///< the validation episodes' seeds (unlike the evaluation's 2021)
  /// The first demonstration_episodes episodes are acted by `demonstrator` (a baseline policy: heuristic or
  /// avoider) instead of epsilon-greedy, and learned from like the agent's own (Q-learning is off-policy);
  /// none of them makes best.pt. 0 (the paper): epsilon-greedy from the first episode. Not with
  /// overlap_physics (its early step acts before the demonstrator could). With camera sensing the demonstrator
  /// steers by the camera's goal, with search (SensedGoalPolicy): it shows what the observation can explain.
  int demonstration_episodes = 0;
  std::string demonstrator = "heuristic";
  /// A warm start: "" (the paper) draws the first weights; else a checkpoint or policy file (path absolute or
  /// relative to the working directory) whose online net becomes both nets (Trainer::openOutputDir). Only the
  /// weights: Adam, epsilon, the replay memory and the counters start as in a fresh run. Its network shape,
  /// observation and sensing must be this run's. Not read when the run is resumed (the checkpoint's weights).
  std::string init_weights;

  void validate() const;
};

/// Reads the `agent:` section of `root` (absent keys keep the paper's defaults; unknown keys are errors).
AgentConfig agentConfigFromYaml(const YAML::Node& root, const std::string& source);
/// Reads the `training:` section of `root`.
TrainingConfig trainingConfigFromYaml(const YAML::Node& root, const std::string& source);
/// Reads both sections of one file (config/ddqn.yaml); rejects unknown top-level keys.
void loadDdqnConfig(const std::string& path, AgentConfig& agent, TrainingConfig& training);
/// Both sections of `root`, rejecting unknown top-level keys; `source` names it in errors.
void ddqnConfigFromYaml(const YAML::Node& root, const std::string& source, AgentConfig& agent,
                        TrainingConfig& training);

/// YAML text of the two sections (`agent:` and `training:`) that ddqnConfigFromYaml reads back exactly;
/// stored in every checkpoint.
std::string ddqnConfigToYaml(const AgentConfig& agent, const TrainingConfig& training);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_AGENT_CONFIG_H
