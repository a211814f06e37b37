// The robot controller without ROS: the pose buffer (by stamp, interpolated, the yaw the short way), the joint
// command's map and limits, and the controller driving a task's world from stamped poses: in lockstep the
// episode is SnakeTask's own, action for action and bit for bit; with 100 ms of pose latency it still decides
// on the poses of the right moments; a pose stream that stops freezes the joints.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <deque>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/rl/obstacles/avoider_policy.h"
#include "snake_ddqn/rl/robot/joint_command.h"
#include "snake_ddqn/rl/robot/pose_buffer.h"
#include "snake_ddqn/rl/robot/robot_controller.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/training/run_config.h"

namespace snake_ddqn
{
namespace
{
TEST(PoseBuffer, ReadsThePoseOfAStampAndInterpolatesTheYawTheShortWay)
{
  PoseBuffer poses(1.0);
  // Added out of order: 0.1 s arrives before 0 s.
  ASSERT_TRUE(poses.add(StampedPose{ 0.1, HeadPose{ 1.0, 2.0, -3.0 } }));
  ASSERT_TRUE(poses.add(StampedPose{ 0.0, HeadPose{ 0.0, 0.0, 3.0 } }));
  EXPECT_EQ(poses.size(), 2u);
  // Its own stamp (within 1 us): exactly that pose.
  const auto exact = poses.at(0.1 + 4e-7, 0.2);
  ASSERT_TRUE(exact);
  EXPECT_EQ(exact->yaw, -3.0);
  // A quarter of the way: x 0.25, y 0.5; from 3.0 to -3.0 rad the short way is +(2 pi - 6) = +0.2832 rad,
  // so the yaw is 3.0708, and at three quarters 3.2124 - 2 pi = -3.0708.
  const auto quarter = poses.at(0.025, 0.2);
  ASSERT_TRUE(quarter);
  EXPECT_NEAR(quarter->x, 0.25, 1e-12);
  EXPECT_NEAR(quarter->y, 0.5, 1e-12);
  EXPECT_NEAR(quarter->yaw, 3.0 + 0.25 * (2.0 * M_PI - 6.0), 1e-12);
  EXPECT_NEAR(poses.at(0.075, 0.2)->yaw, 3.0 + 0.75 * (2.0 * M_PI - 6.0) - 2.0 * M_PI, 1e-12);
  // Not arrived yet, before the oldest, or across a gap longer than allowed: nothing.
  EXPECT_FALSE(poses.at(0.2, 0.2));
  EXPECT_FALSE(poses.at(-0.1, 0.2));
  EXPECT_FALSE(poses.at(0.05, 0.09));
  // A second pose of a stamp replaces the first; a non-finite one is refused.
  ASSERT_TRUE(poses.add(StampedPose{ 0.1, HeadPose{ 5.0, 2.0, -3.0 } }));
  EXPECT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses.at(0.1, 0.2)->x, 5.0);
  EXPECT_FALSE(poses.add(StampedPose{ 0.3, HeadPose{ NAN, 0.0, 0.0 } }));
  // Poses over a second older than the newest are forgotten; so is a late one from before that.
  ASSERT_TRUE(poses.add(StampedPose{ 1.05, HeadPose{ 0.0, 0.0, 0.0 } }));
  EXPECT_EQ(poses.size(), 2u);
  EXPECT_FALSE(poses.add(StampedPose{ 0.02, HeadPose{ 0.0, 0.0, 0.0 } }));
  EXPECT_EQ(*poses.newestStamp(), 1.05);
  EXPECT_THROW(PoseBuffer(0.0), std::invalid_argument);
}

TEST(JointCommandShaper, MapsNamesSignsAndZerosInsideTheLimits)
{
  JointCommandShaper shaper({ { "a", 1.0, 0.0 }, { "b", -1.0, 0.1 } }, JointLimits{ 1.2, 3.0 });
  // Before any command the hold is the straight body, mapped: b at its offset.
  JointCommand hold = shaper.hold();
  EXPECT_TRUE(hold.hold);
  EXPECT_EQ(hold.positions, (std::vector<double>{ 0.0, 0.1 }));
  // b = -1 * 0.5 + 0.1 = -0.4; the first command is not speed-limited.
  JointCommand first = shaper.shape({ 0.2, 0.5 }, { 1.0, -2.0 }, 0.01);
  EXPECT_EQ(first.names, (std::vector<std::string>{ "a", "b" }));
  EXPECT_DOUBLE_EQ(first.positions[0], 0.2);
  EXPECT_DOUBLE_EQ(first.positions[1], -0.4);
  EXPECT_EQ(first.velocities, (std::vector<double>{ 1.0, 2.0 }));
  EXPECT_FALSE(first.limited);
  // a asks for 0.3 (0.1 rad in 10 ms at 3 rad/s: at most 0.03): 0.23; b for 2.0, clamped to 1.2, then to
  // 0.53 by the speed limit: -0.43. The velocity 5 rad/s is cut to 3.
  JointCommand second = shaper.shape({ 0.3, 2.0 }, { 5.0, 0.0 }, 0.01);
  EXPECT_TRUE(second.limited);
  EXPECT_NEAR(second.positions[0], 0.23, 1e-12);
  EXPECT_NEAR(second.positions[1], -0.43, 1e-12);
  EXPECT_EQ(second.velocities[0], 3.0);
  // A hold freezes the last targets with zero velocity; toModel is the inverse map.
  hold = shaper.hold();
  EXPECT_EQ(hold.positions, second.positions);
  EXPECT_EQ(hold.velocities, (std::vector<double>{ 0.0, -0.0 }));
  const std::vector<double> model = shaper.toModel(second.positions);
  EXPECT_NEAR(model[0], 0.23, 1e-12);
  EXPECT_NEAR(model[1], 0.53, 1e-12);
  EXPECT_THROW(shaper.shape({ 0.0 }, { 0.0 }, 0.01), std::invalid_argument);
  EXPECT_THROW(shaper.shape({ 0.0, NAN }, { 0.0, 0.0 }, 0.01), std::invalid_argument);
  EXPECT_THROW(JointCommandShaper({ { "a", 1.0, 0.0 }, { "a", 1.0, 0.0 } }, JointLimits{}), std::invalid_argument);
  EXPECT_THROW(JointCommandShaper({ { "a", 2.0, 0.0 } }, JointLimits{}), std::invalid_argument);
  EXPECT_THROW(JointCommandShaper({ { "a", 1.0, 0.0 } }, JointLimits{ 1.2, 0.0 }), std::invalid_argument);
}

RunConfig runConfig(const std::string& override_file, const std::string& map = "",
                    const std::string& second_override_file = "")
{
  RunSources sources;
  sources.config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  sources.terrain = "default";
  for (const std::string& file : { override_file, second_override_file })
    if (!file.empty())
      sources.override_files.push_back(sources.config_dir + "/" + file);
  if (!map.empty())
    sources.overrides = YAML::Load("task: {obstacles: " + map + "}");
  return loadRunConfig(sources);
}

std::vector<JointMapping> urdfJoints(int count)
{
  std::vector<std::string> names;
  for (int k = 0; k < count; ++k)
    names.push_back("joint_" + std::to_string(k + 1));
  return identityJointMapping(names);
}

TEST(RobotController, RefusesAGoalToleranceTighterThanTheTrainedGoalRadius)
{
  const RunConfig run = runConfig("");
  RobotControllerConfig config;
  config.goal_tolerance = 0.5;
  try
  {
    validateRobotControllerConfig(config, run.task);
    FAIL() << "no error";
  }
  catch (const ConfigError& e)
  {
    const std::string message = e.what();
    EXPECT_NE(message.find("goal_tolerance: 0.5 m"), std::string::npos) << message;
    EXPECT_NE(message.find("trained with, 1 m"), std::string::npos) << message;
  }
  HeuristicPolicy policy(15.0);
  EXPECT_THROW(RobotController(run.snake, run.gaits, run.task, policy, config, urdfJoints(10)), ConfigError);
  config.goal_tolerance = 1.5;
  EXPECT_NO_THROW(validateRobotControllerConfig(config, run.task));
  EXPECT_THROW(RobotController(run.snake, run.gaits, run.task, policy, RobotControllerConfig{}, urdfJoints(9)),
               ConfigError);
}

struct Episode
{
  std::vector<int> actions;
  bool reached = false;
  HeadPose end;
  ControllerStatus status;
  std::optional<NavigationCounts> navigation;  ///< the task's (taskEpisode), with the planner
  int local_goals_off_the_goal = 0;  ///< decisions whose beta was taken towards another point than the goal
};

/// SnakeTask's own episode: step(policy's action) until the goal or `max_actions`.
Episode taskEpisode(const RunConfig& run, Policy& policy, std::uint64_t seed, int max_actions)
{
  std::unique_ptr<SnakeTask> task = makeTask(run);
  Observation observation = task->reset(seed);
  Episode episode;
  for (int n = 0; n < max_actions && !episode.reached; ++n)
  {
    const EnvironmentInfo info = task->info();
    const int action = policy.selectAction(observation, info);
    episode.actions.push_back(action);
    if (info.local_goal && (info.local_goal->x != task->goalX() || info.local_goal->y != task->goalY()))
      ++episode.local_goals_off_the_goal;
    const StepResult result = task->step(action);
    EXPECT_FALSE(result.failed);
    observation = result.next_observation;
    episode.reached = result.terminated && !result.ended_by_contact;
  }
  episode.end = task->headPose();
  episode.navigation = task->info().navigation;
  return episode;
}

/// The same episode's world driven by a RobotController: every physics step the pose (and scan) of that
/// moment reaches it `latency_steps` steps later, its joint targets go to the servos.
Episode controllerEpisode(const RunConfig& run, Policy& policy, std::uint64_t seed, int max_actions,
                          int latency_steps = 0, double stop_poses_after = 1e9)
{
  std::unique_ptr<SnakeTask> task = makeTask(run);
  task->reset(seed);
  SnakeWorld& world = task->worldForExternalControl();
  RobotControllerConfig config;
  config.max_actions = max_actions;
  config.scan_for_policy = policy.name() == "avoider";
  RobotController controller(run.snake, run.gaits, run.task, policy, config, urdfJoints(run.snake.jointCount()));
  controller.setNavigation(run.navigation);
  EXPECT_EQ(controller.navigator() != nullptr, run.navigation.enabled);
  controller.start(PlanePoint{ task->goalX(), task->goalY() }, world.time());
  std::deque<std::pair<StampedPose, std::vector<double>>> in_flight;
  Episode episode;
  for (int step = 0; step < 200 * max_actions; ++step)
  {
    const double now = world.time();
    if (now < stop_poses_after)
      in_flight.emplace_back(StampedPose{ now, HeadPose{ world.headX(), world.headY(), world.headYaw() } },
                             controller.usesRanges() ? world.rangeScan(run.task.range_sensor) : std::vector<double>{});
    while (!in_flight.empty() && in_flight.front().first.stamp <= now - latency_steps * world.snakeConfig().physics.time_step + 1e-9)
    {
      if (!in_flight.front().second.empty())
        controller.addScan(in_flight.front().first.stamp, in_flight.front().second);
      controller.addPose(in_flight.front().first);
      in_flight.pop_front();
    }
    const int before = controller.status().actions;
    const JointCommand command = controller.tick(now);
    if (controller.status().actions > before)
    {
      episode.actions.push_back(controller.status().last_action);
      const auto& local = controller.status().local_goal;
      if (local && (local->x != task->goalX() || local->y != task->goalY()))
        ++episode.local_goals_off_the_goal;
    }
    if (command.hold)
      break;
    world.setJointTargets(command.positions, command.velocities);
    world.step();
  }
  episode.status = controller.status();
  episode.reached = episode.status.state == ControllerState::SUCCEEDED;
  episode.end = HeadPose{ world.headX(), world.headY(), world.headYaw() };
  return episode;
}

void expectTheTasksEpisode(const RunConfig& run, Policy& policy, std::uint64_t seed)
{
  const Episode task = taskEpisode(run, policy, seed, 100);
  const Episode robot = controllerEpisode(run, policy, seed, 100);
  EXPECT_GT(task.actions.size(), 3u);
  EXPECT_TRUE(task.reached) << "seed " << seed;
  EXPECT_EQ(robot.actions, task.actions) << "seed " << seed;
  EXPECT_EQ(robot.reached, task.reached);
  // Bit for bit: the same joint targets at the same steps.
  EXPECT_EQ(robot.end.x, task.end.x);
  EXPECT_EQ(robot.end.y, task.end.y);
  EXPECT_EQ(robot.end.yaw, task.end.yaw);
  EXPECT_EQ(robot.status.late_decisions, 0);
  EXPECT_EQ(robot.status.limited_commands, 0);  // the default limits let the trained gaits through
}

TEST(RobotController, InLockstepIsThePapersTaskBitForBit)
{
  const RunConfig run = runConfig("");
  HeuristicPolicy policy(HeuristicPolicy::kDefaultThresholdDeg);
  for (std::uint64_t seed : { 3u, 11u })
    expectTheTasksEpisode(run, policy, seed);
}

TEST(RobotController, InLockstepIsTheObstacleTaskBitForBitWithTheAvoidersScans)
{
  const RunConfig run = runConfig("tasks/obstacles.yaml", "wall_gap");
  ReactiveAvoiderPolicy policy;
  expectTheTasksEpisode(run, policy, 5);
}

TEST(RobotController, WithThePlannerInLockstepIsThePlannersTaskBitForBit)
{
  // A maze of two turns: the straight line is blocked, the avoider reaches the goal only along the plan.
  const RunConfig run = runConfig("tasks/obstacles.yaml", "maze_two_turns", "planner.yaml");
  ASSERT_TRUE(run.navigation.enabled);
  ReactiveAvoiderPolicy policy;
  const std::uint64_t seed = 7;
  const Episode task = taskEpisode(run, policy, seed, 100);
  const Episode robot = controllerEpisode(run, policy, seed, 100);
  ASSERT_TRUE(task.reached);
  EXPECT_GT(task.actions.size(), 10u);
  EXPECT_EQ(robot.actions, task.actions);
  EXPECT_TRUE(robot.reached);
  EXPECT_EQ(robot.end.x, task.end.x);
  EXPECT_EQ(robot.end.y, task.end.y);
  EXPECT_EQ(robot.end.yaw, task.end.yaw);
  // The plan steered: many decisions took beta towards a lookahead point, not the goal, in both.
  EXPECT_GT(task.local_goals_off_the_goal, 10);
  EXPECT_EQ(robot.local_goals_off_the_goal, task.local_goals_off_the_goal);
  ASSERT_TRUE(task.navigation);
  ASSERT_TRUE(robot.status.navigation);
  EXPECT_GE(task.navigation->plans, 1);
  EXPECT_EQ(robot.status.navigation->plans, task.navigation->plans);
  EXPECT_EQ(robot.status.navigation->fallback_actions, task.navigation->fallback_actions);
  EXPECT_EQ(robot.status.navigation->recoveries, task.navigation->recoveries);
  std::cout << "maze_two_turns, avoider, seed " << seed << ": " << task.actions.size() << " actions, "
            << task.navigation->plans << " plans, " << task.navigation->fallback_actions << " fallbacks, "
            << task.navigation->recoveries << " recoveries, " << task.local_goals_off_the_goal
            << " decisions towards a lookahead point\n";
}

TEST(RobotController, WithoutThePlannerHasNoNavigatorAndReportsNoCounts)
{
  const RunConfig run = runConfig("tasks/obstacles.yaml", "wall_gap");
  ASSERT_FALSE(run.navigation.enabled);
  ReactiveAvoiderPolicy policy;
  const Episode robot = controllerEpisode(run, policy, 5, 100);
  EXPECT_FALSE(robot.status.navigation);
  EXPECT_FALSE(robot.status.local_goal);
  EXPECT_EQ(robot.local_goals_off_the_goal, 0);
}

TEST(RobotController, WaitsForTheScanOfADecisionsStampNotOnlyForAnOlderOne)
{
  // Over ROS the scan and the pose of a step come on separate topics: with only the previous step's scan in,
  // a lockstep caller must wait (a decision on it would differ from the task's, read at the stamp).
  const RunConfig run = runConfig("tasks/obstacles.yaml", "wall_gap");
  ReactiveAvoiderPolicy policy;
  RobotControllerConfig config;
  config.scan_for_policy = true;
  RobotController controller(run.snake, run.gaits, run.task, policy, config, urdfJoints(run.snake.jointCount()));
  const double dt = controller.commandPeriod();
  const std::vector<double> ranges(static_cast<std::size_t>(run.task.range_sensor.rays), 2.0);
  controller.start(PlanePoint{ 3.0, 0.0 }, 10.0);
  controller.addPose(StampedPose{ 10.0, HeadPose{ 0.0, 0.0, 0.0 } });
  controller.addScan(10.0 - dt, ranges);
  EXPECT_TRUE(controller.waitingForPose(10.0)) << "the scan of 10 s may still come";
  controller.addScan(10.0, ranges);
  EXPECT_FALSE(controller.waitingForPose(10.0));
  controller.tick(10.0);
  EXPECT_EQ(controller.status().actions, 1);
  // The next decision, at 11 s: the pose is in, a scan of 11 s too; nothing to wait for.
  controller.addPose(StampedPose{ 11.0, HeadPose{ 0.1, 0.0, 0.0 } });
  controller.addScan(11.0, ranges);
  EXPECT_FALSE(controller.waitingForPose(11.0));
}

TEST(RobotController, WithPoseLatencyDecidesOnThePosesOfItsGaitPhase)
{
  // 100 ms (12 steps at 120 Hz) late: every decision switches the gait 12 steps late, each reads the pose
  // stamped on the action grid (whole seconds), and the heuristic still gets there.
  const RunConfig run = runConfig("");
  HeuristicPolicy policy(HeuristicPolicy::kDefaultThresholdDeg);
  const Episode late = controllerEpisode(run, policy, 3, 100, 12);
  EXPECT_TRUE(late.reached) << late.status.reason;
  EXPECT_EQ(late.status.late_decisions, late.status.actions + 1);  // the final check too
  EXPECT_EQ(late.status.missed_decisions, 0);
  EXPECT_DOUBLE_EQ(late.status.last_decision_stamp, std::round(late.status.last_decision_stamp));
}

TEST(RobotController, APoseStreamThatStopsFreezesTheJointsAndAbortsTheGoal)
{
  // Poses until t = 2.5 s, pose_timeout 0.5 s: aborted at the first tick more than 0.5 s after the last pose.
  const RunConfig run = runConfig("");
  HeuristicPolicy policy(HeuristicPolicy::kDefaultThresholdDeg);
  const Episode stopped = controllerEpisode(run, policy, 3, 100, 0, 2.5);
  EXPECT_EQ(stopped.status.state, ControllerState::ABORTED);
  EXPECT_NE(stopped.status.reason.find("no pose for"), std::string::npos) << stopped.status.reason;
  EXPECT_NE(stopped.status.reason.find("pose_timeout 0.5 s"), std::string::npos) << stopped.status.reason;
  EXPECT_EQ(stopped.status.actions, 3);  // decisions at 0, 1 and 2 s; the one due at 3 s never got its pose
}

TEST(RobotController, HoldsTheLastTargetsWhenStopped)
{
  const RunConfig run = runConfig("");
  HeuristicPolicy policy(HeuristicPolicy::kDefaultThresholdDeg);
  RobotController controller(run.snake, run.gaits, run.task, policy, RobotControllerConfig{},
                             urdfJoints(run.snake.jointCount()));
  EXPECT_TRUE(controller.tick(0.0).hold);  // idle
  controller.start(PlanePoint{ 3.0, 0.0 }, 10.0);
  EXPECT_TRUE(controller.waitingForPose(10.0));
  controller.addPose(StampedPose{ 10.0, HeadPose{ 0.0, 0.0, 0.0 } });
  EXPECT_FALSE(controller.waitingForPose(10.0));
  JointCommand command;
  for (int k = 0; k < 30; ++k)
  {
    const double now = 10.0 + k * controller.commandPeriod();
    controller.addPose(StampedPose{ now, HeadPose{ 0.0, 0.0, 0.0 } });
    command = controller.tick(now);
    ASSERT_FALSE(command.hold);
  }
  EXPECT_EQ(controller.status().last_action, 0);  // the goal straight ahead: rectilinear
  controller.stop(ControllerState::STOPPED, "~stop");
  const JointCommand hold = controller.tick(10.3);
  EXPECT_TRUE(hold.hold);
  EXPECT_EQ(hold.positions, command.positions);
  EXPECT_EQ(hold.velocities, std::vector<double>(10, 0.0));
  EXPECT_EQ(controller.status().reason, "~stop");
}

}  // namespace
}  // namespace snake_ddqn
