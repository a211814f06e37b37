// scripts/make_obstacle_table.py, the last step of scripts/run.sh --task obstacles: per row (a layout on a terrain,
// a named map) the learned policy's success as mean and spread over seeds, success without contact, collision steps
// and steps, the baselines beside it, the planner's counts per episode where it ran; a row a seed did not evaluate
// fails naming it. And run.sh's refusals of a bad --task.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "process_util.h"

namespace
{
const char* const kTerrains[] = { "concrete", "default", "metallic", "mud", "wooden" };

class ObstacleTableScript : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = std::filesystem::temp_directory_path() / ("snake_ddqn_test_obstacle_table_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // One summary row as evaluate_node writes it, under <run>/eval/<layout>/<policy>/, and its 50 episodes: the first
  // `successes` reached the goal, the first `clean` of them with no collision step.
  void writeSummary(const std::string& run, const std::string& layout, const std::string& policy,
                    const std::string& terrain, int successes, int clean, double collision_steps, double steps)
  {
    const auto eval_dir = dir_ / run / "eval" / layout / policy;
    std::filesystem::create_directories(eval_dir);
    std::ofstream out(eval_dir / (terrain + "_summary.csv"));
    out << "terrain,policy,episodes,successes,failures,efficiency,mean_reward,mean_steps,mean_success_steps,"
           "total_sim_time,total_wall_time,mean_collision_steps\n"
        << terrain << "," << policy << ",50," << successes << ",0," << successes / 50.0 << ",10," << steps << ","
        << steps << ",600,20," << collision_steps << "\n";
    std::ofstream episodes(eval_dir / (terrain + "_episodes.csv"));
    episodes << "terrain,policy,episode,seed,reached_goal,failed,steps,reward,sim_time,wall_time,final_distance,"
                "collision_steps\n";
    for (int i = 0; i < 50; ++i)
      episodes << terrain << "," << policy << "," << i + 1 << ",7," << (i < successes) << ",0,20,1.0,20,0.1,"
               << (i < successes ? 0.5 : 2.0) << "," << (i < clean ? 0 : 3) << "\n";
  }

  // The planner's counts of those 50 episodes, as the evaluation writes them beside the summary when it ran:
  // episode i (0-based) with `plans` + i % 2 searches, i % 5 fallback actions, one recovery in every tenth and
  // i % 3 grid path actions (0, 1, 2, ..., 0, 1: mean 49 / 50); without `grid_path` as files written before
  // that count.
  void writeNavigation(const std::string& run, const std::string& layout, const std::string& policy,
                       const std::string& terrain, int plans, bool grid_path = true)
  {
    std::ofstream out(dir_ / run / "eval" / layout / policy / (terrain + "_navigation.csv"));
    out << "terrain,policy,episode,seed,plans,fallback_actions,recoveries" << (grid_path ? ",grid_path_actions" : "")
        << "\n";
    for (int i = 0; i < 50; ++i)
    {
      out << terrain << "," << policy << "," << i + 1 << ",7," << plans + i % 2 << "," << i % 5 << ","
          << (i % 10 == 0);
      if (grid_path)
        out << "," << i % 3;
      out << "\n";
    }
  }

  void writeAll(bool skip_one)
  {
    for (const char* terrain : kTerrains)
      for (const char* run : { "seed_1", "seed_2" })
        if (!(skip_one && std::string(run) == "seed_2" && std::string(terrain) == "wooden"))
          writeSummary(run, "random_static", "checkpoint", terrain, std::string(run) == "seed_1" ? 50 : 48,
                       std::string(run) == "seed_1" ? 40 : 30, 0.5, 20);
    for (const char* terrain : kTerrains)
      for (const char* policy : { "heuristic", "avoider" })
        writeSummary("baselines", "random_static", policy, terrain, 45, 5, 2.25, 18);
    for (const char* terrain : { "mud", "default" })
    {
      for (const char* run : { "seed_1", "seed_2" })
        writeSummary(run, "wall_gap", "checkpoint", terrain, 47, 20, 1.0, 40);
      for (const char* policy : { "heuristic", "avoider" })
        writeSummary("baselines", "wall_gap", policy, terrain, 10, 0, 30.0, 90);
    }
    writeNavigation("seed_1", "wall_gap", "checkpoint", "default", 20);
    writeNavigation("seed_2", "wall_gap", "checkpoint", "default", 30);
    writeNavigation("baselines", "wall_gap", "heuristic", "default", 40, false);
  }

  snake_ddqn::test::ProcessResult run()
  {
    return snake_ddqn::test::runProcess({ "/usr/bin/python3",
                                          std::string(SNAKE_DDQN_SOURCE_DIR) + "/scripts/make_obstacle_table.py",
                                          "--results", dir_.string(), "--terrain", "mud", "--layouts",
                                          "random_static", "--maps", "wall_gap", "--map-terrains", "mud default",
                                          "--out-csv",
                                          (dir_ / "obstacles.csv").string() });
  }

  std::filesystem::path dir_;
};

TEST_F(ObstacleTableScript, MeanAndSpreadOverSeedsBesideTheBaselines)
{
  writeAll(false);
  const auto r = run();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // (100% + 96%) / 2 = 98%, spread 96..100%, std 2 points; without contact (40 + 30) / 2 / 50 = 70%.
  EXPECT_NE(r.out.find("| random_static | wooden | checkpoint | 98% | 96%..100%, std 2.0 pts | 100% / 96% | 70% | 0.50 | "
                       "20.0 |"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| random_static | wooden | avoider | 90% |  |  | 10% | 2.25 | 18.0 |"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| wall_gap | mud | checkpoint | 94% | 94%..94%, std 0.0 pts | 94% / 94% | 40% |"),
            std::string::npos)
      << r.out;
  // Without the planner's file the counts stay empty.
  EXPECT_NE(r.out.find("| wall_gap | mud | heuristic | 20% |  |  | 0% | 30.00 | 90.0 |  |  |  |  |"), std::string::npos)
      << r.out;
  // Plans: seed 1 20.5 (20 and 21 alternate), seed 2 30.5, mean 25.5; fallbacks (0+1+2+3+4) / 5 = 2.0; recoveries
  // 5 of 50 = 0.1; grid path actions 49 / 50 = 0.98.
  EXPECT_NE(r.out.find("| wall_gap | default | checkpoint | 94% | 94%..94%, std 0.0 pts | 94% / 94% | 40% | 1.00 | 40.0 | "
                       "25.5 | 2.0 | 0.1 | 1.0 |"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| wall_gap | default | heuristic | 20% |  |  | 0% | 30.00 | 90.0 | 40.5 | 2.0 | 0.1 |  |"),
            std::string::npos)
      << r.out;
  // A map's rows on each terrain of --map-terrains, the training terrain's first.
  EXPECT_LT(r.out.find("| wall_gap | mud | checkpoint"), r.out.find("| wall_gap | default | checkpoint")) << r.out;
  std::ifstream csv(dir_ / "obstacles.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "layout,terrain,policy,runs,success_mean,success_min,success_max,contact_free_success,collision_steps,"
                    "mean_steps,plans,fallback_actions,recoveries,grid_path_actions");
}

TEST_F(ObstacleTableScript, ARowMissingForOneSeedFailsAndIsNamed)
{
  writeAll(true);
  const auto r = run();
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("checkpoint on random_static / wooden (seed 2)"), std::string::npos) << r.err;
}

TEST(RunScriptTask, ABadTaskIsRefusedBeforeSetUp)
{
  const std::string script = std::string(SNAKE_DDQN_SOURCE_DIR) + "/scripts/run.sh";
  auto r = snake_ddqn::test::runProcess({ "/bin/bash", script, "--task", "obstacle" });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--task 'obstacle': expected paper or obstacles"), std::string::npos) << r.err;
  r = snake_ddqn::test::runProcess(
      { "/bin/bash", script, "--task", "obstacles", "--machines", std::string(SNAKE_DDQN_SOURCE_DIR) + "/config/machines.example.yaml" });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected no --machines"), std::string::npos) << r.err;
}

}  // namespace
