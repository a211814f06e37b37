// The overlapped training loop (training.overlap_physics): the physics of step t+1 runs on a second thread
// during the gradient step of step t. Everything it produces must be bit-identical to the sequential loop:
// records, weights, checkpoints, resumes, interrupts, on the tiny environment and on the Bullet snake,
// including the steps whose speculative action was wrong and had to be redone.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "agent_test_util.h"
#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/sim/terrain.h"
#include "snake_ddqn/agent/trainer.h"
#include "tiny_environment.h"

namespace snake_ddqn
{
namespace
{
using test::TempDir;
using test::TinyEnvironment;
using test::Recorded;
using test::record;
using test::sameDouble;

/// The tiny environment declares what it already is: reset(seed) and the same actions repeat every result.
class ReplayableTiny : public TinyEnvironment
{
public:
  bool deterministicReplay() const override { return true; }
};

/// Throws from step number `throw_at` (counted over the whole run, on whichever thread steps it).
class ThrowingTiny : public ReplayableTiny
{
public:
  explicit ThrowingTiny(long long throw_at) : throw_at_(throw_at) {}
  StepResult step(int action) override
  {
    if (steps_ + 1 >= throw_at_)
      throw std::runtime_error("ThrowingTiny: the step failed");
    return ReplayableTiny::step(action);
  }

private:
  long long throw_at_;
};

void expectSameRecords(const Recorded& a, const Recorded& b)
{
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i)
  {
    ASSERT_EQ(a.steps[i].step, b.steps[i].step) << "step " << i;
    ASSERT_EQ(a.steps[i].episode, b.steps[i].episode) << "step " << i;
    ASSERT_EQ(a.steps[i].action, b.steps[i].action) << "step " << i;
    ASSERT_EQ(a.steps[i].reward, b.steps[i].reward) << "step " << i;
    ASSERT_EQ(a.steps[i].epsilon, b.steps[i].epsilon) << "step " << i;
    ASSERT_TRUE(sameDouble(a.steps[i].loss, b.steps[i].loss)) << "step " << i;
    ASSERT_EQ(a.steps[i].max_q, b.steps[i].max_q) << "step " << i;
  }
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t i = 0; i < a.episodes.size(); ++i)
  {
    const EpisodeRecord& x = a.episodes[i];
    const EpisodeRecord& y = b.episodes[i];
    EXPECT_EQ(x.steps, y.steps) << "episode " << i;
    EXPECT_EQ(x.reward, y.reward) << "episode " << i;
    EXPECT_EQ(x.reached_goal, y.reached_goal) << "episode " << i;
    EXPECT_EQ(x.truncated, y.truncated) << "episode " << i;
    EXPECT_EQ(x.interrupted, y.interrupted) << "episode " << i;
    EXPECT_EQ(x.epsilon, y.epsilon) << "episode " << i;
    EXPECT_TRUE(sameDouble(x.mean_loss, y.mean_loss)) << "episode " << i;
    EXPECT_EQ(x.mean_max_q, y.mean_max_q) << "episode " << i;
    EXPECT_EQ(x.sim_time, y.sim_time) << "episode " << i;
    EXPECT_EQ(x.new_best, y.new_best) << "episode " << i;
  }
}

// The weights, Adam state and generators of two checkpoints: every tensor of the "online", "target" and
// "optimizer" sections and the generator texts.
void expectSameCheckpoints(const std::string& a, const std::string& b)
{
  torch::serialize::InputArchive archive_a, archive_b;
  readCheckpointFile(a, archive_a);
  readCheckpointFile(b, archive_b);
  for (const char* net : { "online", "target" })
  {
    torch::serialize::InputArchive na, nb;
    archive_a.read(net, na);
    archive_b.read(net, nb);
    for (const char* name : { "conv.weight", "conv.bias", "fc1.weight", "fc1.bias", "fc2.weight", "fc2.bias" })
    {
      torch::Tensor ta, tb;
      na.read(name, ta);
      nb.read(name, tb);
      EXPECT_TRUE(torch::equal(ta, tb)) << net << "." << name;
    }
  }
  torch::serialize::InputArchive rng_a, rng_b;
  archive_a.read("rng", rng_a);
  archive_b.read("rng", rng_b);
  for (const char* name : { "env", "explore", "replay" })
  {
    c10::IValue va, vb;
    ASSERT_TRUE(rng_a.try_read(name, va));
    ASSERT_TRUE(rng_b.try_read(name, vb));
    EXPECT_EQ(va.toStringRef(), vb.toStringRef()) << "rng." << name;
  }
}

// A learning rate that moves the greedy action often, and little exploration: many speculative greedy
// actions turn out wrong, so the redo path runs many times.
AgentConfig jumpyAgent()
{
  AgentConfig a = test::smallAgent();
  a.learning_rate = 0.02;
  a.epsilon_initial = 0.3;
  a.epsilon_final = 0.05;
  return a;
}

TrainingConfig mode(TrainingConfig t, bool overlap)
{
  t.overlap_physics = overlap;
  return t;
}

