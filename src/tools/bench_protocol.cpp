// Benchmark of whole runs, through the same Trainer, SnakeTask, GreedyPolicy and Evaluator as the
// nodes (no ROS):
//   protocol  the paper's protocol: training on `--train-terrain` (mud) for `--episodes` (662) episodes with
//             config/ddqn.yaml, then `--eval-episodes` (50) greedy episodes of best.pt on each of the five
//             terrains. Wall time split into physics (SnakeTask::step and reset), learning (from the end of
//             an environment step to the trainer's step callback: replay push, the gradient step, the step
//             log), acting (from the callback to the next environment step within an episode: the greedy
//             forward and epsilon draw) and the rest (episode ends: checkpoints, CSV flushes, target syncs).
//             --eval-threads 2 evaluates the terrains on two threads (each its own task; the greedy policy
//             is a table): the same episodes, the same outcomes. --overlap 1 (the default, as in
//             config/ddqn.yaml) trains with the physics of the next step on a second thread during the
//             gradient step; the split into learning and acting is then not measurable and only the physics
//             work (on either thread) is reported; --overlap 0 is the sequential loop with the full split.
//             Both print train_record_hash, a hash of every step record: equal hashes, identical runs.
//   soak      resident memory over a long training run: the real task with one physics step per action
//             (so the run is learning-bound), VmRSS sampled every 1000 environment steps up to `--steps`.
//
//   bench_protocol --config DIR --mode protocol [--episodes N] [--eval-episodes M] [--eval-threads T]
//                  [--overlap 0|1] [--train-terrain NAME] [--out DIR]
//   bench_protocol --config DIR --mode soak [--steps N] [--out DIR]
// Prints RESULT lines (see bench_common.h).
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench_common.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/training/agent_config.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/sim/terrain.h"
#include "snake_ddqn/agent/trainer.h"

namespace
{
using namespace snake_ddqn;

/// Forwards to a SnakeTask and accounts the time spent in it [s]; remembers when the last step ended.
class TimedTask : public Environment
{
public:
  explicit TimedTask(SnakeTask& task) : task_(task) {}
  Observation reset(std::uint64_t seed) override
  {
    const double t0 = bench::wallSeconds();
    Observation s = task_.reset(seed);
    reset_time += bench::wallSeconds() - t0;
    return s;
  }
  StepResult step(int action) override
  {
    const double t0 = bench::wallSeconds();
    if (last_callback_end > 0.0 && in_episode)
      act_time += t0 - last_callback_end;
    const StepResult r = task_.step(action);
    step_end = bench::wallSeconds();
    step_time += step_end - t0;
    ++steps;
    in_episode = true;
    return r;
  }
  Observation observe() const override { return task_.observe(); }
  std::shared_ptr<const ObservationEncoder> encoder() const override { return task_.encoder(); }
  int actionCount() const override { return task_.actionCount(); }
  bool deterministicReplay() const override { return task_.deterministicReplay(); }
  EnvironmentInfo info() const override { return task_.info(); }

  double step_time = 0.0, reset_time = 0.0, act_time = 0.0;
  double step_end = 0.0, last_callback_end = 0.0;
  long long steps = 0;
  bool in_episode = false;

private:
  SnakeTask& task_;
};

/// The run configuration of --config (every terrain; each mode picks its own).
using Configs = RunConfig;

/// Trains with `training` on `env`, accounting learning time through the step callback (sequential loop).
struct TrainTiming
{
  double wall = 0.0, learn = 0.0;
  long long steps = 0, speculative_steps = 0, redone_steps = 0;
  int episodes = 0;
  std::uint64_t record_hash = 1469598103934665603ull;  ///< FNV-1a over every step record's fields
};

void hashBytes(std::uint64_t& h, const void* data, std::size_t n)
{
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i)
    h = (h ^ p[i]) * 1099511628211ull;
}

