// RunDirectory: the lock, the refusal of a directory that holds a run, the clean-up after a killed writer,
// the probe write and the trimming of a resumed run's logs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/rl/training/run_directory.h"
#include "config_test_util.h"

namespace snake_ddqn
{
namespace
{
namespace fs = std::filesystem;

class RunDirectoryTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    root_ = fs::temp_directory_path() / ("snake_ddqn_run_directory_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string dir(const std::string& name) const { return (root_ / name).string(); }

  static void write(const std::string& path, const std::string& text)
  {
    std::ofstream(path, std::ios::binary) << text;
  }
  /// Directory `name` holding `files` (name, contents); returns its path.
  std::string withFiles(const std::string& name,
                        std::initializer_list<std::pair<std::string, std::string>> files) const
  {
    fs::create_directories(dir(name));
    for (const auto& f : files)
      write(dir(name) + "/" + f.first, f.second);
    return dir(name);
  }
  static std::string read(const std::string& path)
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
  }
  /// A probe writer that records its path and writes a small file there.
  RunDirectory::ProbeWriter probe(std::string& written)
  {
    return [&written](const std::string& path) {
      written = path;
      write(path, "probe");
    };
  }

  fs::path root_;
};

TEST_F(RunDirectoryTest, CreatesLocksProbesAndOpensTheLogs)
{
  RunDirectory run(dir("a/b"));
  std::string probed;
  const OutputDirReport report = run.open(nullptr, true, probe(probed));
  EXPECT_TRUE(run.isOpen());
  EXPECT_EQ(probed, dir("a/b") + "/.write_probe.pt");
  EXPECT_FALSE(fs::exists(probed)) << "the probe checkpoint is removed";
  EXPECT_TRUE(fs::exists(dir("a/b") + "/.lock"));
  EXPECT_TRUE(report.removed_temporaries.empty());
  run.log().write(StepRecord());
  run.log().write(EpisodeRecord());
  run.log().flush(true);
  EXPECT_EQ(read(dir("a/b") + "/steps.csv"), "step,episode,action,reward,epsilon,loss,max_q\n0,0,0,0,0,0,0\n");
  EXPECT_NE(read(dir("a/b") + "/episodes.csv").find("episode,total_steps,"), std::string::npos);
  // Later calls return the first report and probe nothing.
  probed.clear();
  run.open(nullptr, true, probe(probed));
  EXPECT_TRUE(probed.empty());
}

TEST_F(RunDirectoryTest, WithoutAStepLogThereIsNoStepsCsv)
{
  RunDirectory run(dir("quiet"));
  std::string probed;
  run.open(nullptr, false, probe(probed));
  run.log().write(StepRecord());
  run.log().flush(false);
  EXPECT_FALSE(fs::exists(dir("quiet") + "/steps.csv"));
  EXPECT_TRUE(fs::exists(dir("quiet") + "/episodes.csv"));
}

TEST_F(RunDirectoryTest, ASecondUserOfTheDirectoryIsRefusedUntilTheFirstIsGone)
{
  std::string probed;
  {
    RunDirectory first(dir("shared"));
    first.open(nullptr, true, probe(probed));
    RunDirectory second(dir("shared"));
    const std::string message = test::errorOf([&] { second.open(nullptr, true, probe(probed)); });
    EXPECT_NE(message.find("a directory no other training process uses"), std::string::npos) << message;
    EXPECT_FALSE(second.isOpen());
  }
  RunDirectory third(dir("shared"));
  const ResumePoint point{ 0, 0 };
  EXPECT_NO_THROW(third.open(&point, true, probe(probed)));
}

/// The header line of a log of these columns (a log of other columns is refused on resume).
template <class Record>
std::string header(const std::vector<LogColumn<Record>>& columns)
{
  std::string line;
  for (const std::string& name : columnNames(columns))
    line += (line.empty() ? "" : ",") + name;
  return line + "\n";
}

TEST_F(RunDirectoryTest, ADirectoryHoldingARunIsRefusedUnlessResumedAndTheLockIsReleased)
{
  withFiles("old", { { "best.pt", "x" }, { "episodes.csv", header(episodeLogColumns()) } });
  std::string probed;
  RunDirectory run(dir("old"));
  const std::string message = test::errorOf([&] { run.open(nullptr, true, probe(probed)); });
  EXPECT_NE(message.find("already holds a run (best.pt, episodes.csv)"), std::string::npos) << message;
  EXPECT_TRUE(probed.empty());
  EXPECT_FALSE(run.isOpen());
  // The refusal released the lock: a resuming user gets the directory.
  RunDirectory resumed(dir("old"));
  const ResumePoint point{ 0, 0 };
  EXPECT_NO_THROW(resumed.open(&point, true, probe(probed)));
  EXPECT_EQ(read(dir("old") + "/best.pt"), "x");
}

TEST_F(RunDirectoryTest, RemovesTheTemporariesOfAKilledWriter)
{
  withFiles("killed", { { ".latest.pt.tmp-12345", "half" }, { "keep.tmp-1", "not ours: no leading dot" } });
  std::string probed;
  RunDirectory run(dir("killed"));
  const OutputDirReport report = run.open(nullptr, true, probe(probed));
  ASSERT_EQ(report.removed_temporaries.size(), 1u);
  EXPECT_EQ(report.removed_temporaries[0], ".latest.pt.tmp-12345");
  EXPECT_FALSE(fs::exists(dir("killed") + "/.latest.pt.tmp-12345"));
  EXPECT_TRUE(fs::exists(dir("killed") + "/keep.tmp-1"));
}

TEST_F(RunDirectoryTest, AFailedProbeNamesTheDirectoryAndLeavesItUnlocked)
{
  RunDirectory run(dir("full"));
  const std::string message = test::errorOf([&] {
    run.open(nullptr, true, [](const std::string& path) { throw ConfigError(path + ": No space left on device"); });
  });
  EXPECT_NE(message.find("training: key 'output_dir': value '" + dir("full") + "' is invalid: expected a directory "
                         "with room for checkpoints: the probe write failed: "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  std::string probed;
  RunDirectory again(dir("full"));
  EXPECT_NO_THROW(again.open(nullptr, true, probe(probed)));
}

TEST_F(RunDirectoryTest, AnUncreatableDirectoryIsRefused)
{
  write(dir("a_file"), "x");
  RunDirectory run(dir("a_file") + "/run");
  std::string probed;
  const std::string message = test::errorOf([&] { run.open(nullptr, true, probe(probed)); });
  EXPECT_NE(message.find("expected a directory that can be created"), std::string::npos) << message;
}

TEST_F(RunDirectoryTest, ResumingTrimsTheLogsToTheCheckpoint)
{
  const std::string episodes = header(episodeLogColumns());
  const std::string steps = header(stepLogColumns());
  withFiles("resumed", { { "latest.pt", "x" },
                         { "episodes.csv", episodes + "1,10\n2,20\n3,30\n4,40\n5,5" },  // 5: cut off
                         { "steps.csv", steps + "19,2\n20,2\n21,3\n22,3\n" } });
  RunDirectory run(dir("resumed"));
  const ResumePoint point{ 2, 20 };
  std::string probed;
  const OutputDirReport report = run.open(&point, true, probe(probed));
  EXPECT_EQ(report.episode_rows_dropped, 3);
  EXPECT_EQ(report.step_rows_dropped, 2);
  EXPECT_EQ(read(dir("resumed") + "/episodes.csv"), episodes + "1,10\n2,20\n");
  EXPECT_EQ(read(dir("resumed") + "/steps.csv"), steps + "19,2\n20,2\n");
  // The logs continue after the kept rows, without a second header.
  StepRecord step;
  step.step = 21;
  step.episode = 3;
  run.log().write(step);
  run.log().flush(false);
  EXPECT_EQ(read(dir("resumed") + "/steps.csv"), steps + "19,2\n20,2\n21,3,0,0,0,0,0\n");
}

TEST_F(RunDirectoryTest, TheValidationLogIsPartOfTheRun)
{
  const std::string validation = header(validationLogColumns());
  EXPECT_EQ(validation, "episode,total_steps,episodes,successes,mean_reward,mean_steps,new_best,wall_time\n");
  withFiles("validated", { { "validation.csv", validation + "25,900,20,20,80,11\n50,1800,20,19,70,12\n" } });
  std::string probed;
  {
    RunDirectory fresh(dir("validated"));
    const std::string message = test::errorOf([&] { fresh.open(nullptr, true, probe(probed), true); });
    EXPECT_NE(message.find("already holds a run (validation.csv)"), std::string::npos) << message;
  }
  RunDirectory run(dir("validated"));
  const ResumePoint point{ 40, 1500 };
  const OutputDirReport report = run.open(&point, false, probe(probed), /*validation_log=*/true);
  EXPECT_EQ(report.validation_rows_dropped, 1);
  ValidationRecord v;
  v.episode = 50;
  v.successes = 3;
  run.log().write(v);
  run.log().flush(false);
  EXPECT_EQ(read(dir("validated") + "/validation.csv"), validation + "25,900,20,20,80,11\n50,0,0,3,0,0,0,0\n");
}

TEST(TrimCsv, KeepsAFileWithNothingToDropAsItIs)
{
  const std::string path =
      (fs::temp_directory_path() / ("snake_ddqn_trim_" + std::to_string(::getpid()) + ".csv")).string();
  std::ofstream(path, std::ios::binary) << "a,b\n1,2\n";
  EXPECT_EQ(trimCsv(path, 1.0), 0);
  EXPECT_EQ(trimCsv(path + ".absent", 1.0), 0);
  // A row whose first column is not a number cuts the file there.
  std::ofstream(path, std::ios::binary) << "a,b\n1,2\nx,3\n1,4\n";
  EXPECT_EQ(trimCsv(path, 5.0), 2);
  fs::remove(path);
}

}  // namespace
}  // namespace snake_ddqn
