// The training loop: Double DQN with experience replay (the paper's algorithm), episode by episode. The run
// directory is RunDirectory's, the checkpoint trainer_checkpoint.cpp's, the way steps are taken a Stepper's.
#include "snake_ddqn/agent/trainer.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>

#include "snake_ddqn/agent/torch_threads.h"
#include "snake_ddqn/common/random_utils.h"
#include "snake_ddqn/rl/task/evaluator.h"
#include "snake_ddqn/common/atomic_file.h"
#include "trainer_impl.h"

namespace snake_ddqn
{
namespace
{
// Generator streams derived from the one configured seed.
constexpr std::uint64_t kEnvStream = 1;      // episode seeds for Environment::reset
constexpr std::uint64_t kExploreStream = 2;  // epsilon-greedy draws
constexpr std::uint64_t kReplayStream = 3;   // replay batch sampling
constexpr std::uint64_t kTorchStream = 4;    // torch::manual_seed (network initialisation)

constexpr double kNoLoss = std::numeric_limits<double>::quiet_NaN();

double seconds(std::chrono::steady_clock::duration d)
{
  return std::chrono::duration<double>(d).count();
}

/// The replay memory's record of the step from `state` with `action`.
Transition transitionOf(const Observation& state, int action, const StepResult& result, bool truncated)
{
  Transition t;
  t.state = state;
  t.action = static_cast<std::int8_t>(action);
  t.reward = static_cast<float>(result.reward);
  t.next_state = result.next_observation;
  t.flags = static_cast<std::uint8_t>((result.terminated ? kTerminated : 0) | (truncated ? kTruncated : 0));
  return t;
}
}  // namespace

bool Trainer::Impl::runEpisode(const std::function<bool()>& should_stop)
{
  const auto wall_start = std::chrono::steady_clock::now();
  EpisodeRecord rec;
  rec.episode = progress.episode + 1;
  double loss_sum = 0.0, max_q_sum = 0.0;
  int loss_count = 0;

  // Observe the first state s_1 (the episode's randomness from the environment stream).
  const std::uint64_t episode_seed = env_rng();
  Observation state = stepper->reset(episode_seed);
  const bool demonstrating = demonstrates(rec.episode);
  if (demonstrating)
    demonstrator->beginEpisode(episode_seed);
  for (;;)
  {
    // a_t: with probability epsilon a uniform action, else argmax_a Q(s_t, a); in a demonstration episode the
    // demonstrator's (no exploration draw, so the stream is where the first own episode needs it either way).
    ActionChoice choice;
    if (demonstrating)
    {
      choice.epsilon = epsilonNow();
      agent->greedyAction(state, &choice.max_q);
      choice.action = demonstrator->selectAction(state, env.info());
    }
    else
      choice = stepper->choose(state, epsilonNow());
    // Execute a_t, observe r_t and s_t+1.
    StepResult result = stepper->step(choice.action);
    if (!std::isfinite(result.reward))
      result.failed = true;  // learning from it would turn every weight into NaN: handled like a blow-up
    ++rec.steps;
    ++progress.total_steps;
    const bool step_limit = training.max_total_steps > 0 && progress.total_steps >= training.max_total_steps;
    const bool truncated = !result.terminated && !result.failed &&
                           (result.truncated || rec.steps >= training.max_episode_steps || step_limit);
    const bool episode_ends = result.terminated || result.failed || truncated;
    // Store (s_t, a_t, r_t, s_t+1); a blown-up simulation gives no meaningful s_t+1: not learned from.
    if (!result.failed)
      memory.push(transitionOf(state, choice.action, result, truncated));
    // Learn from uniform minibatches (the stepper may take the next step meanwhile).
    double loss = kNoLoss;
    stepper->learn([&] { loss = learn(); }, !episode_ends, result.next_observation, epsilonNow());
    if (!std::isnan(loss))
    {
      loss_sum += loss;
      ++loss_count;
    }
    rec.reward += result.reward;
    rec.collision_steps += result.collided ? 1 : 0;
    max_q_sum += choice.max_q;

    StepRecord step;
    step.step = progress.total_steps;
    step.episode = rec.episode;
    step.action = choice.action;
    step.reward = result.reward;
    step.epsilon = choice.epsilon;
    step.loss = loss;
    step.max_q = choice.max_q;
    run_dir.log().write(step);
    if (step_callback)
      step_callback(step);

    if (episode_ends)
    {
      rec.reached_goal = result.terminated && !result.ended_by_contact;
      rec.ended_by_contact = result.ended_by_contact;
      rec.failed = result.failed;
      rec.truncated = truncated;
      break;
    }
    if (should_stop && should_stop())
    {
      rec.interrupted = true;
      rec.truncated = true;
      break;
    }
    state = result.next_observation;
  }
  rec.mean_loss = loss_count ? loss_sum / loss_count : kNoLoss;
  rec.mean_max_q = rec.steps ? max_q_sum / rec.steps : 0.0;
  endEpisode(rec, wall_start);
  return rec.interrupted;
}

double Trainer::Impl::learn()
{
  double loss = kNoLoss;
  if (memory.size() < agent_config.min_replay_size)
    return loss;
  for (int k = 0; k < agent_config.gradient_steps_per_env_step; ++k)
  {
    loss = agent->trainStep(memory, replay_rng);
    if (!std::isfinite(loss))
      diverge(std::string("the TD loss is ") + (std::isnan(loss) ? "NaN" : "infinite") +
              " (no gradient step was taken with it)");
    ++progress.gradient_steps;
  }
  return loss;
}

void Trainer::Impl::endEpisode(EpisodeRecord& rec, std::chrono::steady_clock::time_point wall_start)
{
  progress.episode = rec.episode;
  if (rec.failed)
    ++progress.failed_episodes;
  rec.failed_episodes = progress.failed_episodes;
  rec.total_steps = progress.total_steps;
  rec.epsilon = epsilonNow();
  rec.sim_time = stepper->simTime();
  // The ground does not change within an episode (a stepper's early step never starts the next episode).
  if (const std::optional<TerrainConfig> terrain = env.info().terrain)
    rec.terrain_parameters = terrainParameterValues(*terrain);
  progress.last_episode_reward = rec.reward;

  // Every target_update_episodes episodes the target net becomes a copy of the online net.
  if (progress.episode % agent_config.target_update_episodes == 0)
  {
    agent->syncTarget();
    rec.target_synced = true;
  }
  recent_rewards.push_back(rec.reward);
  recent_steps.push_back(rec.steps);
  while (static_cast<int>(recent_rewards.size()) > training.rolling_window)
  {
    recent_rewards.pop_front();
    recent_steps.pop_front();
  }
  double sum_r = 0.0, sum_s = 0.0;
  for (std::size_t i = 0; i < recent_rewards.size(); ++i)
  {
    sum_r += recent_rewards[i];
    sum_s += recent_steps[i];
  }
  rec.rolling_window = static_cast<int>(recent_rewards.size());
  rec.rolling_mean_reward = sum_r / rec.rolling_window;
  rec.rolling_mean_steps = sum_s / rec.rolling_window;

  rec.wall_time = seconds(std::chrono::steady_clock::now() - wall_start);
  progress.total_wall_time += rec.wall_time;
  progress.total_sim_time += rec.sim_time;
  rec.total_wall_time = progress.total_wall_time;
  rec.total_sim_time = progress.total_sim_time;

  // The highest episodic reward so far (a cut-short or demonstrated episode does not count) is the paper's model
  // selection; with model selection by validation, best.pt follows the validations instead.
  const bool highest_reward = !rec.interrupted && !demonstrates(rec.episode) && rec.reward > progress.best_reward;
  if (highest_reward)
    progress.best_reward = rec.reward;
  std::optional<ValidationRecord> validation;
  if (training.model_selection == ModelSelection::VALIDATION)
  {
    if (validatesAfter(rec))
      validation = validate();
    rec.new_best = validation && validation->new_best;
  }
  else
    rec.new_best = highest_reward;
  const bool checkpoint = progress.episode % training.checkpoint_every == 0;

  // The episode's rows reach the files before any checkpoint that counts it: after a kill the logs hold at
  // least what latest.pt holds, and resuming drops the rest.
  run_dir.log().write(rec);
  if (validation)
    run_dir.log().write(*validation);
  run_dir.log().flush(/*durable=*/rec.new_best || checkpoint);
  if (rec.new_best)
  {
    save(run_dir.path("best.pt"));
    best_episode = progress.episode;
  }
  if (checkpoint)
  {
    save(run_dir.path("latest.pt"));
    latest_episode = progress.episode;
  }
  if (validation && validation_callback)
    validation_callback(*validation);
  if (episode_callback)
    episode_callback(rec);
}

bool Trainer::Impl::validatesAfter(const EpisodeRecord& rec) const
{
  return !rec.interrupted &&
         (rec.episode % training.validation_every == 0 || rec.episode == training.episodes);
}

ValidationRecord Trainer::Impl::validate()
{
  const auto wall_start = std::chrono::steady_clock::now();
  FunctionPolicy online("online", [this](const Observation& observation, const EnvironmentInfo&) {
    return agent->greedyAction(observation);
  });
  EvaluationConfig config;
  config.episodes = training.validation_episodes;
  config.seed = training.validation_seed;
  config.max_episode_steps = training.max_episode_steps;
  Evaluator evaluator(*validation_env, online, config);
  const EvaluationSummary summary = summarize(evaluator.run());

  ValidationRecord v;
  v.episode = progress.episode;
  v.total_steps = progress.total_steps;
  v.episodes = summary.episodes;
  v.successes = summary.successes;
  v.mean_reward = summary.mean_reward;
  v.mean_steps = summary.mean_steps;
  v.new_best = v.mean_reward > progress.best_validation_reward;
  if (v.new_best)
  {
    progress.best_validation_reward = v.mean_reward;
    progress.best_validation_episode = progress.episode;
  }
  v.wall_time = seconds(std::chrono::steady_clock::now() - wall_start);
  return v;
}

void Trainer::Impl::diverge(const std::string& what)
{
  diverged = true;
  std::ostringstream msg;
  msg << "training: learning diverged at environment step " << progress.total_steps << " (episode "
      << progress.episode + 1 << ", gradient step " << progress.gradient_steps << "): " << what
      << ". Learning stopped; ";
  if (latest_episode >= 0)
    msg << "the last good checkpoint " << run_dir.path("latest.pt") << " (episode " << latest_episode << ")";
  else
    msg << "no latest.pt had been written yet";
  if (best_episode >= 0)
    msg << " and best.pt (episode " << best_episode << ")";
  msg << " are kept as they were. Lower agent.learning_rate or set agent.grad_clip_norm, then resume";
  throw TrainingDivergedError(msg.str());
}

OutputDirReport Trainer::Impl::openOutputDir()
{
  const bool was_open = run_dir.isOpen();
  // The warm start before the directory is touched, so that a file that does not fit fails at start-up.
  if (!was_open && !resumed && !training.init_weights.empty())
    initWeights(training.init_weights);
  const ResumePoint point{ progress.episode, progress.total_steps };
  OutputDirReport report = run_dir.open(
      resumed ? &point : nullptr, training.step_log, [this](const std::string& probe) { save(probe); },
      /*validation_log=*/training.model_selection == ModelSelection::VALIDATION);
  if (!was_open && !run_config_yaml.empty())
    writeFileAtomically(run_dir.path("run_config.yaml"), run_config_yaml);
  return report;
}

Trainer::Trainer(const AgentConfig& agent, const TrainingConfig& training, Environment& env,
                 Environment* validation_env)
{
  agent.validate();
  training.validate();
  if (!env.encoder())
    throw ConfigError("Trainer: the environment has no observation encoder");
  if (env.actionCount() < 1 || env.actionCount() > 127)
    throw ConfigError("Trainer: the environment has " + std::to_string(env.actionCount()) +
                      " actions: expected 1..127");
  if (training.model_selection == ModelSelection::VALIDATION)
  {
    if (!validation_env)
      throw ConfigError("Trainer: training: key 'model_selection': value 'validation' needs a validation "
                        "environment");
    if (validation_env == &env)
      throw ConfigError("Trainer: the validation environment must be another one than the training's");
    if (!validation_env->encoder() || validation_env->encoder()->name() != env.encoder()->name() ||
        validation_env->encoder()->codeCount() != env.encoder()->codeCount() ||
        validation_env->actionCount() != env.actionCount())
      throw ConfigError("Trainer: the validation environment's observation or actions differ from the training's");
  }
  else
    validation_env = nullptr;
  impl_ = std::make_unique<Impl>(agent, training, env, validation_env);
  Impl& m = *impl_;
  configureTorchThreads(training.threads, training.interop_threads);
  m.env_rng.seed(streamSeed(training.seed, kEnvStream));
  m.explore_rng.seed(streamSeed(training.seed, kExploreStream));
  m.replay_rng.seed(streamSeed(training.seed, kReplayStream));
  torch::manual_seed(streamSeed(training.seed, kTorchStream));
  m.agent = std::make_unique<DdqnAgent>(agent, env.actionCount(), env.encoder());
  if (training.demonstration_episodes > 0)
    m.demonstrator =
        makeBaselinePolicy(training.demonstrator, env.actionCount(), HeuristicPolicy::kDefaultThresholdDeg,
                           env.goalSensing());
}

Trainer::~Trainer() = default;

void Trainer::setStepCallback(std::function<void(const StepRecord&)> callback)
{
  impl_->step_callback = std::move(callback);
}

void Trainer::setEpisodeCallback(std::function<void(const EpisodeRecord&)> callback)
{
  impl_->episode_callback = std::move(callback);
}

void Trainer::setValidationCallback(std::function<void(const ValidationRecord&)> callback)
{
  impl_->validation_callback = std::move(callback);
}

void Trainer::resume(const std::string& checkpoint_path)
{
  impl_->resume(checkpoint_path);
}

void Trainer::setRunConfig(const std::string& run_config_yaml)
{
  impl_->run_config_yaml = run_config_yaml;
}

OutputDirReport Trainer::openOutputDir()
{
  return impl_->openOutputDir();
}

StopReason Trainer::run(const std::function<bool()>& should_stop)
{
  Impl& m = *impl_;
  if (m.diverged)
    throw TrainingDivergedError("training: learning diverged earlier: resume from a good checkpoint in a new trainer");
  m.openOutputDir();
  if (!m.stepper)
    m.stepper = makeStepper(m.training.overlap_physics, m.env, *m.agent, m.explore_rng);
  StopReason reason = StopReason::EPISODES;
  for (;;)
  {
    if (m.progress.episode >= m.training.episodes)
    {
      reason = StopReason::EPISODES;
      break;
    }
    if (m.training.max_total_steps > 0 && m.progress.total_steps >= m.training.max_total_steps)
    {
      reason = StopReason::STEPS;
      break;
    }
    if ((should_stop && should_stop()) || m.runEpisode(should_stop))
    {
      reason = StopReason::REQUESTED;
      break;
    }
  }
  m.save(m.run_dir.path("latest.pt"));
  m.latest_episode = m.progress.episode;
  return reason;
}

void Trainer::saveCheckpoint(const std::string& path) const
{
  impl_->save(path);
}

int Trainer::episode() const
{
  return impl_->progress.episode;
}

long long Trainer::totalSteps() const
{
  return impl_->progress.total_steps;
}

double Trainer::epsilon() const
{
  return impl_->epsilonNow();
}

double Trainer::bestReward() const
{
  return impl_->progress.best_reward;
}

double Trainer::bestValidationReward() const
{
  return impl_->progress.best_validation_reward;
}

int Trainer::failedEpisodes() const
{
  return impl_->progress.failed_episodes;
}

long long Trainer::gradientSteps() const
{
  return impl_->progress.gradient_steps;
}

const StepperStats& Trainer::stepperStats() const
{
  static const StepperStats kNone;
  return impl_->stepper ? impl_->stepper->stats() : kNone;
}

const std::string& Trainer::outputDir() const
{
  return impl_->training.output_dir;
}

const AgentConfig& Trainer::agentConfig() const
{
  return impl_->agent_config;
}

const TrainingConfig& Trainer::trainingConfig() const
{
  return impl_->training;
}

int Trainer::greedyAction(const Observation& observation) const
{
  return impl_->agent->greedyAction(observation);
}

}  // namespace snake_ddqn
