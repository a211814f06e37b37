#include "snake_ddqn/agent/speculative_stepper.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "snake_ddqn/agent/ddqn_agent.h"

namespace snake_ddqn
{
namespace
{
/// Runs Environment::step on a thread of its own, one call at a time. start() and wait() are called from
/// one thread only.
class StepThread
{
public:
  explicit StepThread(Environment& env) : env_(env), thread_([this] { loop(); }) {}
  ~StepThread()
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  StepThread(const StepThread&) = delete;
  StepThread& operator=(const StepThread&) = delete;

  void start(int action)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      action_ = action;
      job_ = Job::REQUESTED;
    }
    started_ = true;
    wake_.notify_all();
  }
  bool started() const { return started_; }
  /// The result of the step started last; rethrows what env.step threw.
  StepResult wait()
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return job_ == Job::DONE; });
    job_ = Job::NONE;
    started_ = false;
    if (error_)
    {
      std::exception_ptr error = error_;
      error_ = nullptr;
      std::rethrow_exception(error);
    }
    return result_;
  }

private:
  enum class Job
  {
    NONE,
    REQUESTED,
    DONE
  };
  void loop()
  {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;)
    {
      wake_.wait(lock, [this] { return quit_ || job_ == Job::REQUESTED; });
      if (quit_)
        return;
      const int action = action_;
      lock.unlock();
      StepResult result;
      std::exception_ptr error;
      try
      {
        result = env_.step(action);
      }
      catch (...)
      {
        error = std::current_exception();
      }
      lock.lock();
      result_ = result;
      error_ = error;
      job_ = Job::DONE;
      done_.notify_all();
    }
  }

  Environment& env_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  Job job_ = Job::NONE;
  bool quit_ = false;
  bool started_ = false;  // owner thread only
  int action_ = 0;
  StepResult result_;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once every other member exists
};

/// Waits for a step still running when learning leaves by an exception (the environment must be idle
/// before anyone touches it again).
struct StepThreadDrain
{
  StepThread& step_thread;
  ~StepThreadDrain()
  {
    if (!step_thread.started())
      return;
    try
    {
      step_thread.wait();
    }
    catch (...)
    {
    }
  }
};

class SpeculativeStepper : public Stepper
{
public:
  SpeculativeStepper(Environment& env, DdqnAgent& agent, std::mt19937_64& explore_rng)
    : env_(env), agent_(agent), explore_rng_(explore_rng)
    , step_thread_(env)
  {
  }

  Observation reset(std::uint64_t seed) override
  {
    pending_ = false;  // a step an interrupt left unused is not part of any episode
    episode_seed_ = seed;
    episode_actions_.clear();
    return env_.reset(seed);
  }

  ActionChoice choose(const Observation& state, double epsilon) override
  {
    if (pending_)
    {
      explore_rng_ = next_explore_rng_;  // the draws the sequential loop makes here
      return next_choice_;
    }
    ActionChoice c;
    c.epsilon = epsilon;
    c.action = agent_.act(state, epsilon, explore_rng_, &c.max_q);
    return c;
  }

  StepResult step(int action) override
  {
    episode_actions_.push_back(action);
    if (!pending_)
      return env_.step(action);
    pending_ = false;
    return next_result_;
  }

  void learn(const std::function<void()>& learn, bool episode_goes_on, const Observation& next_state,
             double next_epsilon) override
  {
    if (!episode_goes_on)
    {
      learn();
      return;
    }
    // The next step's exploration draws, adopted by choose() only if the episode goes on.
    next_explore_rng_ = explore_rng_;
    const int random_action = agent_.drawExploration(next_epsilon, next_explore_rng_);
    const int speculative_action = random_action >= 0 ? random_action : agent_.greedyAction(next_state);
    sim_time_before_speculation_ = env_.info().sim_time.value_or(0.0);
    {
      const StepThreadDrain drain{ step_thread_ };
      step_thread_.start(speculative_action);
      ++stats_.early_steps;
      learn();
      // The choice the sequential loop makes next, with the weights after this step's gradient steps.
      next_choice_.epsilon = next_epsilon;
      const int greedy = agent_.greedyAction(next_state, &next_choice_.max_q);
      next_choice_.action = random_action >= 0 ? random_action : greedy;
      next_result_ = step_thread_.wait();
    }
    if (next_choice_.action != speculative_action)
    {
      ++stats_.redone_steps;
      env_.reset(episode_seed_);
      for (const int taken : episode_actions_)
        env_.step(taken);
      next_result_ = env_.step(next_choice_.action);
    }
    pending_ = true;
  }

  double simTime() const override
  {
    if (pending_)
      return sim_time_before_speculation_;  // the next step ran already: it is not part of the episode yet
    return env_.info().sim_time.value_or(0.0);
  }

private:
  Environment& env_;
  DdqnAgent& agent_;
  std::mt19937_64& explore_rng_;
  std::uint64_t episode_seed_ = 0;
  std::vector<int> episode_actions_;  ///< actions taken in the running episode (to replay it)
  bool pending_ = false;              ///< the next step ran already: next_choice_, next_result_
  ActionChoice next_choice_;
  StepResult next_result_;
  std::mt19937_64 next_explore_rng_;
  double sim_time_before_speculation_ = 0.0;  ///< [s]
  StepThread step_thread_;  // last: its thread stops before the members it uses go
};
}  // namespace

std::unique_ptr<Stepper> makeSpeculativeStepper(Environment& env, DdqnAgent& agent, std::mt19937_64& explore_rng)
{
  return std::make_unique<SpeculativeStepper>(env, agent, explore_rng);
}

}  // namespace snake_ddqn
