#include "snake_ddqn/rl/training/training_log.h"

#include <filesystem>
#include <limits>
#include <stdexcept>

#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
namespace
{
double count(long long n)
{
  return static_cast<double>(n);
}

/// The largest column count of a log (a row is built on the stack).
constexpr std::size_t kMaxColumns = 32;

template <class Record>
void writeRow(CsvLog& log, const std::vector<LogColumn<Record>>& columns, const Record& record)
{
  double row[kMaxColumns];
  for (std::size_t i = 0; i < columns.size(); ++i)
    row[i] = columns[i].value(record);
  log.row(row, columns.size());
}

std::vector<LogColumn<EpisodeRecord>> makeEpisodeLogColumns()
{
  using R = EpisodeRecord;
  std::vector<LogColumn<R>> columns = {
    { "episode", [](const R& r) { return count(r.episode); } },
    { "total_steps", [](const R& r) { return count(r.total_steps); } },
    { "epsilon", [](const R& r) { return r.epsilon; } },
    { "reward", [](const R& r) { return r.reward; } },
    { "steps", [](const R& r) { return count(r.steps); } },
    { "reached_goal", [](const R& r) { return count(r.reached_goal); } },
    { "truncated", [](const R& r) { return count(r.truncated); } },
    { "failed", [](const R& r) { return count(r.failed); } },
    { "mean_loss", [](const R& r) { return r.mean_loss; } },
    { "mean_max_q", [](const R& r) { return r.mean_max_q; } },
    { "wall_time", [](const R& r) { return r.wall_time; } },
    { "sim_time", [](const R& r) { return r.sim_time; } },
    { "collision_steps", [](const R& r) { return count(r.collision_steps); } },
  };
  const std::vector<std::string>& parameters = terrainParameterNames();
  for (std::size_t i = 0; i < parameters.size(); ++i)
    columns.push_back({ "terrain_" + parameters[i], [i](const R& r) {
                         return i < r.terrain_parameters.size() ? r.terrain_parameters[i]
                                                                : std::numeric_limits<double>::quiet_NaN();
                       } });
  if (columns.size() > kMaxColumns)
    throw std::logic_error("episodes.csv: more columns than kMaxColumns");
  return columns;
}
}  // namespace

const std::vector<LogColumn<StepRecord>>& stepLogColumns()
{
  using R = StepRecord;
  static const std::vector<LogColumn<R>> columns = {
    { "step", [](const R& r) { return count(r.step); } },
    { "episode", [](const R& r) { return count(r.episode); } },
    { "action", [](const R& r) { return count(r.action); } },
    { "reward", [](const R& r) { return r.reward; } },
    { "epsilon", [](const R& r) { return r.epsilon; } },
    { "loss", [](const R& r) { return r.loss; } },
    { "max_q", [](const R& r) { return r.max_q; } },
  };
  return columns;
}

const std::vector<LogColumn<EpisodeRecord>>& episodeLogColumns()
{
  static const std::vector<LogColumn<EpisodeRecord>> columns = makeEpisodeLogColumns();
  return columns;
}

const std::vector<LogColumn<ValidationRecord>>& validationLogColumns()
{
  using R = ValidationRecord;
  static const std::vector<LogColumn<R>> columns = {
    { "episode", [](const R& r) { return count(r.episode); } },
    { "total_steps", [](const R& r) { return count(r.total_steps); } },
    { "episodes", [](const R& r) { return count(r.episodes); } },
    { "successes", [](const R& r) { return count(r.successes); } },
    { "mean_reward", [](const R& r) { return r.mean_reward; } },
    { "mean_steps", [](const R& r) { return r.mean_steps; } },
    { "new_best", [](const R& r) { return count(r.new_best); } },
    { "wall_time", [](const R& r) { return r.wall_time; } },
  };
  return columns;
}

TrainingLog::TrainingLog(const std::string& dir, bool step_log, bool validation_log)
{
  const std::filesystem::path d(dir);
  episodes_ = std::make_unique<CsvLog>((d / "episodes.csv").string(), columnNames(episodeLogColumns()));
  if (step_log)
    steps_ = std::make_unique<CsvLog>((d / "steps.csv").string(), columnNames(stepLogColumns()));
  if (validation_log)
    validation_ = std::make_unique<CsvLog>((d / "validation.csv").string(), columnNames(validationLogColumns()));
}

void TrainingLog::write(const StepRecord& record)
{
  if (steps_)
    writeRow(*steps_, stepLogColumns(), record);
}

void TrainingLog::write(const EpisodeRecord& record)
{
  writeRow(*episodes_, episodeLogColumns(), record);
}

void TrainingLog::write(const ValidationRecord& record)
{
  if (validation_)
    writeRow(*validation_, validationLogColumns(), record);
}

void TrainingLog::flush(bool durable)
{
  for (CsvLog* log : { episodes_.get(), steps_.get(), validation_.get() })
  {
    if (!log)
      continue;
    if (durable)
      log->sync();
    else
      log->flush();
  }
}

}  // namespace snake_ddqn
