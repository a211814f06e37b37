// The scripts' own Python unit tests, each run with Debian's /usr/bin/python3 (PyYAML, rosunit):
// - test/test_progress.py: scripts/progress.py, the main job's progress line, and its estimate of the time a
//   training has left (hand-computed values on a tiny episodes.csv, and recorded trainings replayed as if live,
//   on their wall times and on an idle machine's, within the bounds measured on them);
// - test/test_count_test_results.py: scripts/count_test_results.py, the summary that CI keeps, and the
//   message it prints under each failed case;
// - test/test_camera_sensing_results.py: scripts/make_camera_table.py's figures and
//   scripts/camera_sensing_results.sh --faults, with this build's snake_evaluate;
// - test/test_merge_yaml.py: scripts/merge_yaml.py, the merge of run.sh's --overrides files.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "process_util.h"

namespace
{
// `environment`: NAME=VALUE settings for the test file's process.
void expectPythonTestsPass(const std::string& test_file, const std::vector<std::string>& environment = {},
                           double timeout = 60.0)
{
  std::vector<std::string> args = { "/usr/bin/env" };
  args.insert(args.end(), environment.begin(), environment.end());
  args.push_back("/usr/bin/python3");
  args.push_back(std::string(SNAKE_DDQN_SOURCE_DIR) + "/test/" + test_file);
  const auto r = snake_ddqn::test::runProcess(args, timeout);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

TEST(PythonChecks, ProgressEstimatesTheTimeLeft)
{
  expectPythonTestsPass("test_progress.py");
}

TEST(PythonChecks, TestSummaryNamesEachFailureWithItsMessage)
{
  expectPythonTestsPass("test_count_test_results.py");
}

TEST(PythonChecks, OverridesFilesMergeKeyByKeyInOrder)
{
  expectPythonTestsPass("test_merge_yaml.py");
}

TEST(PythonChecks, CameraTableAndFaultOverrides)
{
  expectPythonTestsPass("test_camera_sensing_results.py",
                        { std::string("SNAKE_DDQN_EVALUATE=") + SNAKE_EVALUATE_EXECUTABLE }, 300.0);
}

}  // namespace
