// Policy files (policy_file.h): an export acts exactly like its checkpoint, holds no training state, records
// what it was trained with, and is refused where a training checkpoint is needed; the shipped models/*.pt are
// policy files with the greedy actions of the checkpoints they were exported from; snake_export_policy's exit
// status and messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <random>
#include <sstream>

#include "agent_test_util.h"
#include "process_util.h"
#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/agent/policy_file.h"
#include "snake_ddqn/agent/trainer.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/task/snake_task.h"
#include "snake_ddqn/rl/training/run_config.h"
#include "tiny_environment.h"

namespace snake_ddqn
{
namespace
{
using test::TempDir;
using test::TinyEnvironment;
using test::TinyRowsEnvironment;

const std::string kSourceDir = SNAKE_DDQN_SOURCE_DIR;
const std::string kExporter = SNAKE_EXPORT_POLICY_EXECUTABLE;

using test::checkpointErrorOf;
using test::contains;

RunConfig packageRun(const std::string& model = "", std::vector<std::string> overrides = {},
                     const std::string& terrain = "mud")
{
  RunSources sources;
  sources.config_dir = kSourceDir + "/config";
  sources.model = model;
  sources.terrain = terrain;
  sources.override_files = std::move(overrides);
  return loadRunConfig(sources);
}

std::string hex64(std::uint64_t value)
{
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << value;
  return out.str();
}

/// A tiny trained run (its run_config.yaml the package's default run) and the policy file of its latest.pt.
class PolicyFileTest : public ::testing::Test
{
protected:
  PolicyFileTest() : dir_("policy_file") {}
  void SetUp() override
  {
    run_ = packageRun();
    Trainer trainer(test::smallAgent(), test::smallTraining(dir_.file("run"), 6), env_);
    trainer.setRunConfig(run_.describe());
    trainer.run();
    checkpoint_ = dir_.file("run/latest.pt");
    policy_file_ = dir_.file("policy.pt");
    PolicyExport e;
    e.checkpoint = checkpoint_;
    e.output = policy_file_;
    e.run_config_yaml = run_.describe();
    e.observation = "paper";
    e.physics_model = physicsModelName(run_);
    e.note = "test export, seed 3";
    e.exported_utc = "2026-12-21T20:00:00Z";
    exported_ = exportPolicy(e);
  }
  TempDir dir_;
  TinyEnvironment env_;
  RunConfig run_;
  std::string checkpoint_, policy_file_;
  CheckpointInfo exported_;
};

TEST_F(PolicyFileTest, EveryQValueEqualsTheCheckpoints)
{
  const GreedyPolicy full = GreedyPolicy::load(checkpoint_);
  const GreedyPolicy policy = GreedyPolicy::load(policy_file_);
  EXPECT_EQ(full.info().kind, CheckpointKind::TRAINING);
  EXPECT_EQ(policy.info().kind, CheckpointKind::POLICY);
  for (int bin = 0; bin < kStateBins; ++bin)
  {
    const std::vector<double> a = full.qValues(Observation(bin)), b = policy.qValues(Observation(bin));
    ASSERT_EQ(a.size(), 3u);
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_EQ(a[i], b[i]) << "bin " << bin << " action " << i;  // bit-exact: the same weights
    EXPECT_EQ(full.act(Observation(bin)), policy.act(Observation(bin))) << "bin " << bin;
  }
}

TEST(PolicyFileOfRows, TheGeneralPathGivesTheCheckpointsQValuesToo)
{
  TempDir dir("policy_file_rows");
  TinyRowsEnvironment env;
  Trainer trainer(test::smallAgent(), test::smallTraining(dir.file("run"), 6), env);
  trainer.run();
  PolicyExport e;
  e.checkpoint = dir.file("run/best.pt");
  e.output = dir.file("rows.pt");
  e.run_config_yaml = "{}";
  exportPolicy(e);
  const GreedyPolicy full = GreedyPolicy::load(e.checkpoint, env.encoder());
  const GreedyPolicy policy = GreedyPolicy::load(e.output, env.encoder());
  for (int bin = 0; bin < kStateBins; ++bin)
  {
    const Observation o = TinyRowsEnvironment::rows(Observation(bin));
    const std::vector<double> a = full.qValues(o), b = policy.qValues(o);
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_EQ(a[i], b[i]) << "bin " << bin << " action " << i;
  }
  EXPECT_EQ(policy.info().observation, "bin_rows");
  EXPECT_EQ(policy.info().policy.observation, "bin_rows");
}

TEST_F(PolicyFileTest, HoldsTheWeightsAndWhatTheyWereTrainedWithButNoTrainingState)
{
  const CheckpointInfo source = readCheckpointInfo(checkpoint_);
  const CheckpointInfo info = readCheckpointInfo(policy_file_);
  EXPECT_EQ(info.kind, CheckpointKind::POLICY);
  EXPECT_EQ(info.shape, source.shape);
  EXPECT_EQ(info.episode, 6);
  EXPECT_EQ(info.total_steps, source.total_steps);
  EXPECT_EQ(info.best_reward, source.best_reward);
  EXPECT_EQ(info.config_yaml, source.config_yaml);
  EXPECT_EQ(info.replay_size, 0);  // no replay memory
  const PolicyRecord& p = info.policy;
  EXPECT_EQ(p.observation, "paper");
  EXPECT_EQ(p.physics_model, "default");
  EXPECT_EQ(p.source_checkpoint, "latest.pt");
  const std::string bytes = test::readFile(checkpoint_);
  EXPECT_EQ(p.source_fnv1a64, hex64(fnv1a64(bytes.data(), bytes.size())));
  EXPECT_EQ(p.source_episode, 6);
  EXPECT_EQ(p.exported_utc, "2026-12-21T20:00:00Z");
  EXPECT_EQ(p.note, "test export, seed 3");
  EXPECT_EQ(p.settings_yaml, "");
  // The run config in effect, with the checkpoint's own agent and training sections (seed 3 of the test's
  // training, not ddqn.yaml's).
  const YAML::Node run = YAML::Load(p.run_config_yaml);
  EXPECT_EQ(run["terrain"].as<std::string>(), "mud");
  EXPECT_EQ(run["training"]["seed"].as<int>(), 3);
  EXPECT_EQ(run["agent"]["replay_capacity"].as<int>(), test::smallAgent().replay_capacity);
  EXPECT_TRUE(run["snake"].IsMap());
  EXPECT_TRUE(run["gaits"].IsMap());
  // Only meta, online and policy: no target network, no Adam moments, no generators, no replay.
  torch::serialize::InputArchive archive;
  readCheckpointFile(policy_file_, archive);
  for (const char* absent : { "target", "optimizer", "rng", "replay", "stats" })
  {
    torch::serialize::InputArchive section;
    EXPECT_FALSE(archive.try_read(absent, section)) << absent;
  }
  EXPECT_LT(std::filesystem::file_size(policy_file_), std::filesystem::file_size(checkpoint_) / 2);
}

TEST_F(PolicyFileTest, TheTrainerWritesTheRunConfigInEffect)
{
  EXPECT_EQ(test::readFile(dir_.file("run/run_config.yaml")), run_.describe());
}

TEST_F(PolicyFileTest, ResumeRefusesAPolicyFile)
{
  TinyEnvironment env;
  Trainer trainer(test::smallAgent(), test::smallTraining(dir_.file("resumed"), 8), env);
  const std::string e = checkpointErrorOf([&] { trainer.resume(policy_file_); });
  EXPECT_TRUE(contains(e, "is a policy file (snake_export_policy): it holds no training state; resume from the "
                          "run's latest.pt"))
      << e;
  EXPECT_EQ(trainer.episode(), 0);  // unchanged
}

TEST_F(PolicyFileTest, CorruptOrTruncatedPolicyFilesAreClearErrors)
{
  const std::string bytes = test::readFile(policy_file_);
  const std::string bad = dir_.file("bad.pt");
  test::writeFile(bad, bytes.substr(0, bytes.size() - 100));
  EXPECT_TRUE(contains(checkpointErrorOf([&] { GreedyPolicy::load(bad); }), "truncated"));
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x20;
  test::writeFile(bad, flipped);
  EXPECT_TRUE(contains(checkpointErrorOf([&] { GreedyPolicy::load(bad); }), "checksum"));
  test::writeFile(bad, "SNAKE_DDQN_POLICY 7\n" + bytes.substr(bytes.find('\n') + 1));
  EXPECT_TRUE(contains(checkpointErrorOf([&] { GreedyPolicy::load(bad); }), "format version 7"));
  test::writeFile(bad, "SNAKE_DDQN_POLICY");
  EXPECT_TRUE(contains(checkpointErrorOf([&] { readCheckpointInfo(bad); }), "not a snake_ddqn checkpoint"));
  // Loaded only for the observation it was trained on.
  const auto history = std::make_shared<BinRowsEncoder>(kStateRows, "history");
  EXPECT_TRUE(contains(checkpointErrorOf([&] { GreedyPolicy::load(policy_file_, history); }),
                       "trained on the observation 'paper': expected 'history'"));
}

/// The tiny environment seen through a sensing record of a test's choosing (a camera task's stands in).
class SensedTinyEnvironment : public TinyEnvironment
{
public:
  explicit SensedTinyEnvironment(std::string record) : record_(std::move(record)) {}
  std::string sensingRecord() const override { return record_; }

private:
  std::string record_;
};

std::string cameraRecord(int fov_deg, const std::string& detector)
{
  return "goal_sensing: camera\ncamera: {width: 160, height: 120, horizontal_fov: " + std::to_string(fov_deg) +
         ", mount: {x: 0.05, pitch: 0}}\ndetector: {kind: " + detector + ", min_green: 80}";
}

// A checkpoint and its policy file record the camera and detector the policy was trained to see through, and
// load (and resume) only with the same; a checkpoint that predates the record loads as before.
TEST(PolicySensing, LoadsOnlyWithTheCameraAndDetectorItWasTrainedWith)
{
  TempDir dir("policy_sensing");
  SensedTinyEnvironment env(cameraRecord(100, "colour"));
  Trainer trainer(test::smallAgent(), test::smallTraining(dir.file("run"), 3), env);
  trainer.run();
  const std::string checkpoint = dir.file("run/latest.pt");
  EXPECT_EQ(readCheckpointInfo(checkpoint).sensing, cameraRecord(100, "colour"));
  PolicyExport e;
  e.checkpoint = checkpoint;
  e.output = dir.file("policy.pt");
  e.run_config_yaml = packageRun().describe();
  const CheckpointInfo exported = exportPolicy(e);
  EXPECT_EQ(exported.sensing, cameraRecord(100, "colour")) << "the policy file keeps the record";

  for (const std::string& file : { checkpoint, e.output })
  {
    EXPECT_NO_THROW(loadGreedyPolicy(file, env.encoder(), 3, cameraRecord(100, "colour")));
    std::string error = checkpointErrorOf([&] { loadGreedyPolicy(file, env.encoder(), 3, cameraRecord(90, "colour")); });
    EXPECT_TRUE(contains(error, file + ": the policy was trained to see through another sensing")) << error;
    EXPECT_TRUE(contains(error, "camera.horizontal_fov: 100 at training, 90 now")) << error;
    error = checkpointErrorOf([&] { loadGreedyPolicy(file, env.encoder(), 3, cameraRecord(100, "learned")); });
    EXPECT_TRUE(contains(error, "detector.kind: colour at training, learned now")) << error;
    error = checkpointErrorOf([&] { loadGreedyPolicy(file, env.encoder(), 3, "goal_sensing: simulator"); });
    EXPECT_TRUE(contains(error, "goal_sensing: camera at training, simulator now")) << error;
    EXPECT_TRUE(contains(error, "camera: at training, none now")) << error;
  }

  SensedTinyEnvironment other(cameraRecord(90, "colour"));
  Trainer resumed(test::smallAgent(), test::smallTraining(dir.file("run"), 6), other);
  EXPECT_TRUE(contains(checkpointErrorOf([&] { resumed.resume(checkpoint); }), "camera.horizontal_fov"));

  TempDir old_dir("policy_sensing_old");
  TinyEnvironment unrecorded;  // Environment::sensingRecord "": as every checkpoint written before the record
  Trainer old(test::smallAgent(), test::smallTraining(old_dir.file("run"), 3), unrecorded);
  old.run();
  EXPECT_EQ(readCheckpointInfo(old_dir.file("run/latest.pt")).sensing, "");
  EXPECT_NO_THROW(loadGreedyPolicy(old_dir.file("run/latest.pt"), env.encoder(), 3, cameraRecord(90, "colour")));
}

/// Two checkpoints of the tiny environment's task with different networks: seeds 3 and 4.
std::vector<std::string> twoTrainings(const TempDir& dir, Environment& env)
{
  std::vector<std::string> files;
  for (std::uint64_t seed : { 3, 4 })
  {
    TrainingConfig training = test::smallTraining(dir.file("run_" + std::to_string(seed)), 6);
    training.seed = seed;
    Trainer trainer(test::smallAgent(), training, env);
    trainer.run();
    files.push_back(training.output_dir + "/latest.pt");
  }
  return files;
}

// An ensemble's Q is the mean of its members' (hand-computed here from each member alone), and it acts on that
// mean, on the table of the paper's task and on the general path alike; one member is that member.
TEST(PolicyEnsemble, ActsOnTheMeanOfItsMembersQValues)
{
  TinyEnvironment bins;
  TinyRowsEnvironment rows_env;
  for (Environment* env : { static_cast<Environment*>(&bins), static_cast<Environment*>(&rows_env) })
  {
    TempDir dir("policy_ensemble");
    const std::vector<std::string> files = twoTrainings(dir, *env);
    const std::shared_ptr<const ObservationEncoder> encoder = env->encoder();
    const bool rows = env == &rows_env;
    const GreedyPolicy a = GreedyPolicy::load(files[0], encoder), b = GreedyPolicy::load(files[1], encoder);
    const GreedyPolicy ensemble = GreedyPolicy::loadEnsemble(files, encoder);
    const GreedyPolicy alone = GreedyPolicy::loadEnsemble({ files[1] }, encoder);
    ASSERT_EQ(ensemble.members().size(), 2u);
    EXPECT_EQ(ensemble.info().path, files[0]);
    EXPECT_EQ(ensemble.members()[0].path, files[0]);
    EXPECT_EQ(ensemble.members()[1].path, files[1]);
    EXPECT_EQ(alone.members().size(), 1u);
    int members_disagree = 0;
    for (int bin = 0; bin < kStateBins; ++bin)
    {
      const Observation o = rows ? TinyRowsEnvironment::rows(Observation(bin)) : Observation(bin);
      const std::vector<double> qa = a.qValues(o), qb = b.qValues(o), q = ensemble.qValues(o);
      ASSERT_EQ(q.size(), 3u);
      int best = 0;
      for (int i = 0; i < 3; ++i)
      {
        EXPECT_DOUBLE_EQ(q[i], (qa[i] + qb[i]) / 2) << "bin " << bin << " action " << i;
        if (q[i] > q[best])
          best = i;
      }
      EXPECT_EQ(ensemble.act(o), best) << "bin " << bin;
      EXPECT_EQ(alone.qValues(o), qb) << "bin " << bin;  // bit-exact
      members_disagree += a.act(o) != b.act(o);
    }
    EXPECT_GT(members_disagree, 0) << "two seeds' networks should differ somewhere, or the test shows nothing";
  }
}

// Every member must fit the task: another camera than the first member's, or than the task's, is refused
// naming the member; an empty ensemble is a programming error.
TEST(PolicyEnsemble, EveryMemberIsCheckedAndTheOneThatDoesNotFitIsNamed)
{
  TempDir dir("policy_ensemble_sensing");
  SensedTinyEnvironment env(cameraRecord(100, "colour")), other(cameraRecord(90, "colour"));
  const std::vector<std::string> files = twoTrainings(dir, env);
  Trainer trainer(test::smallAgent(), test::smallTraining(dir.file("other"), 3), other);
  trainer.run();
  const std::string other_camera = dir.file("other/latest.pt");

  EXPECT_NO_THROW(loadGreedyPolicy(files, env.encoder(), 3, cameraRecord(100, "colour")));
  std::string error =
      checkpointErrorOf([&] { GreedyPolicy::loadEnsemble({ files[0], other_camera, files[1] }, env.encoder()); });
  EXPECT_TRUE(contains(error, other_camera + ": the policy was trained to see through another sensing")) << error;
  EXPECT_TRUE(contains(error, "camera.horizontal_fov: 90 at training, 100 now")) << error;
  error = checkpointErrorOf([&] { loadGreedyPolicy(files, env.encoder(), 3, cameraRecord(90, "colour")); });
  EXPECT_TRUE(contains(error, files[0] + ": the policy was trained to see through another sensing")) << error;
  error = checkpointErrorOf([&] { loadGreedyPolicy(files, env.encoder(), 4, cameraRecord(100, "colour")); });
  EXPECT_TRUE(contains(error, files[0] + ": a network of 3 actions: expected 4")) << error;
  EXPECT_THROW(GreedyPolicy::loadEnsemble({}, env.encoder()), std::invalid_argument);

  TinyEnvironment unrecorded;  // a checkpoint written before the record loads as any run's, in an ensemble too
  Trainer old(test::smallAgent(), test::smallTraining(dir.file("old"), 3), unrecorded);
  old.run();
  const std::string old_file = dir.file("old/latest.pt");
  EXPECT_NO_THROW(loadGreedyPolicy({ old_file, files[0], files[1] }, env.encoder(), 3, cameraRecord(100, "colour")));
  error = checkpointErrorOf([&] { GreedyPolicy::loadEnsemble({ old_file, files[0], other_camera }, env.encoder()); });
  EXPECT_TRUE(contains(error, other_camera + ": the policy was trained to see through another sensing")) << error;
}

TEST_F(PolicyFileTest, AnExportNeedsATrainingCheckpointOfTheRunConfigsObservation)
{
  PolicyExport e;
  e.checkpoint = policy_file_;
  e.output = dir_.file("again.pt");
  e.run_config_yaml = run_.describe();
  EXPECT_TRUE(contains(checkpointErrorOf([&] { exportPolicy(e); }), "is a policy file already"));
  e.checkpoint = checkpoint_;
  e.observation = "history";
  EXPECT_TRUE(contains(checkpointErrorOf([&] { exportPolicy(e); }),
                       "trained on the observation 'paper' but the run config's task has 'history'"));
  e.checkpoint = dir_.file("missing.pt");
  EXPECT_TRUE(contains(checkpointErrorOf([&] { exportPolicy(e); }), "missing.pt: cannot open"));
  EXPECT_FALSE(std::filesystem::exists(e.output));
}

TEST_F(PolicyFileTest, APhysicsModelOtherThanTheTrainingsIsReported)
{
  const CheckpointInfo info = readCheckpointInfo(policy_file_);
  EXPECT_TRUE(physicsDifferences(info, run_).empty());
  EXPECT_EQ(physicsMismatchWarning(info, run_), "");
  EXPECT_TRUE(physicsDifferences(info, packageRun("box_120hz")).empty());  // the default, by name
  EXPECT_TRUE(physicsDifferences(info, packageRun("", {}, "wooden")).empty());  // terrains are no physics model
  const RunConfig old = packageRun("box_240hz");
  const std::vector<std::string> differences = physicsDifferences(info, old);
  ASSERT_FALSE(differences.empty());
  bool time_step = false;
  for (const std::string& d : differences)
    time_step = time_step || d.rfind("snake.physics.time_step: ", 0) == 0;
  EXPECT_TRUE(time_step) << ::testing::PrintToString(differences);
  const std::string warning = physicsMismatchWarning(info, old);
  EXPECT_TRUE(contains(warning, "trained with the physics model 'default'")) << warning;
  // A training checkpoint records no physics: nothing to compare.
  EXPECT_TRUE(physicsDifferences(readCheckpointInfo(checkpoint_), old).empty());
}

// ---------------------------------------------------------------------------------------------------------
// The shipped models: policy files exported from the full checkpoints of the commits that shipped them
// (docs/policy_files.md). The expected actions were computed from those checkpoints before they were
// replaced; the policy files must give the same greedy action for every input.

/// The inputs the recorded actions are for: each of the 121 beta bins (the paper's observation), or 64
/// observations of uniform random codes (std::mt19937_64 of `seed`, code = draw modulo the encoder's code
/// range): the network's function well off the states a task visits.
std::vector<Observation> recordedInputs(const ObservationEncoder& encoder, std::uint64_t seed)
{
  std::vector<Observation> inputs;
  if (encoder.rowReplicatedCodes() > 0)
  {
    for (int bin = 0; bin < kStateBins; ++bin)
      inputs.emplace_back(bin);
    return inputs;
  }
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 64; ++i)
  {
    std::vector<ObservationCode> codes(static_cast<std::size_t>(encoder.codeCount()));
    for (ObservationCode& code : codes)
      code = static_cast<ObservationCode>(rng() % static_cast<std::uint64_t>(encoder.codeRange()));
    inputs.emplace_back(codes);
  }
  return inputs;
}

/// Where the greedy actions of `policy` differ from `recorded` (one digit per input): "" when they agree,
/// up to ties. The Q-values come out of libtorch's CPU-dependent kernels (docs/reproducibility.md): where two
/// actions' Q-values are within 1e-5 of each other (relative; 1e-7 absolute), another CPU may pick the other
/// one, so the recorded action is accepted there. A real difference of the network moves Q-values by far more.
std::string actionDifferences(const GreedyPolicy& policy, const std::string& recorded)
{
  const std::vector<Observation> inputs = recordedInputs(policy.encoder(), 2021);
  if (recorded.size() != inputs.size())
    return "recorded " + std::to_string(recorded.size()) + " actions for " + std::to_string(inputs.size()) + " inputs";
  std::string out;
  for (std::size_t i = 0; i < inputs.size(); ++i)
  {
    const int want = recorded[i] - '0';
    const int got = policy.act(inputs[i]);
    if (got == want)
      continue;
    const std::vector<double> q = policy.qValues(inputs[i]);
    const double gap = q[static_cast<std::size_t>(got)] - q[static_cast<std::size_t>(want)];
    const double scale = std::max(std::fabs(q[static_cast<std::size_t>(got)]), std::fabs(q[static_cast<std::size_t>(want)]));
    if (gap > std::max(1e-7, 1e-5 * scale))
      out += "input " + std::to_string(i) + ": action " + std::to_string(got) + ", recorded " + std::to_string(want) +
             " (Q " + std::to_string(q[static_cast<std::size_t>(got)]) + " against " +
             std::to_string(q[static_cast<std::size_t>(want)]) + "); ";
  }
  return out;
}

struct ShippedModel
{
  std::string file;         ///< in models/
  std::string model;        ///< --model of its training
  std::vector<std::string> overrides;  ///< in config/, of its training and evaluation
  std::string terrain;      ///< of its training
  std::string observation;
  std::string actions;      ///< one greedy action per recordedInputs(encoder, 2021)
  /// FNV-1a of the checkpoint it was exported from: the file of `shipped_in` (git show <commit>:models/<file>).
  std::string source_fnv1a64;
  std::string shipped_in;
};

const std::vector<ShippedModel>& shippedModels()
{
  static const std::vector<ShippedModel> models = {
    { "best.pt", "", {}, "mud", "paper",
      "2111222222222222222222222222222222222222222222222222022212200"
      "111211011111111111111111111111111111111111111111111111111111", "c98bc13c2e62869b", "10edaaf" },
    { "box_240hz.pt", "box_240hz", {}, "mud", "paper",
      "2222222222222222222222222222222222222222222222222222222222222"
      "211111111111111111111111111111111111111111111111111111111122", "9c3ab2d2d76f39c5", "2a66eb7 (best.pt)" },
    { "randomised.pt", "", { "generalising.yaml", "randomised.yaml" }, "default", "history",
      "1101122211112022111122110111111111122211212102221200021102111111", "51f8e51168fc01fe", "42f819f" },
    { "obstacles.pt", "", { "tasks/obstacles.yaml" }, "mud", "obstacles",
      "0011012110110000110000001010000000100110110110010000101010000010", "a04c35dcd99daeb7", "4600138" },
  };
  return models;
}

TEST(ShippedPolicyFiles, GiveTheGreedyActionsOfTheCheckpointsTheyWereExportedFrom)
{
  for (const ShippedModel& m : shippedModels())
  {
    SCOPED_TRACE(m.file);
    std::vector<std::string> overrides;
    for (const std::string& o : m.overrides)
      overrides.push_back(kSourceDir + "/config/" + o);
    const RunConfig run = packageRun(m.model, overrides, m.terrain);
    const std::unique_ptr<SnakeTask> task = makeTask(run);
    const GreedyPolicy policy =
        loadGreedyPolicy(kSourceDir + "/models/" + m.file, task->encoder(), task->actionCount(), task->sensingRecord());
    const CheckpointInfo& info = policy.info();
    EXPECT_EQ(info.kind, CheckpointKind::POLICY);
    EXPECT_EQ(info.observation, m.observation);
    EXPECT_EQ(info.policy.physics_model, m.model.empty() ? "default" : m.model);
    EXPECT_FALSE(info.policy.note.empty());
    EXPECT_EQ(info.policy.source_checkpoint, "best.pt");
    EXPECT_EQ(info.policy.source_fnv1a64, m.source_fnv1a64) << "shipped in " << m.shipped_in;
    // Evaluated on the physics model it was trained with: nothing to report.
    EXPECT_EQ(physicsMismatchWarning(info, run), "");
    EXPECT_EQ(actionDifferences(policy, m.actions), "");
    // The check can fail: every recorded action replaced by the next gait is reported.
    std::string shifted = m.actions;
    for (char& action : shifted)
      action = static_cast<char>('0' + (action - '0' + 1) % 3);
    EXPECT_NE(actionDifferences(policy, shifted), "");
    // A few MB at most (the paper's network: 5760 x 64 weights of 4 bytes, 1.5 MB).
    EXPECT_LT(std::filesystem::file_size(kSourceDir + "/models/" + m.file), 3u << 20);
  }
}

// ---------------------------------------------------------------------------------------------------------
// snake_export_policy as a process.

class ExporterCli : public PolicyFileTest
{
protected:
  test::ProcessResult exporter(std::vector<std::string> args)
  {
    args.insert(args.begin(), kExporter);
    return test::runProcess(args, 120.0);
  }
};

TEST_F(ExporterCli, ExportsWithTheRunConfigBesideTheCheckpointOrFromTheTrainingsFlags)
{
  const std::string out = dir_.file("cli.pt");
  test::ProcessResult r = exporter({ "--checkpoint", checkpoint_, "--output", out, "--note", "cli" });
  ASSERT_EQ(r.exit_code, kExitSuccess) << r.err;
  EXPECT_TRUE(contains(r.out, "physics model default")) << r.out;
  CheckpointInfo info = readCheckpointInfo(out);
  EXPECT_EQ(info.policy.note, "cli");
  EXPECT_EQ(YAML::Load(info.policy.run_config_yaml)["terrain"].as<std::string>(), "mud");
  // The same weights as the library's export.
  EXPECT_EQ(GreedyPolicy::load(out).qValues(Observation(40)),
            GreedyPolicy::load(policy_file_).qValues(Observation(40)));
  // From flags: the training's model and terrain.
  r = exporter({ "--checkpoint", checkpoint_, "--output", out, "--model", "box_240hz", "--terrain", "wooden" });
  ASSERT_EQ(r.exit_code, kExitSuccess) << r.err;
  info = readCheckpointInfo(out);
  EXPECT_EQ(info.policy.physics_model, "box_240hz");
  EXPECT_EQ(YAML::Load(info.policy.run_config_yaml)["terrain"].as<std::string>(), "wooden");
}

TEST_F(ExporterCli, BadInputIsExitStatus2WithAMessageNamingTheFlagAndValue)
{
  const std::string out = dir_.file("cli.pt");
  test::ProcessResult r = exporter({ "--output", out });
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_TRUE(contains(r.err, "--checkpoint")) << r.err;
  r = exporter({ "--checkpoint", dir_.file("missing.pt"), "--output", out, "--terrain", "mud" });
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_TRUE(contains(r.err, "missing.pt: cannot open the checkpoint")) << r.err;
  r = exporter({ "--checkpoint", checkpoint_, "--output", out, "--model", "box_480hz" });
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_TRUE(contains(r.err, "unknown model 'box_480hz'")) << r.err;
  r = exporter({ "--checkpoint", checkpoint_, "--output", out, "--overrides",
                 kSourceDir + "/config/observation_history.yaml" });
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_TRUE(contains(r.err, "but the run config's task has 'history'")) << r.err;
  r = exporter({ "--checkpoint", checkpoint_, "--output", checkpoint_ });
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_TRUE(contains(r.err, "--output '" + checkpoint_ + "': is the checkpoint itself")) << r.err;
  r = exporter({ "--checkpoint", policy_file_, "--output", out, "--terrain", "mud" });
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_TRUE(contains(r.err, "is a policy file already")) << r.err;
  // A run that predates run_config.yaml needs the training's flags.
  std::filesystem::create_directories(dir_.file("old"));
  std::filesystem::copy_file(checkpoint_, dir_.file("old/best.pt"));
  r = exporter({ "--checkpoint", dir_.file("old/best.pt"), "--output", out });
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_TRUE(contains(r.err, "no run_config.yaml beside it")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // An output that cannot be written is the run's failure.
  r = exporter({ "--checkpoint", checkpoint_, "--output", checkpoint_ + "/x.pt" });
  EXPECT_EQ(r.exit_code, kExitRuntimeFailure) << r.err;
}

}  // namespace
}  // namespace snake_ddqn
