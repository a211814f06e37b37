#include "snake_ddqn/agent/training_state.h"

#include <torch/torch.h>

#include <cstdint>
#include <limits>

#include "snake_ddqn/agent/checkpoint_io.h"

namespace snake_ddqn
{
namespace
{
enum Presence : bool
{
  OPTIONAL = false,
  REQUIRED = true
};

/// The keys of the meta section in the order they are written: visit(key, member, presence) for each.
template <class State, class Visit>
void forEachKey(State& s, Visit&& visit)
{
  visit("episode", s.episode, REQUIRED);
  visit("total_steps", s.total_steps, REQUIRED);
  visit("gradient_steps", s.gradient_steps, REQUIRED);
  visit("epsilon", s.epsilon, REQUIRED);
  visit("best_reward", s.best_reward, REQUIRED);
  visit("last_episode_reward", s.last_episode_reward, REQUIRED);
  visit("total_wall_time", s.total_wall_time, REQUIRED);
  visit("total_sim_time", s.total_sim_time, REQUIRED);
  visit("replay_size", s.replay_size, REQUIRED);
  visit("failed_episodes", s.failed_episodes, OPTIONAL);    // absent in checkpoints written before it was counted
  visit("replay_next_slot", s.replay_next_slot, OPTIONAL);  // absent before the slot layout was stored
  visit("config_yaml", s.config_yaml, REQUIRED);
  visit("observation", s.observation, OPTIONAL);  // absent before other observations than the paper's
  visit("best_validation_reward", s.best_validation_reward, OPTIONAL);  // absent before model selection by validation
  visit("best_validation_episode", s.best_validation_episode, OPTIONAL);
  visit("sensing", s.sensing, OPTIONAL);  // absent before the sensing was recorded
}

c10::IValue toValue(int v)
{
  return c10::IValue(static_cast<int64_t>(v));
}
c10::IValue toValue(long long v)
{
  return c10::IValue(static_cast<int64_t>(v));
}
c10::IValue toValue(double v)
{
  return c10::IValue(v);
}
c10::IValue toValue(const std::string& v)
{
  return c10::IValue(v);
}

void readKey(torch::serialize::InputArchive& meta, const char* key, long long& out, Presence presence,
             const std::string& path)
{
  c10::IValue v;
  if (presence == REQUIRED)
    out = checkpointInt(meta, key, path);
  else if (meta.try_read(key, v) && v.isInt())
    out = v.toInt();
}
void readKey(torch::serialize::InputArchive& meta, const char* key, int& out, Presence presence,
             const std::string& path)
{
  long long wide = out;
  readKey(meta, key, wide, presence, path);
  if (wide < std::numeric_limits<int>::min() || wide > std::numeric_limits<int>::max())
    throw CheckpointError(path + ": the checkpoint's counters are invalid");
  out = static_cast<int>(wide);
}
void readKey(torch::serialize::InputArchive& meta, const char* key, double& out, Presence presence,
             const std::string& path)
{
  c10::IValue v;
  if (presence == REQUIRED)
    out = checkpointDouble(meta, key, path);
  else if (meta.try_read(key, v))
  {
    if (!v.isDouble())
      throw CheckpointError(path + ": the checkpoint's '" + key + "' is not a number");
    out = v.toDouble();
  }
}
void readKey(torch::serialize::InputArchive& meta, const char* key, std::string& out, Presence presence,
             const std::string& path)
{
  c10::IValue v;
  if (presence == REQUIRED)
    out = checkpointString(meta, key, path);
  else if (meta.try_read(key, v))
  {
    if (!v.isString())
      throw CheckpointError(path + ": the checkpoint's '" + key + "' is not a string");
    out = v.toStringRef();
  }
}
}  // namespace

void writeTrainingState(const TrainingState& state, torch::serialize::OutputArchive& meta)
{
  forEachKey(state, [&meta](const char* key, const auto& value, Presence) { meta.write(key, toValue(value)); });
}

TrainingState readTrainingState(torch::serialize::InputArchive& meta, const std::string& path)
{
  TrainingState state;
  forEachKey(state, [&](const char* key, auto& value, Presence presence) { readKey(meta, key, value, presence, path); });
  if (state.episode < 0 || state.total_steps < 0 || state.gradient_steps < 0 || state.failed_episodes < 0 ||
      state.failed_episodes > state.episode || state.best_validation_episode < 0 ||
      state.best_validation_episode > state.episode)
    throw CheckpointError(path + ": the checkpoint's counters are invalid");
  return state;
}

}  // namespace snake_ddqn
