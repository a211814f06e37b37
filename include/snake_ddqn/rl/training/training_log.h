// The records of a training run, one per environment step and one per episode, and the CSV logs that hold
// them (steps.csv, episodes.csv). Torch-free.
#ifndef SNAKE_DDQN_RL_TRAINING_LOG_H
#define SNAKE_DDQN_RL_TRAINING_LOG_H

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "snake_ddqn/common/csv_log.h"

namespace snake_ddqn
{
/// One environment step of training (also one row of steps.csv).
struct StepRecord
{
  long long step = 0;     ///< environment steps so far, including this one (1-based)
  int episode = 0;        ///< the episode this step belongs to (1-based)
  int action = 0;         ///< gait index taken
  double reward = 0.0;    ///< reward of this step (Eq. 12)
  double epsilon = 0.0;   ///< exploration rate used to pick this action
  double loss = 0.0;      ///< TD loss of this step's gradient step; NaN when no gradient step ran (warm-up)
  double max_q = 0.0;     ///< max_a Q(s, a) of the online net at the state the action was taken in
};

/// One finished training episode (also one row of episodes.csv).
struct EpisodeRecord
{
  int episode = 0;              ///< episodes finished so far, including this one (1-based)
  long long total_steps = 0;    ///< environment steps so far
  double epsilon = 0.0;         ///< exploration rate after this episode (for the next step)
  double reward = 0.0;          ///< sum of the rewards of this episode
  int steps = 0;                ///< steps of this episode
  bool reached_goal = false;    ///< ended "terminated" (head within goal_radius of the goal)
  bool truncated = false;       ///< ended by the step limit (or by a stop request, see `interrupted`)
  bool failed = false;          ///< ended because the simulation blew up (or gave a non-finite reward)
  int failed_episodes = 0;      ///< episodes so far, over resumes, that ended `failed`
  bool interrupted = false;     ///< cut short by the should_stop callback of Trainer::run
  double mean_loss = 0.0;       ///< mean TD loss of this episode's gradient steps; NaN if none ran
  double mean_max_q = 0.0;      ///< mean over the episode's steps of max_a Q(s, a) of the online net
  double wall_time = 0.0;       ///< wall-clock time of this episode [s]
  double sim_time = 0.0;        ///< simulated time of this episode (EnvironmentInfo::sim_time, else 0) [s]
  double total_wall_time = 0.0; ///< wall-clock time of training so far, over resumes [s]
  double total_sim_time = 0.0;  ///< simulated time of training so far, over resumes [s]
  double rolling_mean_reward = 0.0;  ///< over the last `rolling_window` episodes (fewer at the start)
  double rolling_mean_steps = 0.0;   ///< over the last `rolling_window` episodes
  int rolling_window = 0;            ///< episodes in the rolling means
  bool new_best = false;        ///< this episode's reward is the highest so far: best.pt was written
  bool target_synced = false;   ///< the target net was copied from the online net after this episode
  int collision_steps = 0;      ///< steps in which a link touched an obstacle
  bool ended_by_contact = false;  ///< ended by a contact (TaskConfig::terminate_on_contact), not the goal
  /// The episode's ground (EnvironmentInfo::terrain): terrainParameterValues(), empty when the environment
  /// has none. Drawn per episode with a terrain randomisation.
  std::vector<double> terrain_parameters;
};

/// One validation of the online net (TrainingConfig::model_selection VALIDATION; one row of validation.csv).
struct ValidationRecord
{
  int episode = 0;              ///< training episodes finished when it ran
  long long total_steps = 0;    ///< training environment steps so far
  int episodes = 0;             ///< greedy validation episodes run
  int successes = 0;            ///< of those, episodes that reached the goal
  double mean_reward = 0.0;     ///< mean reward of the validation episodes (the selection's measure)
  double mean_steps = 0.0;      ///< mean steps of the validation episodes
  bool new_best = false;        ///< the highest mean reward so far: best.pt was written
  double wall_time = 0.0;       ///< wall-clock time of the validation [s]
};

/// One CSV column of a record type: its name and how a record gives its value.
template <class Record>
struct LogColumn
{
  std::string name;
  std::function<double(const Record&)> value;
};

/// The columns of steps.csv and episodes.csv, in file order. episodes.csv ends with one column per terrain
/// parameter, terrain_<parameter> (terrainParameterNames(); NaN without a terrain).
const std::vector<LogColumn<StepRecord>>& stepLogColumns();
const std::vector<LogColumn<EpisodeRecord>>& episodeLogColumns();
const std::vector<LogColumn<ValidationRecord>>& validationLogColumns();

/// The names of `columns`, in order (a CSV header).
template <class Record>
std::vector<std::string> columnNames(const std::vector<LogColumn<Record>>& columns)
{
  std::vector<std::string> names;
  for (const LogColumn<Record>& c : columns)
    names.emplace_back(c.name);
  return names;
}

/// Appends records to <dir>/episodes.csv, if `step_log` <dir>/steps.csv and if `validation_log`
/// <dir>/validation.csv (CsvLog: a header when new, full-precision numbers, NaN as "nan").
class TrainingLog
{
public:
  /// Throws std::runtime_error naming the file when one cannot be opened.
  TrainingLog(const std::string& dir, bool step_log, bool validation_log = false);

  /// One steps.csv row (nothing without a step log).
  void write(const StepRecord& record);
  /// One episodes.csv row.
  void write(const EpisodeRecord& record);
  /// One validation.csv row (nothing without a validation log).
  void write(const ValidationRecord& record);
  /// Hands the rows to the kernel (they survive a kill); with `durable`, to the disk too (fsync). Throws
  /// std::runtime_error naming the file when a write failed.
  void flush(bool durable);

private:
  std::unique_ptr<CsvLog> episodes_, steps_, validation_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_TRAINING_LOG_H
