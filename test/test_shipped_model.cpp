// The policy files shipped in models/ (test_policy_file: exported from the checkpoints of their trainings, the
// same greedy actions) still load with the current code: best.pt steers by beta as a learned
// policy should and reaches the goal on the paper's task (so evaluate.launch works right after set-up);
// randomised.pt loads for its history observation only and reaches the goal off the paper's terrains;
// obstacles.pt loads for the obstacle observation only and steers around a box between start and goal.
#include <gtest/gtest.h>

#include <sstream>

#include <cmath>

#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "snake_ddqn/sim/snake_config.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/sim/terrain.h"

namespace
{
const std::string kSourceDir = SNAKE_DDQN_SOURCE_DIR;

std::string policyTable(const snake_ddqn::GreedyPolicy& policy)
{
  std::ostringstream out;
  for (int bin = 0; bin < policy.encoder().codeRange(); ++bin)
    out << policy.act(snake_ddqn::Observation(bin));
  return out.str();
}
}  // namespace

TEST(ShippedModel, LoadsWithThePaperNetwork)
{
  const auto policy = snake_ddqn::GreedyPolicy::load(kSourceDir + "/models/best.pt");
  EXPECT_EQ(policy.encoder().rowReplicatedCodes(), snake_ddqn::kStateBins);
  EXPECT_EQ(policy.info().shape.rows, snake_ddqn::kStateRows);
  EXPECT_EQ(policy.info().shape.bins, snake_ddqn::kStateBins);
  EXPECT_EQ(policy.actionCount(), 3);
  EXPECT_EQ(policy.info().kind, snake_ddqn::CheckpointKind::POLICY);  // no training state shipped
}

TEST(ShippedModel, TurnsTowardsTheGoal)
{
  const auto policy = snake_ddqn::GreedyPolicy::load(kSourceDir + "/models/best.pt");
  // beta = theta - yaw > 0: the goal lies to the left, so the left serpentine (action 1); < 0: right (2).
  for (const double beta : { 60.0, 90.0, 135.0 })
    EXPECT_EQ(policy.act(snake_ddqn::Observation(snake_ddqn::betaToBin(beta))), 1) << "beta " << beta << ", policy " << policyTable(policy);
  for (const double beta : { -60.0, -90.0, -135.0 })
    EXPECT_EQ(policy.act(snake_ddqn::Observation(snake_ddqn::betaToBin(beta))), 2) << "beta " << beta << ", policy " << policyTable(policy);
  // With the goal almost straight behind, a turn either way is about as long (170 or 190 deg), and these rarely
  // visited bins are learned either way; the policy must turn, not crawl away from the goal.
  for (const double beta : { 170.0, -170.0 })
    EXPECT_NE(policy.act(snake_ddqn::Observation(snake_ddqn::betaToBin(beta))), 0) << "beta " << beta << ", policy " << policyTable(policy);
}

TEST(ShippedModel, ReachesTheGoalOnMud)
{
  auto policy = snake_ddqn::GreedyPolicy::load(kSourceDir + "/models/best.pt");
  const std::string config = kSourceDir + "/config";
  snake_ddqn::SnakeTask task(snake_ddqn::loadTaskConfig(config + "/task.yaml"),
                             snake_ddqn::loadSnakeConfig(config + "/snake.yaml"),
                             snake_ddqn::loadGaitConfig(config + "/gaits.yaml"),
                             snake_ddqn::TerrainLibrary::load(config + "/terrains.yaml").get("mud"));
  snake_ddqn::EvaluationConfig evaluation;
  evaluation.max_episode_steps = 100;
  snake_ddqn::Evaluator evaluator(task, policy, evaluation);
  int reached = 0;
  for (std::uint64_t seed = 100; seed < 110; ++seed)
  {
    const auto episode = evaluator.runSeededEpisode(seed);
    reached += episode.reached_goal;
    EXPECT_FALSE(episode.failed) << "seed " << seed;
  }
  EXPECT_GE(reached, 9) << "policy " << policyTable(policy);
}

