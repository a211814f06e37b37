#include "snake_ddqn/rl/terrain/terrain_sweep.h"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cstdio>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "snake_ddqn/common/config_fields.h"
#include "snake_ddqn/rl/task/snake_task.h"

namespace snake_ddqn
{
namespace
{
constexpr std::size_t kMaxCells = 10000;

const FieldTable<SweepConfig>& sweepFields()
{
  using S = SweepConfig;
  static const FieldTable<S> table = {
    field("base_terrain", &S::base_terrain, "the terrain every parameter no axis names comes from"),
    field("episodes", &S::episodes, 1, 1000000, "", "per cell and policy"),
    field("seed", &S::seed, 0, LLONG_MAX, "", "episode i resets with episodeSeed(seed, i) in every cell"),
  };
  return table;
}

std::string number(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}
}  // namespace

SweepConfig sweepConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  SweepConfig config;
  ConfigReader top(root, source);
  readFields(top, sweepFields(), config);
  ConfigReader axes = top.child("axes");
  std::size_t cells = 1;
  for (const std::string& parameter : axes.keys())
  {
    requireTerrainParameter(parameter, axes.context());
    SweepAxis axis{ parameter, axes.getDoubleList(parameter, {}, -1e12, 1e12) };
    if (axis.values.empty())
      axes.fail(parameter, "[]", "a list of at least one value");
    for (std::size_t i = 0; i < axis.values.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (axis.values[i] == axis.values[j])
          axes.fail(parameter, number(axis.values[i]), "each value once");
    cells *= axis.values.size();
    if (cells > kMaxCells)
      axes.fail(parameter, std::to_string(axis.values.size()) + " values",
                "a grid of at most " + std::to_string(kMaxCells) + " cells");
    config.axes.push_back(std::move(axis));
  }
  if (config.axes.empty())
    throw ConfigError(source + ": key 'axes': no axis given: expected a mapping of terrain parameters to lists of "
                               "values, e.g. {friction: [0.2, 0.5, 0.8]}");
  top.finish();
  return config;
}

SweepConfig loadSweepConfig(const std::string& path)
{
  return sweepConfigFromYaml(loadYamlFile(path), path);
}

YAML::Node sweepConfigToYaml(const SweepConfig& config)
{
  YAML::Node node = fieldsToYaml(sweepFields(), config);
  YAML::Node axes(YAML::NodeType::Map);
  for (const SweepAxis& axis : config.axes)
  {
    YAML::Node values(YAML::NodeType::Sequence);
    for (double v : axis.values)
      values.push_back(doubleToYamlText(v));
    axes[axis.parameter] = values;
  }
  node["axes"] = axes;
  return node;
}

std::vector<SweepCell> sweepCells(const SweepConfig& config, const TerrainConfig& base)
{
  std::size_t count = 1;
  for (const SweepAxis& axis : config.axes)
    count *= axis.values.size();
  std::vector<SweepCell> cells;
  cells.reserve(count);
  for (std::size_t index = 0; index < count; ++index)
  {
    SweepCell cell;
    cell.index = static_cast<int>(index);
    std::size_t rest = index;
    cell.values.resize(config.axes.size());
    for (std::size_t a = config.axes.size(); a-- > 0;)  // the last axis fastest
    {
      cell.values[a] = config.axes[a].values[rest % config.axes[a].values.size()];
      rest /= config.axes[a].values.size();
    }
    cell.terrain = base;
    cell.terrain.name = "cell_" + std::to_string(index);
    std::string description;
    for (std::size_t a = 0; a < config.axes.size(); ++a)
    {
      setTerrainParameter(cell.terrain, config.axes[a].parameter, cell.values[a]);
      description += (a ? ", " : "") + config.axes[a].parameter + " " + number(cell.values[a]);
    }
    // The same ranges and checks as a terrains file's entry.
    validateTerrain(cell.terrain, "sweep cell " + std::to_string(index) + " (" + description + ", the rest from terrain '" +
                                      base.name + "')");
    cells.push_back(std::move(cell));
  }
  return cells;
}

std::vector<SweepResult> runSweep(const SweepConfig& config, const std::vector<SweepCell>& cells,
                                  const std::vector<SweepPolicy>& policies, const TaskConfig& task,
                                  const SnakeConfig& snake, const GaitConfig& gaits, int max_episode_steps,
                                  int threads)
{
  EvaluationConfig evaluation;
  evaluation.episodes = config.episodes;
  evaluation.seed = config.seed;
  evaluation.max_episode_steps = max_episode_steps;
  const std::size_t jobs = cells.size() * policies.size();
  std::vector<SweepResult> results(jobs);
  std::atomic<std::size_t> next{ 0 };
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (std::size_t job = next++; job < jobs; job = next++)
    {
      try
      {
        const SweepCell& cell = cells[job / policies.size()];
        const SweepPolicy& spec = policies[job % policies.size()];
        SnakeTask environment(task, snake, gaits, cell.terrain);
        const std::unique_ptr<Policy> policy = spec.make();
        Evaluator evaluator(environment, *policy, evaluation);
        results[job] = SweepResult{ cell.index, spec.name, summarize(evaluator.run()) };
      }
      catch (...)
      {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure)
          failure = std::current_exception();
        next = jobs;  // the others stop after their current job
      }
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < std::max(1, threads); ++t)
    workers.emplace_back(work);
  work();
  for (std::thread& worker : workers)
    worker.join();
  if (failure)
    std::rethrow_exception(failure);
  return results;
}

std::string sweepCsvHeader(const SweepConfig& config)
{
  std::string header = "cell";
  for (const SweepAxis& axis : config.axes)
    header += "," + axis.parameter;
  return header + ",policy,episodes,successes,failures,efficiency,mean_reward,mean_steps,mean_success_steps";
}

std::string sweepCsvRow(const SweepCell& cell, const SweepResult& result)
{
  std::string row = std::to_string(cell.index);
  for (double v : cell.values)
    row += "," + doubleToYamlText(v);
  const EvaluationSummary& s = result.summary;
  char numbers[256];
  std::snprintf(numbers, sizeof numbers, ",%d,%d,%d,%.4f,%.4f,%.4f,%.4f", s.episodes, s.successes, s.failures,
                s.efficiency, s.mean_reward, s.mean_steps, s.mean_success_steps);
  return row + "," + result.policy + numbers;
}

}  // namespace snake_ddqn
