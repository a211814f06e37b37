// The observation builder on hand-made sightings and scans (no simulator): the goal seen from a pose, the
// three observations' codes with hand-computed values, the scan's nearness of now and the step before, and
// the refusal of a sighting that is not finite. And SnakeTask's observations are the builder's, fed with the
// task's own head pose, goal and scans.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "snake_ddqn/rl/task/observation_builder.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/rl/training/run_config.h"

namespace snake_ddqn
{
namespace
{
constexpr double kNone = std::numeric_limits<double>::infinity();

TEST(ObservationBuilder, TheGoalSeenFromAPose)
{
  // The head at (1, 1) heading +y (90 deg); the goal at (0, 2): 45 deg to the left, sqrt(2) m away.
  const GoalSighting left = sightGoal(HeadPose{ 1.0, 1.0, M_PI / 2.0 }, PlanePoint{ 0.0, 2.0 });
  EXPECT_NEAR(left.beta_deg, 45.0, 1e-12);
  EXPECT_NEAR(left.distance, std::sqrt(2.0), 1e-12);
  // Heading +x with the goal straight behind: beta is +-180.
  const GoalSighting behind = sightGoal(HeadPose{ 0.0, 0.0, 0.0 }, PlanePoint{ -3.0, 0.0 });
  EXPECT_NEAR(std::fabs(behind.beta_deg), 180.0, 1e-12);
  EXPECT_NEAR(behind.distance, 3.0, 1e-12);
}

TEST(ObservationBuilder, ThePapersObservationIsTheBetaBin)
{
  ObservationBuilder builder(TaskObservation::PAPER, RangeSensorConfig{});
  builder.reset(GoalSighting{ -6.5, 2.0 });
  EXPECT_EQ(builder.observe(), Observation(57));  // floor(-6.5 / 3 + 60), Eq. 10
  builder.update(2, GoalSighting{ 100.0, 1.5 });
  EXPECT_EQ(builder.observe(), Observation(93));  // floor(100 / 3 + 60)
  EXPECT_EQ(builder.betaBin(), 93);
  EXPECT_DOUBLE_EQ(builder.beta(), 100.0);
  EXPECT_DOUBLE_EQ(builder.distance(), 1.5);
  EXPECT_EQ(builder.encoder()->name(), "paper");
}

TEST(ObservationBuilder, TheHistoryObservationsWorkedExample)
{
  ObservationBuilder builder(TaskObservation::HISTORY, RangeSensorConfig{});
  builder.reset(GoalSighting{ -10.1, 2.0 });
  // Before the first action: no advance, no action (code 0), no change of beta.
  EXPECT_EQ(builder.observe(), Observation({ 56, 56, 56, 60, 0, 60 }));
  // Gait 1 advanced the head 4.2 cm towards the goal and turned beta from -10.1 to -6.5 deg.
  builder.update(1, GoalSighting{ -6.5, 1.958 });
  EXPECT_EQ(builder.observe(), Observation({ 57, 57, 57, 68, 60, 64 }));
  // Gait 0 moved 1 m away (clamped to 120) and beta wrapped from -6.5 to 175.0 deg: -178.5 deg (clamped to 0).
  builder.update(0, GoalSighting{ 175.0, 2.958 });
  EXPECT_EQ(builder.observe(), Observation({ 118, 118, 118, 0, 20, 0 }));
  EXPECT_EQ(builder.encoder()->name(), "history");
}

TEST(ObservationBuilder, TheObstacleObservationHoldsThisScanAndTheOneBefore)
{
  const RangeSensorConfig sensor;  // 121 rays all around, 2 m: ray 60 straight ahead
  ObservationBuilder builder(TaskObservation::OBSTACLES, sensor);
  EXPECT_TRUE(builder.needsRanges());
  std::vector<double> scan(121, kNone);
  scan[60] = 0.7;
  builder.reset(GoalSighting{ -6.5, 2.0 }, &scan);
  Observation observation = builder.observe();
  ASSERT_EQ(observation.size(), 243);
  EXPECT_EQ(observation[0], 57);
  EXPECT_EQ(observation[1 + 60], 13);        // round(20 (1 - 0.7 / 2))
  EXPECT_EQ(observation[1 + 121 + 60], 13);  // at the start, the step before is the start's scan
  scan[60] = 0.5;
  builder.update(0, GoalSighting{ -6.5, 1.8 }, &scan);
  observation = builder.observe();
  EXPECT_EQ(observation[1 + 60], 15);
  EXPECT_EQ(observation[1 + 121 + 60], 13);
  // Without a scan the nearness stays what it was.
  builder.update(0, GoalSighting{ -6.5, 1.7 });
  observation = builder.observe();
  EXPECT_EQ(observation[1 + 60], 15);
  EXPECT_EQ(observation[1 + 121 + 60], 15);
}

TEST(ObservationBuilder, ASightingThatIsNotFiniteIsRefusedAndTheLastObservationKept)
{
  ObservationBuilder builder(TaskObservation::HISTORY, RangeSensorConfig{});
  EXPECT_THROW(builder.reset(GoalSighting{ std::nan(""), 1.0 }), std::invalid_argument);
  builder.reset(GoalSighting{ -10.1, 2.0 });
  builder.update(1, GoalSighting{ -6.5, 1.958 });
  EXPECT_THROW(builder.update(2, GoalSighting{ 10.0, kNone }), std::invalid_argument);
  EXPECT_EQ(builder.observe(), Observation({ 57, 57, 57, 68, 60, 64 }));
}

/// The builder fed from the task's own head pose, goal and scans gives the task's observations, step for step.
void expectTaskObservationsAreTheBuilders(const std::string& override_file)
{
  RunSources sources;
  sources.config_dir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";
  sources.terrain = "default";
  if (!override_file.empty())
    sources.override_files = { sources.config_dir + "/" + override_file };
  const RunConfig run = loadRunConfig(sources);
  std::unique_ptr<SnakeTask> task = makeTask(run);
  ObservationBuilder builder(run.task.observation, run.task.range_sensor);
  const Observation first = task->reset(7);
  const PlanePoint task_goal{ task->goalX(), task->goalY() };
  std::vector<double> ranges;
  const auto scan = [&]() -> const std::vector<double>* {
    if (!task->usesRangeSensor())
      return nullptr;
    ranges = task->info().ranges->ranges;
    return &ranges;
  };
  builder.reset(sightGoal(task->headPose(), task_goal), scan());
  EXPECT_EQ(first, builder.observe());
  for (int action : { 1, 0, 2, 2, 0 })
  {
    const StepResult result = task->step(action);
    ASSERT_FALSE(result.failed);
    builder.update(action, sightGoal(task->headPose(), task_goal), scan());
    EXPECT_EQ(result.next_observation, builder.observe()) << "after action " << action;
  }
}

TEST(ObservationBuilder, IsTheSourceOfThePapersTask)
{
  expectTaskObservationsAreTheBuilders("");
}

TEST(ObservationBuilder, IsTheSourceOfTheObstacleTask)
{
  expectTaskObservationsAreTheBuilders("tasks/obstacles.yaml");
}

TEST(SteeringSighting, APlanStraightAheadGivesTheSameBetaBinForAYawThatDiffersInItsLastBit)
{
  // Open floor, the goal 3 m ahead: the plan runs straight along the heading, so the lookahead point lies
  // dead ahead and beta is 0 up to rounding, the edge between Eq. 10's bins 59 and 60. The yaw one bit either
  // side of 0.3 rad: what a pose that came through a quaternion may carry.
  const RangeSensorConfig sensor;
  const std::vector<double> nothing(static_cast<std::size_t>(sensor.rays), std::numeric_limits<double>::infinity());
  const double yaw = 0.3;
  const PlanePoint start{ -0.41, 1.37 };
  const PlanePoint goal{ start.x + 3.0 * std::cos(yaw), start.y + 3.0 * std::sin(yaw) };
  int bins_seen = 0;
  for (const double head_yaw : { std::nextafter(yaw, -1.0), yaw, std::nextafter(yaw, 1.0) })
  {
    const HeadPose head{ start.x, start.y, head_yaw };
    Navigator navigator(NavigationConfig{}, sensor, 0.025);
    navigator.reset(head, nothing, goal);
    ASSERT_TRUE(navigator.plan().found());
    const GoalSighting raw = sightGoal(head, navigator.localGoal());
    const GoalSighting steering = steeringSighting(head, goal, &navigator);
    EXPECT_LT(std::abs(raw.beta_deg), 1e-9);  // dead ahead, up to rounding
    EXPECT_EQ(steering.beta_deg, 0.0);        // rounded to kSteeringBetaQuantumDeg
    EXPECT_EQ(betaToBin(steering.beta_deg), 60);
    EXPECT_EQ(steering.distance, raw.distance);
    bins_seen |= 1 << (betaToBin(raw.beta_deg) - 59);
  }
  // Unrounded (-6.4e-15, -1.3e-14 and -1.6e-14 deg) the three yaws fall in bins 59 and 60: the case rounding
  // is for.
  EXPECT_EQ(bins_seen, 3);
  // Without a navigator the goal's own beta, unrounded: the planner off is today's task.
  const HeadPose head{ 0.0, 0.0, yaw + 1e-12 };
  EXPECT_EQ(steeringSighting(head, goal, nullptr).beta_deg, sightGoal(head, goal).beta_deg);
  EXPECT_NE(sightGoal(head, goal).beta_deg, 0.0);
}

}  // namespace
}  // namespace snake_ddqn
