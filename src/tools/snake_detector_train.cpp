// Trains the learned goal detector (agent/perception/learned_goal_detector.h) on a data set
// (detector_dataset.h): the simulator's (snake_detector_data) or a lab's own labelled images, from scratch or
// from weights (--init, e.g. the shipped models/goal_detector.pt, to fine-tune on a lab's images). Several --data
// train on their frames together (frames at rest and in the gait, a lab's beside the simulator's).
//
//   snake_detector_train --data DIR [--data DIR ...] --out FILE [--init FILE] [--epochs N] [--batch B] [--learning-rate X] [--seed S]
//                        [--threshold P] [--brightness-jitter B] [--colour-jitter C]
// One torch thread; the same data and seed give the same weights. Exit status: 0 done, 2 bad arguments or a bad
// data set, 1 any other error.
#include <iostream>
#include <string>
#include <vector>

#include "snake_ddqn/agent/perception/learned_goal_detector.h"
#include "snake_ddqn/agent/torch_threads.h"
#include "snake_ddqn/common/cli.h"
#include "snake_ddqn/common/exit_codes.h"

int main(int argc, char** argv)
{
  using namespace snake_ddqn;
  std::vector<std::string> data;
  std::string out, init;
  LearnedDetectorTraining training;
  long long seed = 1;
  double threshold = 0.5;
  CommandLine cli("snake_detector_train", "  Exit status: 0 done, 2 bad arguments or data set, 1 any other error");
  cli.list("--data", data, "a training data set's directory (repeatable: the sets' frames together)", true, "DIR")
      .text("--out", out, "the weights file to write", true, "FILE")
      .text("--init", init, "start from these weights (else from seeded random ones)", false, "FILE")
      .integer("--epochs", training.epochs, 1, 1000, "passes over the data")
      .integer("--batch", training.batch_size, 1, 4096, "frames per step")
      .number("--learning-rate", training.learning_rate, 1e-6, 0.5, "Adam's step size")
      .integer("--seed", seed, 0, 1LL << 62, "the initial weights', the order's and the flips' seed")
      .number("--threshold", threshold, 0.01, 0.99, "a detection's least probability, saved with the weights")
      .number("--brightness-jitter", training.brightness_jitter, 0.0, 0.5,
              "augmentation: each frame's colours times a gain in [1 - b, 1 + b]")
      .number("--colour-jitter", training.colour_jitter, 0.0, 0.3,
              "augmentation: each colour channel times a gain in [1 - c, 1 + c]");
  cli.parse(argc, argv);
  configureTorchThreads(1, 1);
  training.seed = static_cast<std::uint64_t>(seed);
  DetectorDataset dataset;
  try
  {
    dataset = readDetectorDatasets(data);
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_detector_train: " << e.what() << "\n";
    return kExitBadInput;
  }
  try
  {
    LearnedGoalDetector detector = init.empty()
                                       ? LearnedGoalDetector(dataset.camera.width, dataset.camera.height, training.seed)
                                       : LearnedGoalDetector::load(init);
    detector.setThreshold(threshold);
    trainLearnedGoalDetector(detector, dataset, training, std::cout);
    detector.save(out);
    std::cout << "snake_detector_train: wrote " << out << "\n";
    return kExitSuccess;
  }
  catch (const std::invalid_argument& e)
  {
    std::cerr << "snake_detector_train: " << e.what() << "\n";
    return kExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "snake_detector_train: " << e.what() << "\n";
    return kExitRuntimeFailure;
  }
}
