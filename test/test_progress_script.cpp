// scripts/progress.py, the main job's progress line: its estimate of the time a training has left
// (hand-computed values on a tiny episodes.csv, and recorded trainings replayed as if live, on their wall
// times and on an idle machine's, within the bounds measured on them). The cases are in
// test/test_progress.py; this runs them.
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
