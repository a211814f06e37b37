// scripts/progress.py, the main job's progress line: its estimate of the time a training has left
// (hand-computed values on a tiny episodes.csv, and recorded trainings replayed as if live within 25% of the
// truth from 10% of the episodes on). The cases are in test/test_progress.py; this runs them.
#include <gtest/gtest.h>

#include <string>

#include "process_util.h"

namespace
{
TEST(ProgressScript, EstimatesTheTimeLeft)
{
  const auto r = snake_ddqn::test::runProcess(
      { "/usr/bin/python3", std::string(SNAKE_DDQN_SOURCE_DIR) + "/test/test_progress.py" });
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

}  // namespace
