// A terrain sweep: policies evaluated on a grid of terrains made from the contact parameters the gaits depend
// on (config/sweep.yaml), every cell with the same episodes (starts and goals) for every policy.
#ifndef SNAKE_DDQN_RL_TERRAIN_SWEEP_H
#define SNAKE_DDQN_RL_TERRAIN_SWEEP_H

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/rl/task/task_config.h"
#include "snake_ddqn/sim/snake_config.h"
#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
/// One axis of the grid: a contact parameter of TerrainConfig (terrains.yaml's key) and its values.
struct SweepAxis
{
  std::string parameter;
  std::vector<double> values;
};

/// config/sweep.yaml.
struct SweepConfig
{
  std::string base_terrain = "default";  ///< every parameter no axis names comes from this terrain
  std::vector<SweepAxis> axes;           ///< in file order; the grid is every combination, the last axis fastest
  int episodes = 50;                     ///< per cell and policy
  std::uint64_t seed = 2021;             ///< episode i of every cell and policy resets with episodeSeed(seed, i)
};

/// Reads a sweep file's mapping; throws ConfigError naming the key, the value and what was expected (an axis
/// that is not a terrain parameter, an empty or repeated axis, a grid of more than 10,000 cells).
SweepConfig sweepConfigFromYaml(const YAML::Node& root, const std::string& source);
SweepConfig loadSweepConfig(const std::string& path);
YAML::Node sweepConfigToYaml(const SweepConfig& config);

/// One terrain of the grid.
struct SweepCell
{
  int index = 0;               ///< 0-based, the last axis fastest
  std::vector<double> values;  ///< one per axis
  TerrainConfig terrain;       ///< `base` with the axes' values; named "cell_<index>"
};

/// Every cell of the grid. Each cell's terrain goes through the terrains file's validation, so a value out of
/// a parameter's range is a ConfigError naming the cell, the parameter and the range.
std::vector<SweepCell> sweepCells(const SweepConfig& config, const TerrainConfig& base);

/// A policy to evaluate: its name and how to make one instance of it per worker (a policy need not be
/// thread-safe).
struct SweepPolicy
{
  std::string name;
  std::function<std::unique_ptr<Policy>()> make;
};

/// The evaluation of one policy on one cell.
struct SweepResult
{
  int cell = 0;
  std::string policy;
  EvaluationSummary summary;
};

/// Evaluates every policy on every cell (config.episodes episodes of the paper's task each, truncated after
/// max_episode_steps) on `threads` worker threads. The results do not depend on `threads`: each (cell,
/// policy) runs on its own environment from the same episode seeds. Ordered by cell, then policy.
std::vector<SweepResult> runSweep(const SweepConfig& config, const std::vector<SweepCell>& cells,
                                  const std::vector<SweepPolicy>& policies, const TaskConfig& task,
                                  const SnakeConfig& snake, const GaitConfig& gaits, int max_episode_steps,
                                  int threads);

/// sweep.csv: cell, one column per axis (its parameter name), policy, episodes, successes, failures,
/// efficiency, mean_reward, mean_steps, mean_success_steps.
std::string sweepCsvHeader(const SweepConfig& config);
std::string sweepCsvRow(const SweepCell& cell, const SweepResult& result);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_TERRAIN_SWEEP_H
