// The output directory of one training run: created, locked against a second trainer, checked, repaired after
// a kill, probed for room, and holding the run's CSV logs. Torch-free: the checkpoint probe is a callback.
#ifndef SNAKE_DDQN_RL_RUN_DIRECTORY_H
#define SNAKE_DDQN_RL_RUN_DIRECTORY_H

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "snake_ddqn/rl/training/training_log.h"

namespace snake_ddqn
{
/// What RunDirectory::open found and repaired.
struct OutputDirReport
{
  std::vector<std::string> removed_temporaries;  ///< half-written checkpoint copies of a killed process
  int episode_rows_dropped = 0;    ///< episodes.csv rows after the resumed checkpoint (or cut off mid-line)
  long long step_rows_dropped = 0; ///< steps.csv rows after the resumed checkpoint (or cut off mid-line)
  int validation_rows_dropped = 0; ///< validation.csv rows after the resumed checkpoint (or cut off mid-line)
};

/// Where a resumed run continues: the rows of the logs beyond it are dropped.
struct ResumePoint
{
  int episode = 0;            ///< episodes finished in the checkpoint
  long long total_steps = 0;  ///< environment steps taken in the checkpoint
};

/// <dir>/latest.pt, best.pt, episodes.csv, steps.csv, validation.csv and .lock (flock, held while this object
/// is open).
class RunDirectory
{
public:
  /// Writes a checkpoint of full size to the path given (throws ConfigError, e.g. CheckpointError, on failure).
  using ProbeWriter = std::function<void(const std::string& path)>;

  explicit RunDirectory(std::string dir);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  /// Creates the directory and locks it (a second trainer on it is refused); refuses one that already holds
  /// a run (latest.pt, best.pt, episodes.csv, steps.csv or validation.csv) unless `resume` is given; removes
  /// temporaries of a killed writer; writes a probe checkpoint with `write_probe` and removes it (an
  /// unwritable directory or a full disk fails here); trims the logs of a resumed run to `resume`; opens the
  /// logs (steps.csv if `step_log`, validation.csv if `validation_log`). Throws ConfigError naming the
  /// directory (the lock is then released). Later calls return the first report.
  OutputDirReport open(const ResumePoint* resume, bool step_log, const ProbeWriter& write_probe,
                       bool validation_log = false);
  bool isOpen() const { return log_ != nullptr; }
  /// The logs (open() first).
  TrainingLog& log() { return *log_; }

  const std::string& dir() const { return dir_; }
  /// <dir>/<name>
  std::string path(const std::string& name) const;

private:
  void prepareLocked(const ResumePoint* resume, bool step_log, const ProbeWriter& write_probe, bool validation_log);

  std::string dir_;
  int lock_fd_ = -1;
  OutputDirReport report_;
  std::unique_ptr<TrainingLog> log_;
};

/// Keeps the header line and the complete rows of CSV file `path` whose first column is at most `limit`;
/// drops the rest (rows after a checkpoint, a row cut off mid-line) and rewrites the file atomically.
/// Returns the rows dropped (0 and no rewrite when nothing is to drop or the file is absent).
long long trimCsv(const std::string& path, double limit);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_RUN_DIRECTORY_H
