// Where the observation's goal bearing comes from: a header of its own, so that the environment interface
// (environment.h) names it without the task's whole configuration.
#ifndef SNAKE_DDQN_RL_TASK_GOAL_SENSING_H
#define SNAKE_DDQN_RL_TASK_GOAL_SENSING_H

namespace snake_ddqn
{
/// Where the observation's beta comes from (TaskConfig::goal_sensing).
enum class GoalSensing
{
  SIMULATOR,  ///< the paper's: Eq. 8 from the simulator's exact head pose and goal
  CAMERA,     ///< the goal detector's bearing in the frame taken after each action (snake_task.h)
};
/// "simulator", "camera" (defined with the task's configuration, task_config.cpp)
const char* goalSensingName(GoalSensing sensing);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_TASK_GOAL_SENSING_H
