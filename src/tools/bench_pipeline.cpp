// Issue 6 prototype: training with the physics of step t+1 overlapped with the gradient step of step t, on two
// threads, against the same loop run sequentially. It is the Trainer's per-step algorithm (trainer.h), without
// its logs and checkpoints, on DdqnAgent, ReplayMemory and SnakeTask:
//   sequential  a_t = act(s_t; w_t); s_{t+1} = physics(a_t); push; w_{t+1} = update(w_t); ...   (the Trainer)
//   overlap     a_{t+1} = act(s_{t+1}; w_t) is chosen *before* the update of step t; the physics of a_{t+1}
//               runs on a second thread while this thread takes that update. Every update sees exactly the
//               transitions it sees sequentially (the one of step t included), in the same replay draws; the
//               epsilon draws are the same; only the greedy action is taken with the weights one gradient
//               step older. The run measures how often that changes the greedy action
//               (argmax Q(s_{t+1}; w_t) != argmax Q(s_{t+1}; w_{t+1})).
// Target sync every target_update_episodes episodes, episodes of at most max_episode_steps, replay warm-up: as
// config/ddqn.yaml says.
//
//   bench_pipeline --config DIR --mode sequential|overlap [--episodes N] [--terrain NAME] [--seed S]
// Prints RESULT lines (see bench_common.h).
#include <cmath>
#include <cstdlib>
#include <future>
#include <iostream>
#include <limits>
#include <string>

#include "bench_common.h"
#include "snake_ddqn/agent_config.h"
#include "snake_ddqn/ddqn_agent.h"
#include "snake_ddqn/epsilon_schedule.h"
#include "snake_ddqn/random_utils.h"
#include "snake_ddqn/snake_task.h"
#include "snake_ddqn/terrain.h"
#include "snake_ddqn/torch_threads.h"

namespace
{
using namespace snake_ddqn;

struct Stats
{
  long long steps = 0, updates = 0, greedy_checks = 0, greedy_flips = 0;
  int goals = 0;
  double physics = 0.0, learn = 0.0, reward_sum_last50 = 0.0, steps_sum_last50 = 0.0;
  int last50 = 0;
};

Transition transitionOf(int state, int action, const StepResult& r, bool truncated)
{
  Transition t;
  t.state = static_cast<std::int16_t>(state);
  t.action = static_cast<std::int8_t>(action);
  t.reward = static_cast<float>(r.reward);
  t.next_state = static_cast<std::int16_t>(r.next_state);
  t.flags = static_cast<std::uint8_t>((r.terminated ? kTerminated : 0) | (truncated ? kTruncated : 0));
  return t;
}
}  // namespace

