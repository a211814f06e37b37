// Checkpoints: bit-exact round trip, resume continues exactly like an uninterrupted run, corrupt, truncated,
// foreign and wrong-shape files are clear CheckpointErrors, atomic writes, the greedy policy of a file.
#include <sys/types.h>  // off_t, which in_memory_adapter.h uses without including

#include <caffe2/serialize/in_memory_adapter.h>
#include <caffe2/serialize/inline_container.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <limits>
#include <random>

#include "agent_test_util.h"
#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/agent/greedy_policy.h"
#include "snake_ddqn/agent/trainer.h"
#include "tiny_environment.h"

namespace snake_ddqn
{
namespace
{
using test::TempDir;
using test::TinyEnvironment;
using test::TinyRowsEnvironment;

using test::checkpointErrorOf;
using test::contains;

std::vector<StepRecord> steps(Trainer& trainer)
{
  std::vector<StepRecord> out;
  trainer.setStepCallback([&out](const StepRecord& r) { out.push_back(r); });
  trainer.run();
  return out;
}

// The header our writer puts before a payload (format version `version`, the paper's network).
std::string headerFor(const std::string& payload, int version = kCheckpointFormatVersion)
{
  std::ostringstream header;
  header << "SNAKE_DDQN_CHECKPOINT " << version << "\narch 6 121 32 2 2 64 3\npayload " << payload.size()
         << " fnv1a64 " << std::hex << std::setw(16) << std::setfill('0')
         << fnv1a64(payload.data(), payload.size()) << "\n";
  return header.str();
}

// The torch archive after the 3 header lines of a checkpoint.
std::string payloadOf(const std::string& checkpoint)
{
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i)
    pos = checkpoint.find('\n', pos) + 1;
  return checkpoint.substr(pos);
}

// The checkpoint with every record of its archive passed through `edit` (name without the archive prefix,
// contents), rewritten with torch's own zip writer and given a header whose size and checksum hold: what a
// deliberate forgery looks like.
std::string rewritten(const std::string& checkpoint, const std::function<void(const std::string&, std::string&)>& edit)
{
  const std::string payload = payloadOf(checkpoint);
  caffe2::serialize::PyTorchStreamReader reader(
      std::make_shared<caffe2::serialize::MemoryReadAdapter>(payload.data(), static_cast<off_t>(payload.size())));
  std::string out;
  {
    caffe2::serialize::PyTorchStreamWriter writer([&out](const void* data, std::size_t n) {
      out.append(static_cast<const char*>(data), n);
      return n;
    });
    writer.setMinVersion(reader.version());
    for (const std::string& name : reader.getAllRecords())
    {
      if (name == "version")
        continue;  // the writer adds it
      const auto record = reader.getRecord(name);
      std::string data(static_cast<const char*>(std::get<0>(record).get()), std::get<1>(record));
      edit(name, data);
      writer.writeRecord(name, data.data(), data.size());
    }
    writer.writeEndOfFile();
  }
  return headerFor(out) + out;
}

// A trained run of 6 episodes on the tiny environment, checkpointed.
class CheckpointTest : public ::testing::Test
{
protected:
  CheckpointTest() : dir_("checkpoint") {}
  void SetUp() override
  {
    Trainer trainer(test::smallAgent(), test::smallTraining(dir_.file("run"), 6), env_);
    trainer.run();
    checkpoint_ = dir_.file("run/latest.pt");
    ASSERT_TRUE(std::filesystem::exists(checkpoint_));
    bytes_ = test::readFile(checkpoint_);
  }
  TempDir dir_;
  TinyEnvironment env_;
  std::string checkpoint_;
  std::string bytes_;
};

TEST_F(CheckpointTest, RoundTripIsBitExact)
{
  TinyEnvironment env;
  Trainer restored(test::smallAgent(), test::smallTraining(dir_.file("run"), 6), env);
  restored.resume(checkpoint_);
  EXPECT_EQ(restored.episode(), 6);
  restored.saveCheckpoint(dir_.file("again.pt"));
  // Weights, optimizer state, counters, generator states, replay memory and config: the same bytes.
  EXPECT_TRUE(test::readFile(dir_.file("again.pt")) == bytes_);
  const CheckpointInfo a = readCheckpointInfo(checkpoint_);
  const CheckpointInfo b = readCheckpointInfo(dir_.file("again.pt"));
  EXPECT_EQ(a.total_steps, b.total_steps);
  EXPECT_EQ(a.epsilon, b.epsilon);
  EXPECT_EQ(a.replay_size, b.replay_size);
  EXPECT_EQ(a.gradient_steps, b.gradient_steps);
}

TEST_F(CheckpointTest, ResumeContinuesLikeAnUninterruptedRun)
{
  // Uninterrupted: 12 episodes. Resumed: the 6-episode checkpoint, continued to 12 in a new trainer.
  TinyEnvironment env_full, env_resumed;
  Trainer full(test::smallAgent(), test::smallTraining(dir_.file("full"), 12), env_full);
  const std::vector<StepRecord> all = steps(full);
  Trainer resumed(test::smallAgent(), test::smallTraining(dir_.file("resumed"), 12), env_resumed);
  resumed.resume(checkpoint_);
  const CheckpointInfo info = readCheckpointInfo(checkpoint_);
  EXPECT_EQ(resumed.totalSteps(), info.total_steps);
  EXPECT_DOUBLE_EQ(resumed.epsilon(), info.epsilon);
  const std::vector<StepRecord> rest = steps(resumed);
  ASSERT_EQ(static_cast<long long>(all.size()), info.total_steps + static_cast<long long>(rest.size()));
  ASSERT_FALSE(rest.empty());
  for (std::size_t i = 0; i < rest.size(); ++i)
  {
    const StepRecord& a = all[info.total_steps + i];
    const StepRecord& b = rest[i];
    ASSERT_EQ(a.step, b.step);
    ASSERT_EQ(a.episode, b.episode);
    ASSERT_EQ(a.action, b.action) << "step " << a.step;
    ASSERT_EQ(a.reward, b.reward) << "step " << a.step;
    ASSERT_EQ(a.epsilon, b.epsilon) << "step " << a.step;
    ASSERT_EQ(a.loss, b.loss) << "step " << a.step;  // the same batches and the same optimizer state
    ASSERT_EQ(a.max_q, b.max_q) << "step " << a.step;
  }
  EXPECT_EQ(full.bestReward(), resumed.bestReward());
  for (int bin = 0; bin < kStateBins; ++bin)
    EXPECT_EQ(full.greedyAction(Observation(bin)), resumed.greedyAction(Observation(bin)));
  // Both runs end in the same state.
  const CheckpointInfo end_full = readCheckpointInfo(dir_.file("full/latest.pt"));
  const CheckpointInfo end_resumed = readCheckpointInfo(dir_.file("resumed/latest.pt"));
  EXPECT_EQ(end_full.total_steps, end_resumed.total_steps);
  EXPECT_EQ(end_full.gradient_steps, end_resumed.gradient_steps);
}

TEST_F(CheckpointTest, ResumeAfterTheReplayMemoryWrappedIsExact)
{
  // A ring of 70 transitions wraps after 3 or 4 episodes: the checkpoint of episode 6 restores its slot layout
  // too, so that the resumed run draws the very batches of the uninterrupted one.
  AgentConfig agent = test::smallAgent();
  agent.replay_capacity = 70;
  TinyEnvironment env_full, env_part, env_resumed;
  Trainer full(agent, test::smallTraining(dir_.file("wrap_full"), 12), env_full);
  const std::vector<StepRecord> all = steps(full);
  Trainer part(agent, test::smallTraining(dir_.file("wrap_part"), 6), env_part);
  part.run();
  const CheckpointInfo info = readCheckpointInfo(dir_.file("wrap_part/latest.pt"));
  ASSERT_GT(info.total_steps, 70) << "the ring has not wrapped";
  Trainer resumed(agent, test::smallTraining(dir_.file("wrap_resumed"), 12), env_resumed);
  resumed.resume(dir_.file("wrap_part/latest.pt"));
  const std::vector<StepRecord> rest = steps(resumed);
  ASSERT_EQ(static_cast<long long>(all.size()), info.total_steps + static_cast<long long>(rest.size()));
  for (std::size_t i = 0; i < rest.size(); ++i)
  {
    ASSERT_EQ(all[info.total_steps + i].loss, rest[i].loss) << "step " << rest[i].step;
    ASSERT_EQ(all[info.total_steps + i].action, rest[i].action) << "step " << rest[i].step;
  }
}

TEST_F(CheckpointTest, CorruptFilesAreClearErrors)
{
  TinyEnvironment env;
  Trainer trainer(test::smallAgent(), test::smallTraining(dir_.file("other"), 6), env);
  const std::string bad = dir_.file("bad.pt");

  std::string flipped = bytes_;
  flipped[flipped.size() / 2] ^= 0x40;
  test::writeFile(bad, flipped);
  std::string e = checkpointErrorOf([&] { trainer.resume(bad); });
  EXPECT_TRUE(contains(e, "checksum")) << e;
  EXPECT_TRUE(contains(e, bad)) << e;

  test::writeFile(bad, bytes_.substr(0, bytes_.size() - 1000));
  e = checkpointErrorOf([&] { trainer.resume(bad); });
  EXPECT_TRUE(contains(e, "truncated")) << e;

  test::writeFile(bad, bytes_.substr(0, 40));  // inside the header
  e = checkpointErrorOf([&] { trainer.resume(bad); });
  EXPECT_TRUE(contains(e, "truncated") || contains(e, "corrupt")) << e;

  test::writeFile(bad, "");
  e = checkpointErrorOf([&] { trainer.resume(bad); });
  EXPECT_TRUE(contains(e, "not a snake_ddqn checkpoint")) << e;

  test::writeFile(bad, "PK\x03\x04 some zip that is not ours\n");
  e = checkpointErrorOf([&] { trainer.resume(bad); });
  EXPECT_TRUE(contains(e, "not a snake_ddqn checkpoint")) << e;

  std::string future = bytes_;
  future.replace(future.find("CHECKPOINT 1"), 12, "CHECKPOINT 9");
  test::writeFile(bad, future);
  e = checkpointErrorOf([&] { trainer.resume(bad); });
  EXPECT_TRUE(contains(e, "format version 9")) << e;

  e = checkpointErrorOf([&] { trainer.resume(dir_.file("missing.pt")); });
  EXPECT_TRUE(contains(e, "cannot open")) << e;

  // The same errors from the evaluation side.
  test::writeFile(bad, flipped);
  EXPECT_TRUE(contains(checkpointErrorOf([&] { GreedyPolicy::load(bad); }), "checksum"));
  EXPECT_TRUE(contains(checkpointErrorOf([&] { readCheckpointInfo(bad); }), "checksum"));

  // A failed resume leaves the trainer as it was: it still runs from scratch.
  EXPECT_EQ(trainer.episode(), 0);
  EXPECT_EQ(trainer.totalSteps(), 0);
  trainer.run();
  EXPECT_EQ(trainer.episode(), 6);
}

TEST_F(CheckpointTest, RandomBytesAndOlderFormatsAreClearErrors)
{
  TinyEnvironment env;
  Trainer trainer(test::smallAgent(), test::smallTraining(dir_.file("other"), 6), env);
  const std::string bad = dir_.file("bad.pt");
  const auto expectRefused = [&](const std::string& bytes, const std::string& why) {
    test::writeFile(bad, bytes);
    std::string e = checkpointErrorOf([&] { trainer.resume(bad); });
    EXPECT_TRUE(contains(e, bad) && contains(e, why)) << e;
    e = checkpointErrorOf([&] { GreedyPolicy::load(bad); });
    EXPECT_TRUE(contains(e, bad) && contains(e, why)) << e;
    e = checkpointErrorOf([&] { readCheckpointInfo(bad); });
    EXPECT_TRUE(contains(e, why)) << e;
  };

  std::mt19937_64 rng(7);
  std::string noise(1 << 20, '\0');
  for (char& c : noise)
    c = static_cast<char>(rng());
  expectRefused(noise, "not a snake_ddqn checkpoint");
  // Random bytes behind a header whose size and checksum hold: torch's zip reader must not see them.
  expectRefused(headerFor(noise) + noise, "not a valid archive");
  // A zip that is almost ours: the archive cut in the middle, re-checksummed.
  const std::string half = payloadOf(bytes_).substr(0, bytes_.size() / 2);
  expectRefused(headerFor(half) + half, "not a valid archive");
  // Before the header existed a checkpoint was torch's archive alone (what torch::save writes).
  expectRefused(payloadOf(bytes_), "not a snake_ddqn checkpoint");
  // An older (or newer) header version.
  expectRefused(headerFor(payloadOf(bytes_), 0) + payloadOf(bytes_), "checkpoint format version 0: expected 1");

  // A huge file (sparse: nothing written) or a directory: refused before reading.
  test::writeFile(bad, bytes_);
  std::filesystem::resize_file(bad, kMaxCheckpointBytes + 1);
  std::string e = checkpointErrorOf([&] { trainer.resume(bad); });
  EXPECT_TRUE(contains(e, std::to_string(kMaxCheckpointBytes + 1) + " bytes")) << e;
  std::filesystem::remove(bad);
  std::filesystem::create_directories(bad);
  e = checkpointErrorOf([&] { GreedyPolicy::load(bad); });
  EXPECT_TRUE(contains(e, "is a directory")) << e;
  std::filesystem::remove(bad);

  // None of it changed the trainer.
  EXPECT_EQ(trainer.episode(), 0);
  // The rewriting itself keeps a good file good.
  test::writeFile(bad, rewritten(bytes_, [](const std::string&, std::string&) {}));
  trainer.resume(bad);
  EXPECT_EQ(trainer.episode(), 6);
}

TEST_F(CheckpointTest, TorchScriptCodeInACheckpointIsNeverRun)
{
  // torch's loader compiles the archive's code/ sources and, while unpickling, calls __setstate__ of a class
  // that has __getstate__ and __setstate__: with torch's loader alone the print below runs (tried with
  // libtorch 1.13.1). A forged checkpoint (checksum recomputed) with any method is refused before torch
  // parses anything.
  TinyEnvironment env;
  Trainer trainer(test::smallAgent(), test::smallTraining(dir_.file("other"), 6), env);
  const std::string forged = dir_.file("forged.pt");
  std::string edited;
  test::writeFile(forged, rewritten(bytes_, [&](const std::string& name, std::string& data) {
                    if (name.rfind("code/", 0) == 0 && contains(data, "recent_rewards : Tensor"))
                    {
                      data += "  def __getstate__(self) -> Dict[str, Tensor]:\n"
                              "    return {\"r\": self.recent_rewards}\n"
                              "  def __setstate__(self, state: Dict[str, Tensor]) -> None:\n"
                              "    print(\"code from the checkpoint ran\")\n";
                      edited = name;
                    }
                  }));
  ASSERT_NE(edited, "");
  for (const std::string& e : { checkpointErrorOf([&] { trainer.resume(forged); }), checkpointErrorOf([&] { GreedyPolicy::load(forged); }),
                                checkpointErrorOf([&] { readCheckpointInfo(forged); }) })
  {
    EXPECT_TRUE(contains(e, "holds TorchScript code")) << e;
    EXPECT_TRUE(contains(e, edited + " line")) << e;
    EXPECT_TRUE(contains(e, "def __getstate__")) << e;
  }
  // A free function is code too, even if nothing calls it.
  test::writeFile(forged, rewritten(bytes_, [&](const std::string& name, std::string& data) {
                    if (name == "code/__torch__/___torch_mangle_9.py")
                      data = "def f(x: int) -> int:\n  return x\n" + data;
                  }));
  EXPECT_TRUE(contains(checkpointErrorOf([&] { readCheckpointInfo(forged); }), "holds TorchScript code"));
  EXPECT_EQ(trainer.episode(), 0);
}

TEST_F(CheckpointTest, NonFiniteWeightsAreRefused)
{
  // A forged or diverged file whose network holds NaN: refused by name, not turned into a NaN policy.
  TinyEnvironment env;
  Trainer trainer(test::smallAgent(), test::smallTraining(dir_.file("other"), 6), env);
  const std::string nan_file = dir_.file("nan.pt");
  int poisoned = 0;
  test::writeFile(nan_file, rewritten(bytes_, [&](const std::string& name, std::string& data) {
                    // fc2.bias (3 floats) of both nets and its Adam moments: the only 12-byte tensors.
                    if (name.rfind("data/", 0) == 0 && data.size() == 12)
                    {
                      const float nan = std::numeric_limits<float>::quiet_NaN();
                      for (int i = 0; i < 3; ++i)
                        std::memcpy(&data[i * sizeof(float)], &nan, sizeof(float));
                      ++poisoned;
                    }
                  }));
  ASSERT_GE(poisoned, 2);
  std::string e = checkpointErrorOf([&] { trainer.resume(nan_file); });
  EXPECT_TRUE(contains(e, "fc2.bias") && contains(e, "NaN")) << e;
  e = checkpointErrorOf([&] { GreedyPolicy::load(nan_file); });
  EXPECT_TRUE(contains(e, "fc2.bias") && contains(e, "NaN")) << e;
  EXPECT_EQ(trainer.episode(), 0);
}

TEST_F(CheckpointTest, ResumingAnotherNetworkShapeIsAClearError)
{
  TinyEnvironment env;
  AgentConfig other = test::smallAgent();
  other.network.hidden_units = 32;
  Trainer trainer(other, test::smallTraining(dir_.file("other"), 6), env);
  const std::string e = checkpointErrorOf([&] { trainer.resume(checkpoint_); });
  EXPECT_TRUE(contains(e, "fc 64")) << e;
  EXPECT_TRUE(contains(e, "fc 32")) << e;
  EXPECT_TRUE(contains(e, "differs")) << e;

  // A header that lies about the shape (the payload checksum still holds): the stored tensors are checked
  // one by one before anything is copied, instead of torch::load silently adopting their shape.
  std::string lying = bytes_;
  lying.replace(lying.find("arch 6 121 32 2 2 64 3"), 22, "arch 6 121 32 2 2 32 3");
  test::writeFile(dir_.file("lying.pt"), lying);
  const std::string e2 = checkpointErrorOf([&] { trainer.resume(dir_.file("lying.pt")); });
  EXPECT_TRUE(contains(e2, "fc1.weight")) << e2;
  EXPECT_TRUE(contains(e2, "[64, 5760]")) << e2;
  EXPECT_EQ(trainer.episode(), 0);
  EXPECT_TRUE(contains(checkpointErrorOf([&] { GreedyPolicy::load(dir_.file("lying.pt")); }), "fc1.weight"));

  AgentConfig conv = test::smallAgent();
  conv.network.conv_channels = 16;
  Trainer trainer2(conv, test::smallTraining(dir_.file("other2"), 6), env);
  EXPECT_TRUE(contains(checkpointErrorOf([&] { trainer2.resume(checkpoint_); }), "conv 32"));
}

TEST_F(CheckpointTest, AtomicWrites)
{
  TinyEnvironment env;
  Trainer trainer(test::smallAgent(), test::smallTraining(dir_.file("other"), 6), env);
  trainer.resume(checkpoint_);
  trainer.saveCheckpoint(dir_.file("ref.pt"));
  const std::string reference = test::readFile(dir_.file("ref.pt"));
  // Into a new nested directory.
  trainer.saveCheckpoint(dir_.file("a/b/c.pt"));
  EXPECT_TRUE(test::readFile(dir_.file("a/b/c.pt")) == reference);
  // Overwriting keeps a complete file; no temporaries remain.
  trainer.saveCheckpoint(dir_.file("a/b/c.pt"));
  EXPECT_TRUE(test::readFile(dir_.file("a/b/c.pt")) == reference);
  for (const auto& entry : std::filesystem::directory_iterator(dir_.file("a/b")))
    EXPECT_EQ(entry.path().filename(), "c.pt");
  // A target that cannot be replaced (a directory) fails cleanly and leaves no temporary behind.
  std::filesystem::create_directories(dir_.file("a/b/dir.pt/x"));
  const std::string e = checkpointErrorOf([&] { trainer.saveCheckpoint(dir_.file("a/b/dir.pt")); });
  EXPECT_TRUE(contains(e, "dir.pt")) << e;
  for (const auto& entry : std::filesystem::directory_iterator(dir_.file("a/b")))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  // A parent that is a file.
  EXPECT_NE(checkpointErrorOf([&] { trainer.saveCheckpoint(dir_.file("a/b/c.pt/x.pt")); }), "");
  EXPECT_TRUE(test::readFile(dir_.file("a/b/c.pt")) == reference);
}

TEST(CheckpointOfRows, ObservationsOfSeveralCodesAreStoredAsCodesAndResumeExactly)
{
  TempDir dir("checkpoint_rows");
  TinyRowsEnvironment env;
  Trainer trainer(test::smallAgent(), test::smallTraining(dir.file("run"), 6), env);
  trainer.run();
  const std::string latest = dir.file("run/latest.pt");
  // The replay holds 6 codes per observation, flat.
  torch::serialize::InputArchive archive;
  readCheckpointFile(latest, archive);
  torch::serialize::InputArchive replay = checkpointSection(archive, "replay", latest);
  c10::IValue codes;
  ASSERT_TRUE(replay.try_read("codes", codes));
  EXPECT_EQ(codes.toInt(), 6);
  const CheckpointInfo info = readCheckpointInfo(latest);
  EXPECT_EQ(checkpointTensor(replay, "state", latest, torch::kInt16).numel(), 6 * info.replay_size);
  // Bit-exact round trip, and a resumed run continues like an uninterrupted one.
  TinyRowsEnvironment env_again, env_full, env_resumed;
  Trainer restored(test::smallAgent(), test::smallTraining(dir.file("run"), 6), env_again);
  restored.resume(latest);
  restored.saveCheckpoint(dir.file("again.pt"));
  EXPECT_TRUE(test::readFile(dir.file("again.pt")) == test::readFile(latest));
  Trainer full(test::smallAgent(), test::smallTraining(dir.file("full"), 12), env_full);
  const std::vector<StepRecord> all = steps(full);
  Trainer resumed(test::smallAgent(), test::smallTraining(dir.file("resumed"), 12), env_resumed);
  resumed.resume(latest);
  const std::vector<StepRecord> rest = steps(resumed);
  ASSERT_EQ(static_cast<long long>(all.size()), info.total_steps + static_cast<long long>(rest.size()));
  for (std::size_t i = 0; i < rest.size(); ++i)
  {
    ASSERT_EQ(all[info.total_steps + i].action, rest[i].action) << "step " << rest[i].step;
    ASSERT_EQ(all[info.total_steps + i].loss, rest[i].loss) << "step " << rest[i].step;
  }
  // The greedy policy of the checkpoint evaluates the network on the encoded rows.
  GreedyPolicy policy = GreedyPolicy::load(latest, env.encoder());
  for (int bin = 0; bin < kStateBins; bin += 7)
  {
    const Observation o = TinyRowsEnvironment::rows(Observation(bin));
    EXPECT_EQ(policy.act(o), trainer.greedyAction(o)) << "bin " << bin;
    const std::vector<double> q = policy.qValues(o);
    EXPECT_EQ(std::max_element(q.begin(), q.end()) - q.begin(), policy.act(o));
  }
  EXPECT_THROW(policy.act(Observation(3)), std::out_of_range);
  // Another observation of the same shape (codes that mean something else) is refused, not misread.
  EXPECT_EQ(info.observation, "bin_rows");
  const auto history = std::make_shared<BinRowsEncoder>(kStateRows, "history");
  const std::string wrong = checkpointErrorOf([&] { GreedyPolicy::load(latest, history); });
  EXPECT_TRUE(contains(wrong, "trained on the observation 'bin_rows': expected 'history'")) << wrong;
  // The paper's task refuses to resume this run: another observation (and 6 codes per observation).
  TinyEnvironment paper;
  Trainer other(test::smallAgent(), test::smallTraining(dir.file("other"), 6), paper);
  const std::string e = checkpointErrorOf([&] { other.resume(latest); });
  EXPECT_TRUE(contains(e, "trained on the observation 'bin_rows': expected 'paper'")) << e;
}

TEST_F(CheckpointTest, GreedyPolicyOfACheckpoint)
{
  TinyEnvironment env;
  Trainer trainer(test::smallAgent(), test::smallTraining(dir_.file("other"), 6), env);
  trainer.resume(checkpoint_);
  GreedyPolicy policy = GreedyPolicy::load(checkpoint_);
  EXPECT_EQ(policy.encoder().rowReplicatedCodes(), 121);  // the table of the paper's 121 beta bins
  EXPECT_EQ(policy.actionCount(), 3);
  EXPECT_EQ(policy.info().episode, 6);
  EXPECT_EQ(policy.info().shape.flattenSize(), 5760);
  for (int bin = 0; bin < kStateBins; ++bin)
  {
    EXPECT_EQ(policy.act(Observation(bin)), trainer.greedyAction(Observation(bin))) << "bin " << bin;
    const std::vector<double> q = policy.qValues(Observation(bin));
    ASSERT_EQ(q.size(), 3u);
    EXPECT_EQ(std::max_element(q.begin(), q.end()) - q.begin(), policy.act(Observation(bin)));
    EXPECT_EQ(policy.selectAction(Observation(bin), EnvironmentInfo{}), policy.act(Observation(bin)));
  }
  EXPECT_THROW(policy.act(Observation(121)), std::out_of_range);
  EXPECT_THROW(policy.act(Observation(-1)), std::out_of_range);
  EXPECT_THROW(policy.act(Observation{ 1, 2 }), std::out_of_range);
  EvaluationConfig evaluation;
  evaluation.max_episode_steps = 20;
  const EpisodeOutcome e = Evaluator(env, policy, evaluation).runSeededEpisode(11);
  EXPECT_GE(e.steps, 1);
  EXPECT_LE(e.steps, 20);
}

}  // namespace
}  // namespace snake_ddqn