TrainTiming train(const Configs& c, const TrainingConfig& training, TimedTask& env,
                  const std::function<void(const StepRecord&)>& extra = {})
{
  TrainTiming t;
  const double w0 = bench::wallSeconds();
  Trainer trainer(c.agent, training, env);
  // With overlapped physics the environment runs on the other thread meanwhile: no learning/acting split.
  const bool split = !training.overlap_physics || !env.deterministicReplay();
  trainer.setStepCallback([&](const StepRecord& rec) {
    const double now = bench::wallSeconds();
    if (split)
      t.learn += now - env.step_end;
    for (const double v : { rec.reward, rec.epsilon, rec.loss, rec.max_q })
      hashBytes(t.record_hash, &v, sizeof v);
    hashBytes(t.record_hash, &rec.action, sizeof rec.action);
    if (extra)
      extra(rec);
    if (split)
      env.last_callback_end = bench::wallSeconds();
  });
  trainer.setEpisodeCallback([&](const EpisodeRecord&) { env.in_episode = false; });
  trainer.run();
  t.wall = bench::wallSeconds() - w0;
  t.steps = trainer.totalSteps();
  t.episodes = trainer.episode();
  t.speculative_steps = trainer.stepperStats().early_steps;
  t.redone_steps = trainer.stepperStats().redone_steps;
  return t;
}

int runProtocol(const Configs& c, int episodes, int eval_episodes, int eval_threads, int overlap,
                const std::string& train_terrain, const std::string& out)
{
  TrainingConfig training = c.training;
  if (episodes > 0)
    training.episodes = episodes;
  if (overlap >= 0)
    training.overlap_physics = overlap == 1;
  training.output_dir = out + "/train";
  std::filesystem::remove_all(training.output_dir);

  SnakeTask task(c.task, c.snake, c.gaits, c.terrains.get(train_terrain));
  TimedTask env(task);
  const double cpu0 = bench::processCpuSeconds();
  const TrainTiming t = train(c, training, env);
  const double train_cpu = bench::processCpuSeconds() - cpu0;
  const double physics = env.step_time + env.reset_time;
  bench::printResult("train_wall_s", t.wall, "s");
  bench::printResult("train_cpu_s", train_cpu, "s");
  bench::printResult("train_episodes", t.episodes, "episodes");
  bench::printResult("train_env_steps", static_cast<double>(t.steps), "steps");
  bench::printResult("train_physics_s", physics, "s");
  bench::printResult("train_overlap", training.overlap_physics ? 1 : 0, "1");
  // 52 bits: exact in the double that RESULT lines carry.
  bench::printResult("train_record_hash", static_cast<double>(t.record_hash >> 12), "1");
  if (training.overlap_physics)
  {
    bench::printResult("train_speculative_steps", static_cast<double>(t.speculative_steps), "steps");
    bench::printResult("train_redone_steps", static_cast<double>(t.redone_steps), "steps");
  }
  else
  {
    bench::printResult("train_learning_s", t.learn, "s");
    bench::printResult("train_acting_s", env.act_time, "s");
    bench::printResult("train_rest_s", t.wall - physics - t.learn - env.act_time, "s");
  }

  // Evaluation of the paper's selection (best.pt) on every terrain, each with the same 50 episode seeds.
  const std::string best = training.output_dir + "/best.pt";
  const std::vector<std::string> names = c.terrains.names();
  std::vector<EvaluationSummary> summaries(names.size());
  std::vector<double> eval_physics(names.size(), 0.0);
  std::atomic<std::size_t> next{ 0 };
  auto worker = [&]() {
    for (std::size_t i = next++; i < names.size(); i = next++)
    {
      SnakeTask eval_task(c.task, c.snake, c.gaits, c.terrains.get(names[i]));
      TimedTask eval_env(eval_task);
      GreedyPolicy greedy = GreedyPolicy::load(best, eval_task.encoder());
      EvaluationConfig config;
      config.episodes = eval_episodes;
      config.max_episode_steps = training.max_episode_steps;
      Evaluator evaluator(eval_env, greedy, config);
      summaries[i] = summarize(evaluator.run());
      eval_physics[i] = eval_env.step_time + eval_env.reset_time;
    }
  };
  const double e0 = bench::wallSeconds();
  std::vector<std::thread> pool;
  for (int k = 1; k < eval_threads; ++k)
    pool.emplace_back(worker);
  worker();
  for (auto& th : pool)
    th.join();
  const double eval_wall = bench::wallSeconds() - e0;
  double eval_phys = 0.0, eval_steps = 0.0;
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    eval_phys += eval_physics[i];
    eval_steps += summaries[i].mean_steps * summaries[i].episodes;
    bench::printResult("eval_efficiency_" + names[i], summaries[i].efficiency, "1");
  }
  bench::printResult("eval_wall_s", eval_wall, "s");
  bench::printResult("eval_threads", eval_threads, "threads");
  bench::printResult("eval_env_steps", eval_steps, "steps");
  bench::printResult("eval_physics_thread_s", eval_phys, "s");
  bench::printResult("protocol_wall_s", t.wall + eval_wall, "s");
  bench::printResult("protocol_rss_mb", bench::procStatusKb("VmHWM") / 1024.0, "MB");
  return 0;
}

