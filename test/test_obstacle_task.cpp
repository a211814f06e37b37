// The obstacle task on the Bullet snake: a layout's obstacles in every episode (a map's start and goal, a random
// layout from the seed), the range sensor in the observation and the information, collisions detected,
// penalised and counted, termination on contact, and nothing of it when obstacles are off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "snake_ddqn/rl/obstacles/avoider_policy.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/obstacles/obstacle_observation.h"
#include "snake_ddqn/rl/task/snake_task.h"

namespace snake_ddqn
{
namespace
{
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";

RunConfig runWith(const std::string& task_yaml, const std::string& navigation_yaml = "")
{
  RunSources sources;
  sources.config_dir = kConfigDir;
  sources.terrain = "default";
  const std::string navigation = navigation_yaml.empty() ? "" : ", navigation: " + navigation_yaml;
  sources.overrides = YAML::Load("{task: " + task_yaml + navigation + "}");
  sources.overrides_source = "test";
  return loadRunConfig(sources);
}

/// One episode's record, byte for byte: every observation code, reward and flag, the final head pose.
struct EpisodeRecord
{
  std::vector<Observation> observations;
  std::vector<double> rewards;
  std::vector<int> flags;  ///< terminated, failed, collided per step
  HeadPose final_head;
  std::vector<EnvironmentInfo> infos;
};

/// `steps` actions of a fixed pattern (straight, left, straight, right, ...) from reset(seed); stops at the end.
EpisodeRecord recordEpisode(SnakeTask& task, std::uint64_t seed, int steps)
{
  EpisodeRecord record;
  record.observations.push_back(task.reset(seed));
  record.infos.push_back(task.info());
  for (int step = 0; step < steps; ++step)
  {
    const int action = step % 2 == 0 ? 0 : (step % 4 == 1 ? 1 : 2);
    const StepResult r = task.step(action);
    record.observations.push_back(r.next_observation);
    record.rewards.push_back(r.reward);
    record.flags.push_back(r.terminated * 4 + r.failed * 2 + r.collided);
    record.infos.push_back(task.info());
    if (r.terminated || r.failed)
      break;
  }
  record.final_head = task.headPose();
  return record;
}

/// Byte-for-byte equality of doubles (== would let -0.0 equal 0.0 and NaN differ from itself).
bool sameBytes(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}
bool sameBytes(const HeadPose& a, const HeadPose& b)
{
  return sameBytes(std::vector<double>{ a.x, a.y, a.yaw }, std::vector<double>{ b.x, b.y, b.yaw });
}

/// A map with one box `ahead` [m] in front of the nose of a snake at the origin heading +x, goal 2.5 m away.
ObstacleLayout boxAhead(double ahead)
{
  FixedMap map;
  map.start = StartPose{ -1.0, 0.0, 0.0 };
  map.goal = PlanePoint{ 1.5, 0.0 };
  Obstacle box;
  box.x = -1.0 + 0.05 + ahead + 0.05;  // the box's near face `ahead` from the nose
  box.length = 0.1;
  box.width = 1.0;
  map.obstacles = { box };
  return ObstacleLayout{ "box_ahead", "test", map };
}

TEST(ObstacleTask, AMapGivesItsStartGoalAndObstaclesToEveryEpisode)
{
  RunConfig run = runWith("{obstacles: wall_gap, observation: obstacles}");
  ASSERT_TRUE(run.obstacle_layout);
  const FixedMap& map = *run.obstacle_layout->map();
  std::unique_ptr<SnakeTask> task = makeTask(run);
  for (std::uint64_t seed : { 1u, 2u, 3u })
  {
    const Observation first = task->reset(seed);
    const SnakeWorld& world = task->simulator().world();
    EXPECT_NEAR(world.headX(), map.start.x, 0.1 + 1e-3) << seed;
    EXPECT_NEAR(world.headY(), map.start.y, 0.1 + 1e-3);
    EXPECT_NEAR(task->goalX(), map.goal.x, 0.1 + 1e-9);
    EXPECT_EQ(world.obstacles().size(), map.obstacles.size() + 4) << "the map's and the arena's four walls";
    ASSERT_EQ(first.size(), kObstacleObservationCodes);
    // The wall (x = 0, 1.8 m ahead of the nose) is within the sensor's 2 m straight ahead.
    const EnvironmentInfo info = task->info();
    ASSERT_TRUE(info.ranges);
    EXPECT_NEAR(info.ranges->ranges[60], -0.05 - world.headX() - 0.05, 0.1) << "ray 60 sees the wall's near face";
    EXPECT_GT(first[1 + 60], 0);
  }
  // The jitter comes from the seed: another seed, another start; the same seed, the same.
  task->reset(1);
  const double x1 = task->simulator().world().headX();
  task->reset(2);
  EXPECT_NE(task->simulator().world().headX(), x1);
  task->reset(1);
  EXPECT_EQ(task->simulator().world().headX(), x1);
}

// With the planner off (navigation.enabled false, even with other navigation keys changed) the task is today's
// bit for bit: the same observations, rewards, flags and final head pose as the plain config, in the same
// process; on the paper's task and on a map with the range sensor. The planner on the same episode changes
// them (the comparison is not blind).
TEST(NavigatedTask, WithThePlannerOffTheTaskIsTodaysBitForBit)
{
  const std::vector<std::string> tasks = { "{}", "{obstacles: dead_end_line, observation: obstacles}" };
  for (const std::string& task_yaml : tasks)
  {
    SCOPED_TRACE(task_yaml);
    const std::unique_ptr<SnakeTask> plain = makeTask(runWith(task_yaml));
    const std::unique_ptr<SnakeTask> off =
        makeTask(runWith(task_yaml, "{enabled: false, planner: {lookahead: 2.0}, following: {min_progress: 0.5}}"));
    ASSERT_EQ(off->navigator(), nullptr);
    const EpisodeRecord a = recordEpisode(*plain, 11, 12);
    const EpisodeRecord b = recordEpisode(*off, 11, 12);
    EXPECT_EQ(a.observations, b.observations);
    EXPECT_TRUE(sameBytes(a.rewards, b.rewards));
    EXPECT_EQ(a.flags, b.flags);
    EXPECT_TRUE(sameBytes(a.final_head, b.final_head));
    EXPECT_FALSE(b.infos.back().navigation.has_value());
    if (task_yaml != "{}")
    {
      const std::unique_ptr<SnakeTask> on = makeTask(runWith(task_yaml, "{enabled: true}"));
      const EpisodeRecord c = recordEpisode(*on, 11, 12);
      EXPECT_FALSE(sameBytes(a.rewards, c.rewards));  // beta towards the lookahead point, not the goal
    }
  }
}

// With the planner on: beta (observation, reward, info) towards the local goal on the plan, which leaves the
// line into the dead end once the map shows it; the episode still ends at the goal; the same seed and actions
// give the same episode, counts included (replay and resume depend on it).
TEST(NavigatedTask, WithThePlannerOnBetaAndTheRewardAreTakenTowardsTheLocalGoal)
{
  const RunConfig run = runWith("{obstacles: dead_end_line, observation: obstacles}", "{enabled: true}");
  const std::unique_ptr<SnakeTask> task = makeTask(run);
  ASSERT_NE(task->navigator(), nullptr);
  const EpisodeRecord record = recordEpisode(*task, 11, 12);
  bool left_the_line = false;
  for (std::size_t i = 0; i < record.infos.size(); ++i)
  {
    const EnvironmentInfo& info = record.infos[i];
    ASSERT_TRUE(info.local_goal && info.navigation && info.beta_deg && info.goal_distance);
    left_the_line = left_the_line || std::abs(info.local_goal->y) > 0.1;
    if (i > 0 && record.flags[i - 1] == 0)
    {
      // Eq. 12 without the goal: -1 - |beta / 20 deg|, beta of the local goal.
      EXPECT_DOUBLE_EQ(record.rewards[i - 1], -1.0 - std::abs(*info.beta_deg / run.task.beta_penalty_scale));
    }
  }
  const EnvironmentInfo& last = record.infos.back();
  const HeadPose head = task->headPose();
  // beta of the local goal, rounded to kSteeringBetaQuantumDeg as the task steers by it.
  EXPECT_DOUBLE_EQ(*last.beta_deg, steeringSighting(head, *last.local_goal, task->navigator()).beta_deg);
  EXPECT_NEAR(*last.beta_deg, sightGoal(head, *last.local_goal).beta_deg, kSteeringBetaQuantumDeg);
  EXPECT_DOUBLE_EQ(*last.goal_distance, sightGoal(head, PlanePoint{ task->goalX(), task->goalY() }).distance);
  EXPECT_TRUE(left_the_line) << "the U's arms are at y = +-0.7 m: the plan goes round one";
  EXPECT_GE(last.navigation->plans, 1);
  EXPECT_LE(last.navigation->plans, static_cast<int>(record.rewards.size()) + 1);

  const std::unique_ptr<SnakeTask> again = makeTask(run);
  const EpisodeRecord replay = recordEpisode(*again, 11, 12);
  EXPECT_EQ(record.observations, replay.observations);
  EXPECT_TRUE(sameBytes(record.rewards, replay.rewards));
  EXPECT_TRUE(sameBytes(record.final_head, replay.final_head));
  EXPECT_EQ(last.navigation->plans, replay.infos.back().navigation->plans);
  EXPECT_EQ(last.navigation->recoveries, replay.infos.back().navigation->recoveries);
  // The same task object again (reset rebuilds the map): the same episode.
  const EpisodeRecord reused = recordEpisode(*task, 11, 12);
  EXPECT_TRUE(sameBytes(record.rewards, reused.rewards));
}

// The evaluation with the planner writes its counts to a file of their own; the episodes' columns stay.
TEST(NavigatedTask, TheEvaluationWritesThePlannersCountsBesideTheEpisodes)
{
  const std::unique_ptr<SnakeTask> task = makeTask(runWith("{obstacles: far_gap}", "{enabled: true}"));
  HeuristicPolicy heuristic(HeuristicPolicy::kDefaultThresholdDeg);
  EvaluationConfig config;
  config.episodes = 2;
  config.max_episode_steps = 5;
  Evaluator evaluator(*task, heuristic, config);
  const std::vector<EpisodeOutcome> outcomes = evaluator.run();
  ASSERT_EQ(outcomes.size(), 2u);
  ASSERT_TRUE(outcomes[0].navigation.has_value());
  const std::string dir = testing::TempDir() + "navigated_task_csv";
  writeEvaluationCsv(dir, "mud", "mud", "heuristic", outcomes, summarize(outcomes));
  std::ifstream navigation(dir + "/mud_navigation.csv");
  std::string header, row;
  std::getline(navigation, header);
  std::getline(navigation, row);
  EXPECT_EQ(header, "terrain,policy,episode,seed,plans,fallback_actions,recoveries,grid_path_actions");
  EXPECT_EQ(row, navigationCsvRow("mud", "heuristic", outcomes[0]));
  std::ifstream episodes(dir + "/mud_episodes.csv");
  std::getline(episodes, header);
  EXPECT_EQ(header, episodeCsvHeader());
  std::filesystem::remove_all(dir);
}

TEST(ObstacleTask, ARandomLayoutIsTheSameForTheSameSeed)
{
  std::unique_ptr<SnakeTask> task = makeTask(runWith("{obstacles: random_static}"));
  task->reset(7);
  const std::vector<Obstacle> first = task->simulator().world().obstacles();
  const double goal_x = task->goalX();
  ASSERT_EQ(first.size(), 6u + 4u);  // six drawn, then the arena's walls
  task->reset(8);
  EXPECT_NE(task->simulator().world().obstacles()[0].x, first[0].x);
  task->reset(7);
  EXPECT_EQ(task->simulator().world().obstacles()[0].x, first[0].x);
  EXPECT_EQ(task->goalX(), goal_x);
  std::unique_ptr<SnakeTask> free_task = makeTask(runWith("{obstacles: none}"));
  free_task->reset(7);
  EXPECT_TRUE(free_task->simulator().world().obstacles().empty());
  EXPECT_FALSE(free_task->info().ranges) << "no sensor without obstacles and with the paper's state";
  // Inside the arena's walls every start has the whole body inside (the tail 0.1 m from the walls at least); a
  // start that the obstacle-free task would take with the body sticking out is redrawn, the others are kept.
  int kept = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed)
  {
    task->reset(seed);
    free_task->reset(seed);
    const std::vector<LinkPose> links = task->simulator().world().linkPoses();
    EXPECT_LE(std::abs(links.back().x), 3.0 - 0.1 + 0.06) << seed;
    EXPECT_LE(std::abs(links.back().y), 2.0 - 0.1 + 0.06) << seed;
    // The point 1.1 m (the body's length) behind the head's centre, as the redraw judges it: one link beyond
    // the last link's centre, along the straight body.
    const std::vector<LinkPose> l = free_task->simulator().world().linkPoses();
    const LinkPose& last = l.back();
    const LinkPose& before = l[l.size() - 2];
    const double end_x = 2 * last.x - before.x, end_y = 2 * last.y - before.y;
    const bool free_inside = std::abs(end_x) <= 2.9 - 1e-6 && std::abs(end_y) <= 1.9 - 1e-6;
    if (free_inside)
    {
      EXPECT_EQ(task->goalX(), free_task->goalX()) << seed;
      ++kept;
    }
  }
  EXPECT_GT(kept, 40);
}

TEST(ObstacleTask, ContactsArePenalisedAndCounted)
{
  RunConfig run = runWith("{obstacles: none, map_start_jitter: 0, map_heading_jitter: 0}");
  std::unique_ptr<SnakeTask> task = makeTask(run);
  task->setObstacleLayout(boxAhead(0.2));
  const TaskConfig& config = task->config();
  task->reset(1);
  int collided = 0;
  for (int i = 0; i < 4; ++i)
  {
    const StepResult r = task->step(static_cast<int>(Gait::RECTILINEAR));
    ASSERT_FALSE(r.failed);
    if (r.collided)
    {
      ++collided;
      EXPECT_NEAR(r.reward, stepReward(task->beta(), config.beta_penalty_scale) - config.collision_penalty, 1e-9);
    }
    else
    {
      EXPECT_NEAR(r.reward, stepReward(task->beta(), config.beta_penalty_scale), 1e-9);
    }
    EXPECT_FALSE(r.terminated);
  }
  EXPECT_GE(collided, 1) << "rectilinear into a box 0.2 m ahead touches it within 4 actions";
  // The evaluator counts them; a box 1.2 m away is not touched in one step.
  HeuristicPolicy heuristic(15.0);
  EvaluationConfig one;
  one.episodes = 1;
  one.max_episode_steps = 4;
  Evaluator evaluator(*task, heuristic, one);
  EXPECT_GE(evaluator.runSeededEpisode(1).collision_steps, 1);
  task->setObstacleLayout(boxAhead(1.2));
  task->reset(1);
  EXPECT_FALSE(task->step(static_cast<int>(Gait::RECTILINEAR)).collided);
}

TEST(ObstacleTask, TerminationOnContactIsAFailureNotTheGoal)
{
  std::unique_ptr<SnakeTask> task =
      makeTask(runWith("{obstacles: none, terminate_on_contact: true, map_start_jitter: 0, map_heading_jitter: 0}"));
  task->setObstacleLayout(boxAhead(0.2));
  HeuristicPolicy heuristic(15.0);
  EvaluationConfig config;
  config.episodes = 1;
  config.max_episode_steps = 10;
  Evaluator evaluator(*task, heuristic, config);
  const EpisodeOutcome outcome = evaluator.runSeededEpisode(1);
  EXPECT_TRUE(outcome.ended_by_contact);
  EXPECT_FALSE(outcome.reached_goal);
  EXPECT_EQ(outcome.collision_steps, 1);
  EXPECT_LT(outcome.steps, 10);
}

TEST(ObstacleTask, TheShippedTaskFilesAreThePapersAndTheObstacleTask)
{
  // config/tasks/<name>.yaml: what the launch files' task:=<name> loads.
  RunSources sources;
  sources.config_dir = kConfigDir;
  sources.override_files = { kConfigDir + "/tasks/paper.yaml" };
  const RunConfig paper = loadRunConfig(sources);
  EXPECT_FALSE(paper.obstacle_layout);
  EXPECT_EQ(paper.task.observation, TaskObservation::PAPER);
  sources.override_files = { kConfigDir + "/tasks/obstacles.yaml" };
  const RunConfig obstacles = loadRunConfig(sources);
  ASSERT_TRUE(obstacles.obstacle_layout);
  EXPECT_EQ(obstacles.obstacle_layout->name, "random_walls_moving");
  EXPECT_EQ(obstacles.task.observation, TaskObservation::OBSTACLES);
  // Its training keeps best.pt by validation: one lucky, nearly empty random layout must not choose it.
  EXPECT_EQ(obstacles.training.model_selection, ModelSelection::VALIDATION);
  EXPECT_EQ(obstacles.training.validation_every, 50);
}

TEST(ObstacleTask, TheArenaIsWalledWithObstaclesOnly)
{
  // A wall 0.1 m thick just outside each edge of the 6 x 4 m arena, meeting at the corners.
  const std::vector<Obstacle> walls = arenaWalls(ArenaBox{ 3.0, 2.0 });
  ASSERT_EQ(walls.size(), 4u);
  EXPECT_DOUBLE_EQ(walls[0].x, -3.05);
  EXPECT_DOUBLE_EQ(walls[0].width, 4.2);
  EXPECT_DOUBLE_EQ(walls[1].y, -2.05);
  EXPECT_DOUBLE_EQ(walls[1].length, 6.0);
  EXPECT_DOUBLE_EQ(walls[2].x, 3.05);
  EXPECT_DOUBLE_EQ(walls[3].y, 2.05);
  // Straight ahead of a snake heading +x at x = 2.0 (its nose at 2.05) the sensor sees the wall's face (x = 3.0).
  // The obstacle observation reads the sensor even in an episode without obstacles.
  RunConfig run = runWith("{obstacles: none, observation: obstacles, map_start_jitter: 0, map_heading_jitter: 0}");
  std::unique_ptr<SnakeTask> task = makeTask(run);
  FixedMap map;
  map.start = StartPose{ 2.0, 0.0, 0.0 };
  map.goal = PlanePoint{ -1.0, 0.0 };
  task->setObstacleLayout(ObstacleLayout{ "empty", "test", map });
  task->reset(1);
  ASSERT_TRUE(task->info().ranges);
  EXPECT_NEAR(task->info().ranges->ranges[60], 0.95, 0.003);
  run.task.arena_walls = false;
  task = makeTask(run);
  task->setObstacleLayout(ObstacleLayout{ "empty", "test", map });
  task->reset(1);
  ASSERT_TRUE(task->info().ranges);
  EXPECT_TRUE(std::isinf(task->info().ranges->ranges[60]));
}

TEST(ObstacleTask, UnknownLayoutsAndBadFilesAreClearErrors)
{
  try
  {
    runWith("{obstacles: wal_gap}");
    FAIL() << "an unknown layout was accepted";
  }
  catch (const ConfigError& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("wal_gap"), std::string::npos) << what;
    EXPECT_NE(what.find("wall_gap"), std::string::npos) << what;  // among the known ones
  }
  RunSources sources;
  sources.config_dir = kConfigDir;
  sources.obstacles_file = "/nonexistent/obstacles.yaml";
  sources.overrides = YAML::Load("task: {obstacles: wall_gap}");
  EXPECT_THROW(loadRunConfig(sources), ConfigError);
  // Without obstacles the layouts file is not read at all.
  sources.overrides = YAML::Load("task: {obstacles: none}");
  EXPECT_NO_THROW(loadRunConfig(sources));
}

}  // namespace
}  // namespace snake_ddqn
