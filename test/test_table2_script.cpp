// scripts/make_table2.py, the step of the main job that turns evaluation summaries into Table II: the mean
// and spread over seeds, and a non-zero exit naming what is missing when a seed did not evaluate a terrain
// (an evaluate_node that died must not leave a table averaged over fewer seeds).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "process_util.h"

namespace
{
const char* const kTerrains[] = { "concrete", "default", "metallic", "mud", "wooden" };

class Table2Script : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = std::filesystem::temp_directory_path() / ("snake_ddqn_test_table2_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // One summary row as evaluate_node writes it (summaryCsvHeader).
  void writeSummary(const std::string& run, const std::string& terrain, double efficiency)
  {
    const auto eval_dir = dir_ / run / "eval" / "checkpoint";
    std::filesystem::create_directories(eval_dir);
    std::ofstream out(eval_dir / (terrain + "_summary.csv"));
    out << "terrain,policy,episodes,successes,failures,efficiency,mean_reward,mean_steps,mean_success_steps,"
           "total_sim_time,total_wall_time\n"
        << terrain << ",checkpoint,50," << static_cast<int>(50 * efficiency) << ",0," << efficiency
        << ",60.5,12,12,600,20\n";
  }

  snake_ddqn::test::ProcessResult run()
  {
    return snake_ddqn::test::runProcess({ "/usr/bin/python3", std::string(SNAKE_DDQN_SOURCE_DIR) + "/scripts/make_table2.py",
                                          "--results", dir_.string(), "--out-csv", (dir_ / "table2.csv").string() });
  }

  std::filesystem::path dir_;
};

TEST_F(Table2Script, MeanAndSpreadOverSeeds)
{
  for (const char* terrain : kTerrains)
  {
    writeSummary("seed_1", terrain, 1.0);
    writeSummary("seed_2", terrain, std::string(terrain) == "wooden" ? 0.96 : 1.0);
  }
  const auto r = run();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| checkpoint | wooden | 98% | 96%..100%, 2.0 pts | 100% / 96% |"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("MISSING"), std::string::npos) << r.out;
}

TEST_F(Table2Script, ATerrainMissingForOneSeedFailsAndIsNamed)
{
  for (const char* terrain : kTerrains)
  {
    writeSummary("seed_1", terrain, 1.0);
    if (std::string(terrain) != "wooden")
      writeSummary("seed_2", terrain, 1.0);
  }
  const auto r = run();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("checkpoint on wooden (seed 2)"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("MISSING"), std::string::npos) << r.out;
}

}  // namespace