TEST(ShippedModel, TheRandomisedModelLoadsForTheHistoryObservationOnlyAndReachesTheGoalOffThePapersTerrains)
{
  const std::string config = kSourceDir + "/config";
  snake_ddqn::TaskConfig task_config = snake_ddqn::loadTaskConfig(config + "/task.yaml");
  // Trained on the history observation: the paper's is refused (same input shape, other meaning).
  EXPECT_THROW(snake_ddqn::GreedyPolicy::load(kSourceDir + "/models/randomised.pt"), snake_ddqn::CheckpointError);
  task_config.observation = snake_ddqn::TaskObservation::HISTORY;
  auto policy =
      snake_ddqn::GreedyPolicy::load(kSourceDir + "/models/randomised.pt", snake_ddqn::observationEncoder(task_config));
  EXPECT_EQ(policy.info().observation, "history");
  // A floor with little sideways grip and much along-body drag, where the mud-trained model needed twice the
  // heuristic's steps (the sweep's cell friction 0.5, anisotropy_along 0.3, anisotropy_side 0.5).
  snake_ddqn::TerrainConfig terrain = snake_ddqn::TerrainLibrary::load(config + "/terrains.yaml").get("default");
  terrain.friction = 0.5;
  terrain.anisotropy_along = 0.3;
  terrain.anisotropy_side = 0.5;
  snake_ddqn::SnakeTask task(task_config, snake_ddqn::loadSnakeConfig(config + "/snake.yaml"),
                             snake_ddqn::loadGaitConfig(config + "/gaits.yaml"), terrain);
  snake_ddqn::EvaluationConfig evaluation;
  evaluation.max_episode_steps = 100;
  snake_ddqn::Evaluator evaluator(task, policy, evaluation);
  int reached = 0;
  for (std::uint64_t seed = 100; seed < 106; ++seed)
    reached += evaluator.runSeededEpisode(seed).reached_goal;
  EXPECT_GE(reached, 5);
}

TEST(ShippedModel, TheObstacleModelSteersAroundABoxBetweenStartAndGoal)
{
  const std::string config = kSourceDir + "/config";
  snake_ddqn::RunSources sources;
  sources.config_dir = config;
  sources.terrain = "default";
  sources.override_files = { config + "/tasks/obstacles.yaml" };
  const snake_ddqn::RunConfig run = snake_ddqn::loadRunConfig(sources);
  std::unique_ptr<snake_ddqn::SnakeTask> task = snake_ddqn::makeTask(run);
  EXPECT_THROW(snake_ddqn::GreedyPolicy::load(kSourceDir + "/models/obstacles.pt"), snake_ddqn::CheckpointError);
  auto policy = snake_ddqn::loadGreedyPolicy(kSourceDir + "/models/obstacles.pt", task->encoder(), task->actionCount(),
                                              task->sensingRecord());
  EXPECT_EQ(policy.info().observation, "obstacles");
  // A box 0.4 m deep and 1.0 m wide halfway on the straight line from the start to a goal 3.6 m ahead.
  snake_ddqn::FixedMap map;
  map.start = snake_ddqn::StartPose{ -1.8, 0.0, 0.0 };
  map.goal = snake_ddqn::PlanePoint{ 1.8, 0.0 };
  snake_ddqn::Obstacle box;
  box.x = 0.0;
  box.length = 0.4;
  box.width = 1.0;
  map.obstacles = { box };
  task->setObstacleLayout(snake_ddqn::ObstacleLayout{ "box_between", "test", map });
  snake_ddqn::EvaluationConfig evaluation;
  evaluation.max_episode_steps = 100;
  snake_ddqn::Evaluator evaluator(*task, policy, evaluation);
  snake_ddqn::HeuristicPolicy heuristic(snake_ddqn::HeuristicPolicy::kDefaultThresholdDeg);
  snake_ddqn::Evaluator heuristic_evaluator(*task, heuristic, evaluation);
  // The goal is reached only around the box (it cannot be pushed); the learned policy touches it less often
  // than the heuristic, which heads straight into it, on the same episodes.
  int reached = 0, collisions = 0, heuristic_collisions = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
  {
    const snake_ddqn::EpisodeOutcome learned = evaluator.runSeededEpisode(seed);
    reached += learned.reached_goal;
    collisions += learned.collision_steps;
    heuristic_collisions += heuristic_evaluator.runSeededEpisode(seed).collision_steps;
  }
  EXPECT_GE(reached, 4);
  EXPECT_LT(collisions, heuristic_collisions);
}
