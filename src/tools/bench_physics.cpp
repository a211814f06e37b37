// Benchmark of the project's simulator, three layers:
//   world      SnakeWorld::setJointTargets + step() under the targets of bench::BenchGait: exactly what
//              bench_bare_bullet does with Bullet alone, so the ratio of the two is our overhead (and the
//              final head positions must agree: the same world);
//   simulator  SnakeSimulator::executeAction (the project's GaitGenerator), the same gait sequence;
//   task       SnakeTask::step (one action: all physics sub-steps, beta, state bin, reward) with random actions,
//              episodes of at most 100 steps; SnakeTask::reset (the world is rebuilt) timed apart; with
//              obstacles (--overrides config/tasks/obstacles.yaml) also one range scan after each step, timed
//              apart, as the share of a step it costs (a step reads the sensor once); with the planner
//              (--overrides config/planner.yaml) the map's update and the plan of each step, redone by a second
//              Navigator on the same scan and pose (it does the very work the task's did: deterministic), timed
//              as the share of a step they cost; with the camera (--overrides config/camera_on.yaml) one more
//              frame of the same view after each step, timed apart, as the share of a step without the camera
//              (the step's own frame, the same work, taken out), and the goal detectors on that frame: the
//              colour one, and the learned one with --detector-weights (a frame = render + detection).
//
//   bench_physics --config DIR --mode world|simulator|task [--terrain NAME] [--actions N] [--reps R] [--gait G]
//                 [--overrides FILE] [--detector-weights FILE]
// (--gait 0..2: world and simulator run that gait only; default: the sequence bench::gaitOfAction).
// Prints RESULT lines (see bench_common.h) with medians over the repetitions.
#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench_common.h"
#include "snake_ddqn/agent/perception/learned_goal_detector.h"
#include "snake_ddqn/agent/perception/task_goal_detector.h"
#include "snake_ddqn/agent/torch_threads.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/perception/colour_goal_detector.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/sim/snake_simulator.h"

namespace
{
using namespace snake_ddqn;

bench::GaitTable tableOf(const GaitConfig& g, const SnakeConfig& s)
{
  bench::GaitTable t;
  t.frequency = g.frequency;
  t.action_duration = g.action_duration;
  t.transition_time = g.transition_time;
  for (int i = 0; i < 3; ++i)
  {
    t.pitch[i] = { g.gaits[i].pitch.amplitude, g.gaits[i].pitch.offset, g.gaits[i].pitch.phase_lag };
    t.yaw[i] = { g.gaits[i].yaw.amplitude, g.gaits[i].yaw.offset, g.gaits[i].yaw.phase_lag };
  }
  t.joints = s.jointCount();
  t.first_joint_is_pitch = s.body.first_joint_is_pitch;
  return t;
}

}  // namespace

