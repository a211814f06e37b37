// The CSV logs of a training run: the column tables (names in file order, each value from its record field)
// and the bytes a row becomes (CsvLog's number format).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "snake_ddqn/rl/training/training_log.h"

namespace snake_ddqn
{
namespace
{
namespace fs = std::filesystem;

std::string read(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// The episode's terrain, one column per parameter of terrains.yaml, in its order.
const std::string kTerrainColumns =
    "terrain_friction,terrain_anisotropy_along,terrain_anisotropy_side,terrain_rolling_friction,"
    "terrain_spinning_friction,terrain_restitution,terrain_linear_damping,terrain_angular_damping,"
    "terrain_contact_stiffness,terrain_contact_damping";

std::string join(const std::vector<std::string>& names)
{
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ",") + n;
  return out;
}

StepRecord stepRecord(long long step, int episode, int action, double reward, double epsilon, double loss,
                      double max_q)
{
  StepRecord s;
  s.step = step;
  s.episode = episode;
  s.action = action;
  s.reward = reward;
  s.epsilon = epsilon;
  s.loss = loss;
  s.max_q = max_q;
  return s;
}

TEST(TrainingLog, ColumnsAreTheFilesColumnsInOrder)
{
  EXPECT_EQ(join(columnNames(stepLogColumns())), "step,episode,action,reward,epsilon,loss,max_q");
  EXPECT_EQ(join(columnNames(episodeLogColumns())),
            "episode,total_steps,epsilon,reward,steps,reached_goal,truncated,failed,mean_loss,mean_max_q,wall_time,"
            "sim_time,collision_steps," + kTerrainColumns);
}

TEST(TrainingLog, EachColumnReadsItsOwnField)
{
  const StepRecord s = stepRecord(123456789012LL, 7, 2, -1.25, 0.5, 0.125, 3.0);
  const double step_values[] = { 123456789012.0, 7, 2, -1.25, 0.5, 0.125, 3.0 };
  ASSERT_EQ(stepLogColumns().size(), 7u);
  for (std::size_t i = 0; i < 7; ++i)
    EXPECT_EQ(stepLogColumns()[i].value(s), step_values[i]) << stepLogColumns()[i].name;

  EpisodeRecord e;
  e.episode = 3;
  e.total_steps = 300;
  e.epsilon = 0.75;
  e.reward = -42.5;
  e.steps = 100;
  e.reached_goal = false;
  e.truncated = true;
  e.failed = false;
  e.mean_loss = 0.25;
  e.mean_max_q = -2.5;
  e.wall_time = 1.5;
  e.sim_time = 60.0;
  e.collision_steps = 4;
  e.terrain_parameters = { 0.5, 0.15, 1.0, 0.01, 0.02, 0.03, 1.0, 2.0, 3000.0, 100.0 };
  const double episode_values[] = { 3,   300, 0.75, -42.5, 100,  0,    1,    0,   0.25, -2.5,   1.5,
                                    60., 4,   0.5,  0.15,  1.0,  0.01, 0.02, 0.03, 1.0, 2.0, 3000.0, 100.0 };
  ASSERT_EQ(episodeLogColumns().size(), 23u);
  for (std::size_t i = 0; i < 23; ++i)
    EXPECT_EQ(episodeLogColumns()[i].value(e), episode_values[i]) << episodeLogColumns()[i].name;
  // An environment without a terrain: NaN in every terrain column.
  e.terrain_parameters.clear();
  for (std::size_t i = 13; i < 23; ++i)
    EXPECT_TRUE(std::isnan(episodeLogColumns()[i].value(e))) << episodeLogColumns()[i].name;
}

TEST(TrainingLog, RowsKeepTheNumberFormat)
{
  const fs::path dir = fs::temp_directory_path() / ("snake_ddqn_training_log_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    TrainingLog log(dir.string(), true);
    // A warm-up step: no gradient step, so no loss.
    log.write(stepRecord(1, 1, 2, -1.1000000000000001, 0.99995500000000004, std::numeric_limits<double>::quiet_NaN(),
                         0.0123456789));
    EpisodeRecord e;
    e.episode = 1;
    e.total_steps = 100;
    e.reached_goal = true;
    e.mean_loss = std::numeric_limits<double>::quiet_NaN();
    e.wall_time = 0.5;
    log.write(e);
    log.flush(false);
  }
  EXPECT_EQ(read((dir / "steps.csv").string()),
            "step,episode,action,reward,epsilon,loss,max_q\n1,1,2,-1.1,0.999955,nan,0.0123456789\n");
  EXPECT_EQ(read((dir / "episodes.csv").string()),
            "episode,total_steps,epsilon,reward,steps,reached_goal,truncated,failed,mean_loss,mean_max_q,wall_time,"
            "sim_time,collision_steps," + kTerrainColumns +
                "\n1,100,0,0,0,1,0,0,nan,0,0.5,0,0,nan,nan,nan,nan,nan,nan,nan,nan,nan,nan\n");
  fs::remove_all(dir);
}

TEST(TrainingLog, ALogOfOtherColumnsIsNotAppendedTo)
{
  const fs::path dir = fs::temp_directory_path() / ("snake_ddqn_training_log_old_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // episodes.csv of a version without the terrain columns.
  const std::string old = "episode,total_steps,epsilon,reward,steps,reached_goal,truncated,failed,mean_loss,"
                          "mean_max_q,wall_time,sim_time\n1,100,0,0,0,1,0,0,nan,0,0.5,0\n";
  std::ofstream((dir / "episodes.csv").string()) << old;
  try
  {
    TrainingLog log(dir.string(), false);
    ADD_FAILURE() << "appended to a log of other columns";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("episodes.csv: its columns are 'episode,total_steps"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("start a new run"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read((dir / "episodes.csv").string()), old);  // untouched
  // The same columns: appended to.
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    TrainingLog log(dir.string(), false);
    log.write(EpisodeRecord());
    log.flush(false);
  }
  EXPECT_NO_THROW(TrainingLog(dir.string(), false));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace snake_ddqn
