// The goal detector of a run's task: the learned one (libtorch) is installed here, in the agent layer, because
// the task below it may not include libtorch; the colour one is the task's own default.
#ifndef SNAKE_DDQN_AGENT_PERCEPTION_TASK_GOAL_DETECTOR_H
#define SNAKE_DDQN_AGENT_PERCEPTION_TASK_GOAL_DETECTOR_H

#include <initializer_list>
#include <string>

#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/training/run_config.h"

namespace snake_ddqn
{
/// The weights file task.camera_sensing.detector_weights names: "" = <config_dir>/../models/goal_detector.pt
/// (the package's, in the source tree and in an install alike).
std::string goalDetectorWeightsPath(const RunConfig& run);

/// With goal_sensing camera and camera_sensing.detector learned, loads the learned detector's weights once and
/// sets that detector on every task of `tasks` (null entries skipped: a run without validation episodes has no
/// validation task); otherwise leaves the tasks' (the colour detector). Throws ConfigError naming the key and the
/// file when the weights cannot be read or are for another image size than run.camera's.
void installGoalDetector(const RunConfig& run, std::initializer_list<SnakeTask*> tasks);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_AGENT_PERCEPTION_TASK_GOAL_DETECTOR_H