int main(int argc, char** argv)
{
  RunSources sources;
  sources.terrain = "default";
  std::string mode;
  int actions = 20, reps = 7, only_gait = -1;
  std::string detector_weights;
  CommandLine cli("bench_physics", "  Prints RESULT lines; exit status: 0 done, 2 bad arguments or configuration, 1 any other error");
  cli.text("--config", sources.config_dir, "config directory", true, "DIR")
      .choice("--mode", mode, { "world", "simulator", "task" }, "what to time", true)
      .text("--model", sources.model, kModelOptionHelp, false, "NAME|FILE")
      .text("--terrain", sources.terrain, "terrain name", false, "NAME")
      .integer("--actions", actions, 1, 100000000, "actions per repetition")
      .integer("--reps", reps, 1, 100000, "repetitions (the median is printed)")
      .integer("--gait", only_gait, -1, 2, "world and simulator: only this gait; -1 = the benchmark sequence")
      .list("--overrides", sources.override_files, "YAML file of run sections merged over the config (repeatable)")
      .text("--detector-weights", detector_weights,
            "task with the camera: also time the learned goal detector of these weights on each frame", false, "FILE");
  cli.parse(argc, argv);
  RunConfig run;
  try
  {
    run = loadRunConfig(sources);
  }
  catch (const ConfigError& e)
  {
    std::cerr << "bench_physics: " << e.what() << "\n";
    return kExitBadInput;
  }
  const SnakeConfig& snake = run.snake;
  const GaitConfig& gaits = run.gaits;
  const TerrainConfig& terrain = run.terrain;
  const double dt = snake.physics.time_step;
  std::vector<double> wall_rates, cpu_rates;
  const std::string p = mode + "_";

  if (mode == "world")
  {
    SnakeWorld world(snake, terrain);
    const bench::GaitTable table = tableOf(gaits, snake);
    const int steps_per_action = static_cast<int>(std::lround(gaits.action_duration / dt));
    std::vector<double> q, q_next, v;
    for (int r = 0; r < reps; ++r)
    {
      world.reset(0.0, 0.0, 0.0);
      bench::BenchGait gait(table);
      long long steps = 0;
      const double wall0 = bench::wallSeconds();
      const double cpu0 = bench::threadCpuSeconds();
      for (int a = 0; a < actions; ++a)
      {
        gait.select(only_gait >= 0 ? only_gait : bench::gaitOfAction(static_cast<std::uint64_t>(a)), steps * dt);
        for (int n = 0; n < steps_per_action; ++n, ++steps)
        {
          const double t = steps * dt;
          gait.command(t, q);
          gait.command(t + dt, q_next);
          v.resize(q.size());
          for (std::size_t j = 0; j < q.size(); ++j)
            v[j] = (q_next[j] - q[j]) / dt;
          world.setJointTargets(q, v);
          world.step();
        }
      }
      const double cpu = bench::threadCpuSeconds() - cpu0;
      wall_rates.push_back(steps / (bench::wallSeconds() - wall0));
      cpu_rates.push_back(steps / cpu);
    }
    bench::printResult(p + "head_x", world.headX(), "m");
    bench::printResult(p + "head_y", world.headY(), "m");
    bench::printResult(p + "blown_up", world.blownUp() ? 1 : 0, "bool");
  }
  else if (mode == "simulator")
  {
    SnakeSimulator sim(snake, gaits, terrain);
    for (int r = 0; r < reps; ++r)
    {
      sim.reset(0.0, 0.0, 0.0);
      long long steps = 0;
      const double wall0 = bench::wallSeconds();
      const double cpu0 = bench::threadCpuSeconds();
      for (int a = 0; a < actions; ++a)
      {
        sim.executeAction(
            static_cast<Gait>(only_gait >= 0 ? only_gait : bench::gaitOfAction(static_cast<std::uint64_t>(a))));
        steps += sim.stepsPerAction();
      }
      const double cpu = bench::threadCpuSeconds() - cpu0;
      wall_rates.push_back(steps / (bench::wallSeconds() - wall0));
      cpu_rates.push_back(steps / cpu);
    }
    bench::printResult(p + "head_x", sim.world().headX(), "m");
    bench::printResult(p + "head_y", sim.world().headY(), "m");
  }
  else
  {
    // `actions` environment steps per repetition, random actions, an episode ends at the goal, on a blow-up or
    // after 100 steps; resets are timed apart from the steps.
    const std::unique_ptr<SnakeTask> made = makeTask(run);
    SnakeTask& task = *made;
    installGoalDetector(run, { &task });
    // With the camera: the detectors are timed on each step's extra frame, the colour one always, the learned
    // one with --detector-weights (one torch thread: the detector's own inference, beside nothing else).
    const ColourGoalDetector colour;
    std::unique_ptr<LearnedGoalDetector> learned;
    if (!detector_weights.empty())
    {
      if (!task.camera())
      {
        std::cerr << "bench_physics: --detector-weights needs the camera (--overrides config/camera_on.yaml)\n";
        return kExitBadInput;
      }
      configureTorchThreads(1, 1);
      try
      {
        learned = std::make_unique<LearnedGoalDetector>(LearnedGoalDetector::load(detector_weights));
      }
      catch (const std::exception& e)
      {
        std::cerr << "bench_physics: " << e.what() << "\n";
        return kExitBadInput;
      }
    }
    std::mt19937_64 rng(7);
    std::vector<double> env_wall, env_cpu, reset_ms, scan_share, navigation_share, navigation_ms, plans_per_step,
        camera_share, camera_ms, colour_ms, colour_share, learned_ms, learned_share;
    CameraFrame frame;
    std::unique_ptr<Navigator> shadow;
    if (task.navigator())
      shadow = std::make_unique<Navigator>(task.navigator()->config(), run.task.range_sensor,
                                           run.snake.body.rangeSensorOffset());
    std::uint64_t episode_seed = 1;
    for (int r = 0; r < reps; ++r)
    {
      double step_wall = 0.0, step_cpu = 0.0, reset_wall = 0.0, scan_wall = 0.0, navigation_wall = 0.0,
             camera_wall = 0.0, colour_wall = 0.0, learned_wall = 0.0;
      int resets = 0, in_episode = 0, plans = 0;
      bool need_reset = true;
      for (int s = 0; s < actions; ++s)
      {
        if (need_reset)
        {
          const double w0 = bench::wallSeconds();
          task.reset(episode_seed++);
          reset_wall += bench::wallSeconds() - w0;
          if (shadow)
            shadow->reset(task.headPose(), task.info().ranges->ranges, PlanePoint{ task.goalX(), task.goalY() });
          ++resets;
          in_episode = 0;
          need_reset = false;
        }
        const int action = static_cast<int>(rng() % kGaitCount);
        const double w0 = bench::wallSeconds();
        const double c0 = bench::threadCpuSeconds();
        const StepResult res = task.step(action);
        step_cpu += bench::threadCpuSeconds() - c0;
        step_wall += bench::wallSeconds() - w0;
        need_reset = res.terminated || res.failed || ++in_episode >= 100;
        if (shadow && !res.failed)
        {
          const HeadPose head = task.headPose();
          const std::vector<double> ranges = task.info().ranges->ranges;
          const int plans_before = shadow->counts().plans;
          const double n0 = bench::wallSeconds();
          shadow->update(head, ranges);
          navigation_wall += bench::wallSeconds() - n0;
          plans += shadow->counts().plans - plans_before;
        }
        if (task.usesRangeSensor())
        {
          const double s0 = bench::wallSeconds();
          task.simulator().world().rangeScan(run.task.range_sensor);
          scan_wall += bench::wallSeconds() - s0;
        }
        if (task.camera())
        {
          const double f0 = bench::wallSeconds();
          task.simulator().world().renderCamera(*task.camera(), frame);
          camera_wall += bench::wallSeconds() - f0;
          const double d0 = bench::wallSeconds();
          colour.detect(frame, *task.camera());
          colour_wall += bench::wallSeconds() - d0;
          if (learned)
          {
            const double l0 = bench::wallSeconds();
            learned->detect(frame, *task.camera());
            learned_wall += bench::wallSeconds() - l0;
          }
        }
      }
      if (task.camera())
      {
        // Shares of a step without the camera (with camera_on.yaml the step renders a frame and detects nothing).
        const double without = step_wall - camera_wall;
        camera_share.push_back(camera_wall / without);
        camera_ms.push_back(1e3 * camera_wall / actions);
        colour_share.push_back((camera_wall + colour_wall) / without);
        colour_ms.push_back(1e3 * colour_wall / actions);
        learned_share.push_back((camera_wall + learned_wall) / without);
        learned_ms.push_back(1e3 * learned_wall / actions);
      }
      scan_share.push_back(scan_wall / step_wall);
      if (shadow)
      {
        navigation_share.push_back(navigation_wall / step_wall);
        navigation_ms.push_back(1e3 * navigation_wall / actions);
        plans_per_step.push_back(static_cast<double>(plans) / actions);
      }
      env_wall.push_back(actions / step_wall);
      env_cpu.push_back(actions / step_cpu);
      reset_ms.push_back(1e3 * reset_wall / resets);
    }
    const int steps_per_action = task.simulator().stepsPerAction();
    bench::printResult("env_steps_per_s", bench::median(env_wall), "steps/s");
    bench::printResult("env_cpu_steps_per_s", bench::median(env_cpu), "steps/s");
    bench::printResult("env_physics_steps_per_s", bench::median(env_wall) * steps_per_action, "steps/s");
    bench::printResult("env_reset_ms", bench::median(reset_ms), "ms");
    bench::printResult("env_physics_steps_per_action", steps_per_action, "steps");
    if (task.usesRangeSensor())
      bench::printResult("env_scan_share", bench::median(scan_share), "of a step");
    if (shadow)
    {
      bench::printResult("env_navigation_share", bench::median(navigation_share), "of a step");
      bench::printResult("env_navigation_ms", bench::median(navigation_ms), "ms");
      bench::printResult("env_plans_per_step", bench::median(plans_per_step), "plans");
    }
    if (task.camera())
    {
      bench::printResult("env_camera_share", bench::median(camera_share), "of a step without the camera");
      bench::printResult("env_camera_ms", bench::median(camera_ms), "ms");
      bench::printResult("env_colour_detect_ms", bench::median(colour_ms), "ms");
      bench::printResult("env_colour_frame_share", bench::median(colour_share), "of a step: render + colour detector");
      if (learned)
      {
        bench::printResult("env_learned_detect_ms", bench::median(learned_ms), "ms");
        bench::printResult("env_learned_frame_share", bench::median(learned_share),
                           "of a step: render + learned detector");
      }
    }
    return kExitSuccess;
  }
  bench::printResult(p + "steps_per_s", bench::median(wall_rates), "steps/s");
  bench::printResult(p + "cpu_steps_per_s", bench::median(cpu_rates), "steps/s");
  bench::printResult(p + "rtf", bench::median(wall_rates) * dt, "x");
  return kExitSuccess;
}
