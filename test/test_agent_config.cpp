// AgentConfig / TrainingConfig from YAML: the shipped config/ddqn.yaml holds Table I, every value is
// validated with an error naming key, value and range.
#include <gtest/gtest.h>

#include <string>

#include "snake_ddqn/rl/training/agent_config.h"

namespace snake_ddqn
{
namespace
{
const std::string kDdqnYaml = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config/ddqn.yaml";

void parse(const std::string& text, AgentConfig& a, TrainingConfig& t)
{
  ddqnConfigFromYaml(parseYamlText(text, "test.yaml"), "test.yaml", a, t);
}

// The ConfigError message of parsing `text`, or "" when it parses.
std::string errorOf(const std::string& text)
{
  AgentConfig a;
  TrainingConfig t;
  try
  {
    parse(text, a, t);
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}

TEST(AgentConfig, ShippedFileHoldsTableOne)
{
  AgentConfig a;
  TrainingConfig t;
  loadDdqnConfig(kDdqnYaml, a, t);
  EXPECT_EQ(a.network.conv_channels, 32);
  EXPECT_EQ(a.network.kernel_size, 2);
  EXPECT_EQ(a.network.stride, 2);
  EXPECT_EQ(a.network.hidden_units, 64);
  EXPECT_DOUBLE_EQ(a.gamma, 0.98);
  EXPECT_DOUBLE_EQ(a.learning_rate, 0.00025);
  EXPECT_DOUBLE_EQ(a.epsilon_initial, 1.0);
  EXPECT_DOUBLE_EQ(a.epsilon_final, 0.1);
  EXPECT_EQ(a.epsilon_decay_steps, 20000);
  EXPECT_EQ(a.epsilon_update_every, 1);
  EXPECT_EQ(a.target_update_episodes, 25);
  EXPECT_EQ(a.min_replay_size, 500);
  EXPECT_EQ(a.replay_capacity, 30000);
  EXPECT_EQ(a.batch_size, 64);
  EXPECT_EQ(a.gradient_steps_per_env_step, 1);
  EXPECT_EQ(a.target, TargetType::DOUBLE_DQN);
  EXPECT_EQ(a.loss, LossType::MSE);
  EXPECT_DOUBLE_EQ(a.grad_clip_norm, 0.0);
  EXPECT_EQ(t.episodes, 662);
  EXPECT_EQ(t.max_episode_steps, 100);
  EXPECT_EQ(t.max_total_steps, 0);
  EXPECT_EQ(t.threads, 1);
  EXPECT_EQ(t.model_selection, ModelSelection::EPISODE_REWARD);  // the paper's best.pt
}

TEST(AgentConfig, DefaultsAreThePapers)
{
  // An empty file gives the struct defaults, which are the paper's values too.
  AgentConfig a;
  TrainingConfig t;
  parse("{}", a, t);
  AgentConfig file_a;
  TrainingConfig file_t;
  loadDdqnConfig(kDdqnYaml, file_a, file_t);
  EXPECT_EQ(ddqnConfigToYaml(a, t), ddqnConfigToYaml(file_a, file_t));
}

TEST(AgentConfig, RoundTripThroughYaml)
{
  AgentConfig a;
  TrainingConfig t;
  a.gamma = 0.5;
  a.target = TargetType::DQN;
  a.loss = LossType::HUBER;
  a.grad_clip_norm = 10.0;
  a.learning_rate = 1.0 / 3.0;
  t.seed = 123456789012345ULL;
  t.output_dir = "a dir/with: colon";
  t.step_log = false;
  t.model_selection = ModelSelection::VALIDATION;
  t.validation_every = 10;
  t.validation_episodes = 7;
  t.validation_seed = 99;
  AgentConfig a2;
  TrainingConfig t2;
  parse(ddqnConfigToYaml(a, t), a2, t2);
  EXPECT_EQ(ddqnConfigToYaml(a, t), ddqnConfigToYaml(a2, t2));
  EXPECT_EQ(a2.target, TargetType::DQN);
  EXPECT_EQ(a2.loss, LossType::HUBER);
  EXPECT_DOUBLE_EQ(a2.learning_rate, 1.0 / 3.0);
  EXPECT_EQ(t2.seed, 123456789012345ULL);
  EXPECT_EQ(t2.output_dir, "a dir/with: colon");
  EXPECT_FALSE(t2.step_log);
  EXPECT_EQ(t2.model_selection, ModelSelection::VALIDATION);
  EXPECT_EQ(t2.validation_every, 10);
  EXPECT_EQ(t2.validation_episodes, 7);
  EXPECT_EQ(t2.validation_seed, 99u);
}

TEST(AgentConfig, IntegersAcceptedForDoubles)
{
  AgentConfig a;
  TrainingConfig t;
  parse("agent: {gamma: 1, epsilon_final: 0}", a, t);
  EXPECT_DOUBLE_EQ(a.gamma, 1.0);
  EXPECT_DOUBLE_EQ(a.epsilon_final, 0.0);
}

TEST(AgentConfig, ErrorsNameKeyValueAndRange)
{
  std::string e = errorOf("agent: {gamma: 1.5}");
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'gamma'"), std::string::npos) << e;
  EXPECT_NE(e.find("'1.5'"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 1]"), std::string::npos) << e;

  e = errorOf("agent: {batch_size: 600}");  // batch 600 > min replay 500
  EXPECT_NE(e.find("'min_replay_size'"), std::string::npos) << e;
  EXPECT_NE(e.find("batch_size = 600"), std::string::npos) << e;

  e = errorOf("agent: {min_replay_size: 40000}");  // > capacity 30000
  EXPECT_NE(e.find("'min_replay_size'"), std::string::npos) << e;
  EXPECT_NE(e.find("'40000'"), std::string::npos) << e;
  EXPECT_NE(e.find("replay_capacity = 30000"), std::string::npos) << e;

  e = errorOf("agent: {epsilon_initial: 0.05}");  // final 0.1 above initial
  EXPECT_NE(e.find("'epsilon_final'"), std::string::npos) << e;

  for (const char* bad : { "agent: {batch_size: 0}", "agent: {replay_capacity: -1}", "agent: {learning_rate: 0}",
                           "agent: {target_update_episodes: 0}", "agent: {epsilon_decay_steps: 0}",
                           "training: {episodes: 0}", "training: {max_episode_steps: 0}",
                           "training: {checkpoint_every: 0}", "training: {threads: 0}", "training: {seed: -1}",
                           "agent: {network: {hidden_units: 0}}", "agent: {network: {kernel_size: 7}}",
                           "agent: {grad_clip_norm: -1}", "agent: {gamma: abc}", "training: {step_log: 2}",
                           "training: {validation_every: 0}", "training: {validation_episodes: 0}",
                           "training: {validation_seed: -1}" })
    EXPECT_NE(errorOf(bad), "") << bad;
}

TEST(AgentConfig, ChoicesAreChecked)
{
  std::string e = errorOf("agent: {target: double_dqm}");
  EXPECT_NE(e.find("'target'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'double_dqn'"), std::string::npos) << e;
  EXPECT_NE(errorOf("agent: {loss: l1}"), "");
  EXPECT_NE(errorOf("agent: {optimizer: sgd}"), "");
  e = errorOf("training: {model_selection: validate}");
  EXPECT_NE(e.find("'model_selection'"), std::string::npos) << e;
  EXPECT_NE(e.find("'validate'"), std::string::npos) << e;
  EXPECT_NE(e.find("one of episode_reward, validation"), std::string::npos) << e;
  EXPECT_NE(errorOf("agent: {network: {hidden_activation: tanh}}"), "");
  AgentConfig a;
  TrainingConfig t;
  parse("agent: {target: dqn, loss: huber, huber_delta: 2}", a, t);
  EXPECT_EQ(a.target, TargetType::DQN);
  EXPECT_EQ(a.loss, LossType::HUBER);
  EXPECT_DOUBLE_EQ(a.huber_delta, 2.0);
}

TEST(AgentConfig, UnknownKeysAreErrors)
{
  std::string e = errorOf("agent: {gama: 0.9}");
  EXPECT_NE(e.find("unknown key 'gama'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'gamma'"), std::string::npos) << e;
  EXPECT_NE(errorOf("trainig: {episodes: 3}"), "");
  EXPECT_NE(errorOf("training: {episode: 3}"), "");
  EXPECT_NE(errorOf("agent: {network: {channels: 3}}"), "");
}

TEST(AgentConfig, ValidateCatchesProgrammaticValues)
{
  AgentConfig a;
  a.gamma = -0.1;
  EXPECT_THROW(a.validate(), ConfigError);
  a = AgentConfig();
  a.batch_size = 1000;
  EXPECT_THROW(a.validate(), ConfigError);
  TrainingConfig t;
  t.output_dir = "";
  EXPECT_THROW(t.validate(), ConfigError);
  EXPECT_NO_THROW(AgentConfig().validate());
  EXPECT_NO_THROW(TrainingConfig().validate());
}

}  // namespace
}  // namespace snake_ddqn
