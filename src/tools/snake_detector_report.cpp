// The accuracy of a goal detector on a labelled data set (detector_accuracy.h): the classical colour detector
// or the learned one, as markdown tables on stdout and, with --out, in a file.
//
//   snake_detector_report --data DIR --detector colour|learned [--weights FILE] [--out FILE] [--frames FILE]
// --frames FILE: every counted frame's outcome as CSV (frameOutcomesCsv), to look at what the detector gets wrong.
// Exit status: 0 done, 2 bad arguments, data set or weights, 1 any other error.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "snake_ddqn/agent/perception/learned_goal_detector.h"
#include "snake_ddqn/agent/torch_threads.h"
#include "snake_ddqn/common/atomic_file.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"
#include "snake_ddqn/rl/perception/colour_goal_detector.h"
#include "snake_ddqn/rl/perception/detector_accuracy.h"

namespace
{
std::string fixedText(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", value);
  return text;
}
}  // namespace

int main(int argc, char** argv)
{
  using namespace snake_ddqn;
  std::string data, detector_name, weights, out, frames_out;
  double threshold = 0.0;
  CommandLine cli("snake_detector_report",
                  "  Exit status: 0 done, 2 bad arguments, data set or weights, 1 any other error");
  cli.text("--data", data, "the data set's directory", true, "DIR")
      .choice("--detector", detector_name, { "colour", "learned" }, "which detector", true)
      .text("--weights", weights, "the learned detector's weights (needed for --detector learned)", false, "FILE")
      .text("--out", out, "also write the tables to this file", false, "FILE")
      .text("--frames", frames_out, "write every frame's outcome to this CSV file", false, "FILE")
      .number("--threshold", threshold, 0.0, 1.0, "the learned detector's least probability (else the weights')");
  cli.parse(argc, argv);
  if (detector_name == "learned" && weights.empty())
    cli.fail("--detector learned needs --weights FILE");
  configureTorchThreads(1, 1);
  std::unique_ptr<GoalDetector> detector;
  DetectorDataset dataset;
  try
  {
    dataset = readDetectorDataset(data);
    if (detector_name == "colour")
      detector = std::make_unique<ColourGoalDetector>();
    else
    {
      auto learned = std::make_unique<LearnedGoalDetector>(LearnedGoalDetector::load(weights));
      if (cli.given("--threshold"))
        learned->setThreshold(threshold);
      threshold = learned->threshold();
      detector = std::move(learned);
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_detector_report: " << e.what() << "\n";
    return kExitBadInput;
  }
  try
  {
    const std::string name =
        detector_name == "colour" ? std::string("Colour detector")
                                  : "Learned detector (" + weights + ", threshold " + fixedText(threshold) + ")";
    const std::string title = name + " on " + data + " (" + std::to_string(dataset.labels.size()) + " frames)";
    const DetectorAccuracy accuracy = measureDetector(*detector, dataset);
    const std::string tables = accuracyMarkdown(title, accuracy);
    std::cout << tables;
    if (!out.empty())
      writeFileAtomically(out, tables);
    if (!frames_out.empty())
      writeFileAtomically(frames_out, frameOutcomesCsv(accuracy, dataset));
    return kExitSuccess;
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_detector_report: " << e.what() << "\n";
    return kExitRuntimeFailure;
  }
}
