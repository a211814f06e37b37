#include "snake_ddqn/agent/perception/task_goal_detector.h"

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "snake_ddqn/agent/perception/learned_goal_detector.h"
#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
std::string goalDetectorWeightsPath(const RunConfig& run)
{
  if (!run.task.camera_sensing.detector_weights.empty())
    return run.task.camera_sensing.detector_weights;
  return (std::filesystem::path(run.config_dir).parent_path() / "models" / "goal_detector.pt").string();
}

void installGoalDetector(const RunConfig& run, std::initializer_list<SnakeTask*> tasks)
{
  if (run.task.goal_sensing != GoalSensing::CAMERA || run.task.camera_sensing.detector != GoalDetectorKind::LEARNED)
    return;
  const std::string path = goalDetectorWeightsPath(run);
  const std::string key = "task: camera_sensing: key 'detector_weights': value '" + path + "' is invalid: ";
  std::shared_ptr<const LearnedGoalDetector> detector;
  try
  {
    detector = std::make_shared<const LearnedGoalDetector>(LearnedGoalDetector::load(path));
  }
  catch (const std::exception& e)
  {
    throw ConfigError(key + "expected the learned detector's weights (" + e.what() + ")");
  }
  if (detector->width() != run.camera.width || detector->height() != run.camera.height)
    throw ConfigError(key + "expected weights for the camera's " + std::to_string(run.camera.width) + " x " +
                      std::to_string(run.camera.height) + " px images; they are for " +
                      std::to_string(detector->width()) + " x " + std::to_string(detector->height()) + " px");
  for (SnakeTask* task : tasks)
    if (task)
      task->setGoalDetector(detector);
}

}  // namespace snake_ddqn