int main(int argc, char** argv)
{
  std::string dir, mode, terrain = "mud";
  int episodes = 50;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--config")
      dir = v;
    else if (a == "--mode")
      mode = v;
    else if (a == "--episodes")
      episodes = std::atoi(v.c_str());
    else if (a == "--terrain")
      terrain = v;
    else if (a == "--seed")
      seed = std::strtoull(v.c_str(), nullptr, 10);
    else
      mode = "?";
  }
  if ((argc % 2) != 1 || dir.empty() || (mode != "sequential" && mode != "overlap") || episodes < 1)
  {
    std::cerr << "usage: bench_pipeline --config DIR --mode sequential|overlap [--episodes N] [--terrain NAME]"
                 " [--seed S]\n";
    return 2;
  }
  AgentConfig agent_config;
  TrainingConfig training;
  loadDdqnConfig(dir + "/ddqn.yaml", agent_config, training);
  SnakeTask env(loadTaskConfig(dir + "/task.yaml"), loadSnakeConfig(dir + "/snake.yaml"),
                loadGaitConfig(dir + "/gaits.yaml"), TerrainLibrary::load(dir + "/terrains.yaml").get(terrain));

  configureTorchThreads(1, 1);
  std::mt19937_64 env_rng(streamSeed(seed, 1)), explore_rng(streamSeed(seed, 2)), replay_rng(streamSeed(seed, 3));
  torch::manual_seed(streamSeed(seed, 4));
  DdqnAgent agent(agent_config, env.actionCount());
  ReplayMemory memory(agent_config.replay_capacity);
  const EpsilonSchedule schedule(agent_config.epsilon_initial, agent_config.epsilon_final,
                                 agent_config.epsilon_decay_steps, agent_config.epsilon_update_every);
  const bool overlap = mode == "overlap";
  Stats st;
  double max_q = 0.0;

  auto timedStep = [&env, &st](int action) {
    const double t0 = bench::wallSeconds();
    const StepResult r = env.step(action);
    st.physics += bench::wallSeconds() - t0;  // written by one thread at a time (joined before read)
    return r;
  };
  auto learn = [&]() {
    if (memory.size() < agent_config.min_replay_size)
      return;
    const double t0 = bench::wallSeconds();
    for (int k = 0; k < agent_config.gradient_steps_per_env_step; ++k, ++st.updates)
      agent.trainStep(memory, replay_rng);
    st.learn += bench::wallSeconds() - t0;
  };

  const double wall0 = bench::wallSeconds();
  for (int episode = 1; episode <= episodes; ++episode)
  {
    int state = env.reset(env_rng());
    int steps = 0;
    double reward = 0.0;
    int action = agent.act(state, schedule.value(st.steps), explore_rng, &max_q);
    std::future<StepResult> pending;
    if (overlap)
      pending = std::async(std::launch::async, timedStep, action);
    for (;;)
    {
      const StepResult r = overlap ? pending.get() : timedStep(action);
      ++steps;
      ++st.steps;
      const bool truncated = !r.terminated && !r.failed && (r.truncated || steps >= training.max_episode_steps);
      if (!r.failed)
        memory.push(transitionOf(state, action, r, truncated));
      reward += r.reward;
      const bool done = r.terminated || r.failed || truncated;
      if (overlap)
      {
        int greedy_before = -1;
        if (!done)
        {
          // The next action with the weights before this step's update; its physics starts at once.
          greedy_before = agent.greedyAction(r.next_state);
          action = agent.act(r.next_state, schedule.value(st.steps), explore_rng, &max_q);
          pending = std::async(std::launch::async, timedStep, action);
        }
        learn();
        if (!done && memory.size() >= agent_config.min_replay_size)
        {
          ++st.greedy_checks;
          st.greedy_flips += agent.greedyAction(r.next_state) != greedy_before;
        }
      }
      else
      {
        learn();
        if (!done)
          action = agent.act(r.next_state, schedule.value(st.steps), explore_rng, &max_q);
      }
      if (done)
      {
        st.goals += r.terminated;
        break;
      }
      state = r.next_state;
    }
    if (episode % agent_config.target_update_episodes == 0)
      agent.syncTarget();
    if (episode > episodes - 50)
    {
      st.reward_sum_last50 += reward;
      st.steps_sum_last50 += steps;
      ++st.last50;
    }
  }
  const double wall = bench::wallSeconds() - wall0;
  const std::string p = mode + "_";
  bench::printResult(p + "wall_s", wall, "s");
  bench::printResult(p + "env_steps", static_cast<double>(st.steps), "steps");
  bench::printResult(p + "updates", static_cast<double>(st.updates), "updates");
  bench::printResult(p + "physics_s", st.physics, "s");
  bench::printResult(p + "learning_s", st.learn, "s");
  bench::printResult(p + "env_steps_per_s", st.steps / wall, "steps/s");
  bench::printResult(p + "goals", st.goals, "episodes");
  bench::printResult(p + "mean_reward_last50", st.last50 ? st.reward_sum_last50 / st.last50 : 0.0, "1");
  bench::printResult(p + "mean_steps_last50", st.last50 ? st.steps_sum_last50 / st.last50 : 0.0, "steps");
  if (overlap)
    bench::printResult(p + "greedy_flip_rate",
                       st.greedy_checks ? static_cast<double>(st.greedy_flips) / st.greedy_checks : 0.0, "1");
  return 0;
}