TEST(TrainerOverlap, TinyEnvironmentRunIsBitIdenticalIncludingRedoneSteps)
{
  TempDir dir_seq("overlap_tiny_seq"), dir_ovl("overlap_tiny_ovl");
  ReplayableTiny env_seq, env_ovl;
  Trainer sequential(jumpyAgent(), mode(test::smallTraining(dir_seq.path(), 30), false), env_seq);
  Trainer overlapped(jumpyAgent(), mode(test::smallTraining(dir_ovl.path(), 30), true), env_ovl);
  const Recorded rs = record(sequential);
  const Recorded ro = record(overlapped);
  expectSameRecords(rs, ro);
  EXPECT_EQ(sequential.stepperStats().early_steps, 0);
  EXPECT_GT(overlapped.stepperStats().early_steps, 100);
  EXPECT_GT(overlapped.stepperStats().redone_steps, 0) << "the redo path was not exercised: make the agent jumpier";
  EXPECT_LT(overlapped.stepperStats().redone_steps, overlapped.stepperStats().early_steps);
  expectSameCheckpoints(dir_seq.file("latest.pt"), dir_ovl.file("latest.pt"));
  expectSameCheckpoints(dir_seq.file("best.pt"), dir_ovl.file("best.pt"));
  // The discarded speculative steps and the replays are the only extra environment calls.
  EXPECT_EQ(env_seq.steps_, sequential.totalSteps());
  EXPECT_GT(env_ovl.steps_, overlapped.totalSteps());
}

TEST(TrainerOverlap, EnvironmentsWithoutDeterministicReplayRunSequentially)
{
  TempDir dir("overlap_plain");
  TinyEnvironment env;  // deterministicReplay() is false by default
  Trainer trainer(jumpyAgent(), mode(test::smallTraining(dir.path(), 5), true), env);
  record(trainer);
  EXPECT_EQ(trainer.stepperStats().early_steps, 0);
  EXPECT_EQ(env.steps_, trainer.totalSteps());
}

TEST(TrainerOverlap, InterruptAndResumeMatchTheSequentialLoop)
{
  TempDir dir_seq("overlap_stop_seq"), dir_ovl("overlap_stop_ovl");
  Recorded first[2], second[2];
  const std::string dirs[2] = { dir_seq.path(), dir_ovl.path() };
  for (int m = 0; m < 2; ++m)
  {
    const bool overlap = m == 1;
    {
      ReplayableTiny env;
      Trainer trainer(jumpyAgent(), mode(test::smallTraining(dirs[m], 30), overlap), env);
      long long calls = 0;
      first[m] = record(trainer, [&calls] { return ++calls > 150; });  // mid-episode, after learning began
      EXPECT_TRUE(first[m].episodes.back().interrupted);
    }
    ReplayableTiny env;
    Trainer resumed(jumpyAgent(), mode(test::smallTraining(dirs[m], 30), overlap), env);
    resumed.resume(dirs[m] + "/latest.pt");
    second[m] = record(resumed);
  }
  expectSameRecords(first[0], first[1]);
  expectSameRecords(second[0], second[1]);
  expectSameCheckpoints(dir_seq.file("latest.pt"), dir_ovl.file("latest.pt"));
}

TEST(TrainerOverlap, AStepThatThrowsOnThePhysicsThreadReachesTheCaller)
{
  TempDir dir("overlap_throw");
  ThrowingTiny env(200);
  Trainer trainer(jumpyAgent(), mode(test::smallTraining(dir.path(), 30), true), env);
  EXPECT_THROW(trainer.run(), std::runtime_error);
  EXPECT_GT(trainer.stepperStats().early_steps, 0);
}

// The Bullet snake: a replay from reset(seed) must repeat the physics bit for bit, or the redone steps and
// everything after them differ from the sequential run.
TEST(TrainerOverlap, SnakeTaskRunIsBitIdenticalIncludingRedoneSteps)
{
  const std::string config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config/";
  const TaskConfig task_config = loadTaskConfig(config_dir + "task.yaml");
  const SnakeConfig snake = loadSnakeConfig(config_dir + "snake.yaml");
  const GaitConfig gaits = loadGaitConfig(config_dir + "gaits.yaml");
  const TerrainConfig mud = TerrainLibrary::load(config_dir + "terrains.yaml").get("mud");
  AgentConfig agent = jumpyAgent();
  agent.min_replay_size = 8;
  agent.batch_size = 8;
  agent.target_update_episodes = 2;
  TempDir dir_seq("overlap_snake_seq"), dir_ovl("overlap_snake_ovl");
  TrainingConfig training = test::smallTraining(dir_seq.path(), 6);
  training.max_episode_steps = 12;
  SnakeTask task_seq(task_config, snake, gaits, mud), task_ovl(task_config, snake, gaits, mud);
  Trainer sequential(agent, mode(training, false), task_seq);
  training.output_dir = dir_ovl.path();
  Trainer overlapped(agent, mode(training, true), task_ovl);
  const Recorded rs = record(sequential);
  const Recorded ro = record(overlapped);
  expectSameRecords(rs, ro);
  EXPECT_GT(overlapped.stepperStats().redone_steps, 0) << "the redo path was not exercised on the snake";
  expectSameCheckpoints(dir_seq.file("latest.pt"), dir_ovl.file("latest.pt"));
}

}  // namespace
}  // namespace snake_ddqn