int runSoak(const Configs& c, long long steps, const std::string& out)
{
  TrainingConfig training = c.training;
  training.episodes = 1000000;
  training.max_total_steps = steps;
  training.output_dir = out + "/soak";
  std::filesystem::remove_all(training.output_dir);
  GaitConfig one_step = c.gaits;
  one_step.action_duration = c.snake.physics.time_step;  // one physics step per action
  SnakeTask task(c.task, c.snake, one_step, c.terrains.get("default"));
  TimedTask env(task);
  std::vector<double> rss_mb;
  const TrainTiming t = train(c, training, env, [&](const StepRecord& rec) {
    if (rec.step % 1000 == 0)
    {
      const double mb = bench::procStatusKb("VmRSS") / 1024.0;
      rss_mb.push_back(mb);
      if (rec.step == 1000 || rec.step == 10000 || rec.step == 30000 || rec.step % 50000 == 0)
        bench::printResult("soak_rss_mb_at_" + std::to_string(rec.step), mb, "MB");
    }
  });
  bench::printResult("soak_steps", static_cast<double>(t.steps), "steps");
  bench::printResult("soak_episodes", t.episodes, "episodes");
  bench::printResult("soak_wall_s", t.wall, "s");
  bench::printResult("soak_rss_mb_final", bench::procStatusKb("VmRSS") / 1024.0, "MB");
  bench::printResult("soak_hwm_mb", bench::procStatusKb("VmHWM") / 1024.0, "MB");
  if (rss_mb.size() >= 20)
  {
    // Growth after the replay memory is full (30000 transitions): the slope over the last half [MB / 10k steps].
    const std::size_t half = rss_mb.size() / 2;
    const double slope = (rss_mb.back() - rss_mb[half]) / static_cast<double>(rss_mb.size() - 1 - half) * 10.0;
    bench::printResult("soak_rss_growth_mb_per_10k", slope, "MB/10k steps");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv)
{
  RunSources sources;
  std::string mode, train_terrain = sources.terrain, out = "/tmp/snake_ddqn_bench";
  // -1: as in ddqn.yaml (training.episodes, training.overlap_physics)
  int episodes = -1, eval_episodes = EvaluationConfig().episodes, eval_threads = 1, overlap = -1;
  long long steps = 100000;
  CommandLine cli("bench_protocol", "  Prints RESULT lines; exit status: 0 done, 2 bad arguments or configuration, 1 any other error");
  cli.text("--config", sources.config_dir, "config directory", true, "DIR")
      .choice("--mode", mode, { "protocol", "soak" }, "what to run", true)
      .text("--model", sources.model, kModelOptionHelp, false, "NAME|FILE")
      .integer("--episodes", episodes, 1, 100000000, "protocol: training episodes (default: as in ddqn.yaml)")
      .integer("--eval-episodes", eval_episodes, 1, 100000000, "protocol: evaluation episodes per terrain")
      .integer("--eval-threads", eval_threads, 1, 64, "protocol: threads evaluating the terrains")
      .integer("--overlap", overlap, 0, 1, "protocol: training.overlap_physics (default: as in ddqn.yaml)")
      .text("--train-terrain", train_terrain, "protocol: terrain of the training", false, "NAME")
      .integer("--steps", steps, 1, 1000000000000LL, "soak: environment steps")
      .text("--out", out, "output directory", false, "DIR");
  cli.parse(argc, argv);
  sources.terrain = "";  // every terrain: the protocol trains on one and evaluates on all
  try
  {
    const Configs c = loadRunConfig(sources);
    c.terrains.get(train_terrain);  // an unknown terrain is bad input, found before anything runs
    return mode == "protocol" ? runProtocol(c, episodes, eval_episodes, eval_threads, overlap, train_terrain, out)
                              : runSoak(c, steps, out);
  }
  catch (const ConfigError& e)
  {
    std::cerr << "bench_protocol: " << e.what() << "\n";
    return kExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "bench_protocol: " << e.what() << "\n";
    return kExitRuntimeFailure;
  }
}
