#include "snake_ddqn/agent/perception/learned_goal_detector.h"

#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>
#include <ostream>
#include <random>
#include <stdexcept>

#include "snake_ddqn/agent/checkpoint_io.h"
#include "snake_ddqn/common/random_utils.h"
#include "snake_ddqn/rl/perception/detector_accuracy.h"

namespace snake_ddqn
{
namespace
{
constexpr std::int64_t kFormatVersion = 2;  // of the weights file: 2 reads rgb and depth
constexpr double kDefaultThreshold = 0.5;
// The depth channel: depth / kDepthScale in [0, 1] in 1/255 steps (1.6 cm), no reading (+-infinity, NaN) as 1 and 0
// (too near). With depth the network knows an object's size in metres, which colour and shape alone do not tell: a
// camera 3 cm above the ground sees a post far away and a plant near by alike.
constexpr double kDepthScale = 4.0;  // [m], the default camera's far
constexpr double kRangeQuantile = 0.25;  // of the box's middle depths: the stem, not what is behind it

/// The network, on rgb and depth: a stride-2 5x5 convolution and a max-pool (1/4 of the resolution), a 3x3
/// convolution and a
/// max-pool (1/8), two 3x3 convolutions (the second dilated: a view of about 67 x 67 pixels per cell, the plant's
/// height up close) and a 1x1 head: per cell [logit, centre x, centre y (sigmoids in the cell), log width, log
/// height (in cells)].
struct DetectorNetImpl : torch::nn::Module
{
  DetectorNetImpl()
    : conv1(torch::nn::Conv2dOptions(4, 16, 5).stride(2).padding(2))
    , conv2(torch::nn::Conv2dOptions(16, 32, 3).padding(1))
    , conv3(torch::nn::Conv2dOptions(32, 48, 3).padding(1))
    , conv4(torch::nn::Conv2dOptions(48, 48, 3).padding(2).dilation(2))
    , head(torch::nn::Conv2dOptions(48, 5, 1))
  {
    register_module("conv1", conv1);
    register_module("conv2", conv2);
    register_module("conv3", conv3);
    register_module("conv4", conv4);
    register_module("head", head);
  }
  torch::Tensor forward(torch::Tensor x)
  {
    x = torch::max_pool2d(torch::relu(conv1(x)), 2);
    x = torch::max_pool2d(torch::relu(conv2(x)), 2);
    x = torch::relu(conv3(x));
    x = torch::relu(conv4(x));
    return head(x);
  }
  torch::nn::Conv2d conv1, conv2, conv3, conv4, head;
};
TORCH_MODULE(DetectorNet);

void checkSize(int width, int height)
{
  if (width <= 0 || height <= 0 || width % kDetectorCellPixels != 0 || height % kDetectorCellPixels != 0)
    throw std::invalid_argument("learned goal detector: image size " + std::to_string(width) + " x " +
                                std::to_string(height) + " is invalid: expected positive multiples of " +
                                std::to_string(kDetectorCellPixels) + " px");
}

/// The depth channel's bytes (kDepthScale).
std::vector<std::uint8_t> depthCodes(const std::vector<float>& depth)
{
  std::vector<std::uint8_t> codes(depth.size());
  for (std::size_t i = 0; i < depth.size(); ++i)
  {
    const double d = depth[i];
    const double scaled = std::isnan(d) ? 1.0 : std::min(1.0, std::max(0.0, d / kDepthScale));
    codes[i] = static_cast<std::uint8_t>(std::lround(255.0 * scaled));
  }
  return codes;
}

/// rgb8 bytes (row-major, 3 a pixel) and depth codes as a 4 x height x width float tensor in [-0.5, 0.5]: each
/// byte b as b / 255 - 0.5 in float arithmetic (the values torch's to(kFloat32).div(255.0).sub(0.5) gives, which
/// the shipped weights were trained on), looked up in one pass instead of five tensor passes: a tenth of a
/// millisecond of a frame's detection.
torch::Tensor imageTensor(const std::vector<std::uint8_t>& rgb, const std::vector<std::uint8_t>& depth, int width,
                          int height)
{
  static const std::array<float, 256> kByteValue = [] {
    std::array<float, 256> values{};
    for (int b = 0; b < 256; ++b)
      values[static_cast<std::size_t>(b)] = static_cast<float>(b) / 255.0f - 0.5f;
    return values;
  }();
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  torch::Tensor image = torch::empty({ 4, height, width }, torch::kFloat32);
  float* red = image.data_ptr<float>();
  float* green = red + pixels;
  float* blue = green + pixels;
  float* range = blue + pixels;
  for (std::size_t i = 0; i < pixels; ++i)
  {
    red[i] = kByteValue[rgb[3 * i]];
    green[i] = kByteValue[rgb[3 * i + 1]];
    blue[i] = kByteValue[rgb[3 * i + 2]];
    range[i] = kByteValue[depth[i]];
  }
  return image;
}
}  // namespace

struct LearnedGoalDetector::Impl
{
  int width = 0, height = 0;
  double threshold = kDefaultThreshold;
  mutable DetectorNet net;
};

LearnedGoalDetector::LearnedGoalDetector(std::unique_ptr<Impl> impl) : impl_(std::move(impl))
{
}

LearnedGoalDetector::LearnedGoalDetector(int width, int height, std::uint64_t seed)
{
  checkSize(width, height);
  torch::manual_seed(seed);
  impl_ = std::make_unique<Impl>();
  impl_->width = width;
  impl_->height = height;
  impl_->net->eval();
}

LearnedGoalDetector::~LearnedGoalDetector() = default;
LearnedGoalDetector::LearnedGoalDetector(LearnedGoalDetector&&) noexcept = default;
LearnedGoalDetector& LearnedGoalDetector::operator=(LearnedGoalDetector&&) noexcept = default;

YAML::Node LearnedGoalDetector::describe() const
{
  std::string bytes;
  for (const torch::Tensor& parameter : impl_->net->parameters())
  {
    const torch::Tensor values = parameter.detach().contiguous().to(torch::kFloat32);
    bytes.append(static_cast<const char*>(values.data_ptr()), values.numel() * sizeof(float));
  }
  char digest[17];
  std::snprintf(digest, sizeof(digest), "%016llx",
                static_cast<unsigned long long>(fnv1a64(bytes.data(), bytes.size())));
  YAML::Node node;
  node["kind"] = "learned";
  node["width"] = impl_->width;
  node["height"] = impl_->height;
  node["threshold"] = impl_->threshold;
  node["weights_fnv1a64"] = std::string(digest);
  return node;
}

int LearnedGoalDetector::width() const { return impl_->width; }
int LearnedGoalDetector::height() const { return impl_->height; }
double LearnedGoalDetector::threshold() const { return impl_->threshold; }

void LearnedGoalDetector::setThreshold(double threshold)
{
  if (!(threshold > 0.0 && threshold < 1.0))
    throw std::invalid_argument("learned goal detector: threshold " + std::to_string(threshold) +
                                " is invalid: expected in (0, 1)");
  impl_->threshold = threshold;
}

LearnedGoalDetector LearnedGoalDetector::load(const std::string& path)
{
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path + ": the learned goal detector's weights file is missing (expected a file that "
                                    "snake_detector_train wrote, e.g. models/goal_detector.pt)");
  try
  {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    torch::Tensor version, size, threshold;
    if (!archive.try_read("detector_format", version) || version.item<std::int64_t>() != kFormatVersion)
      throw std::runtime_error(path + ": not a learned goal detector's weights (key 'detector_format' missing or "
                                      "not " + std::to_string(kFormatVersion) + ")");
    if (!archive.try_read("image_size", size) || size.numel() != 2 || !archive.try_read("threshold", threshold))
      throw std::runtime_error(path + ": key 'image_size' (width, height) or 'threshold' missing");
    auto impl = std::make_unique<Impl>();
    impl->width = static_cast<int>(size[0].item<std::int64_t>());
    impl->height = static_cast<int>(size[1].item<std::int64_t>());
    checkSize(impl->width, impl->height);
    impl->net->load(archive);
    impl->net->eval();
    LearnedGoalDetector detector(std::move(impl));
    detector.setThreshold(threshold.item<double>());
    return detector;
  }
  catch (const c10::Error& e)
  {
    throw std::runtime_error(path + ": cannot read the learned goal detector's weights: " + e.what_without_backtrace());
  }
}

void LearnedGoalDetector::save(const std::string& path) const
{
  try
  {
    torch::serialize::OutputArchive archive;
    impl_->net->save(archive);
    archive.write("detector_format", torch::tensor(kFormatVersion));
    archive.write("image_size", torch::tensor({ static_cast<std::int64_t>(impl_->width),
                                                static_cast<std::int64_t>(impl_->height) }));
    archive.write("threshold", torch::tensor(impl_->threshold, torch::kFloat64));
    archive.save_to(path);
  }
  catch (const c10::Error& e)
  {
    throw std::runtime_error(path + ": cannot write the learned goal detector's weights: " +
                             e.what_without_backtrace());
  }
}

GoalDetection LearnedGoalDetector::detect(const CameraFrame& frame, const CameraConfig& camera) const
{
  checkFrameMatches(frame, camera);
  const Impl& m = *impl_;
  if (frame.width != m.width || frame.height != m.height)
    throw std::invalid_argument("learned goal detector: a frame of " + std::to_string(frame.width) + " x " +
                                std::to_string(frame.height) + " px, expected the network's " +
                                std::to_string(m.width) + " x " + std::to_string(m.height) + " px");
  torch::NoGradGuard no_grad;
  const torch::Tensor out =
      m.net->forward(imageTensor(frame.rgb, depthCodes(frame.depth), frame.width, frame.height).unsqueeze(0))[0];
  const int cells_x = m.width / kDetectorCellPixels;
  const torch::Tensor logits = out[0].reshape({ -1 });
  const std::int64_t best = logits.argmax().item<std::int64_t>();
  const double probability = 1.0 / (1.0 + std::exp(-logits[best].item<double>()));
  GoalDetection d;
  if (probability < m.threshold)
    return d;
  const int cell_x = static_cast<int>(best % cells_x), cell_y = static_cast<int>(best / cells_x);
  const torch::Tensor cell = out.index({ torch::indexing::Slice(), cell_y, cell_x });
  const double cell_px = kDetectorCellPixels;
  // Continuous image coordinates: pixel (u, v) covers [u, u + 1) x [v, v + 1); its centre is at u + 0.5.
  const double sx = (cell_x + torch::sigmoid(cell[1]).item<double>()) * cell_px;
  const double sy = (cell_y + torch::sigmoid(cell[2]).item<double>()) * cell_px;
  const double w = cell_px * std::exp(std::min(4.0, cell[3].item<double>()));
  const double h = cell_px * std::exp(std::min(4.0, cell[4].item<double>()));
  auto clampTo = [](double value, int hi) { return std::min(hi, std::max(0, static_cast<int>(std::lround(value)))); };
  d.visible = true;
  d.confidence = probability;
  d.box.column_min = clampTo(sx - w / 2, frame.width - 1);
  d.box.column_max = std::max(d.box.column_min, clampTo(sx + w / 2 - 1.0, frame.width - 1));
  d.box.row_min = clampTo(sy - h / 2, frame.height - 1);
  d.box.row_max = std::max(d.box.row_min, clampTo(sy + h / 2 - 1.0, frame.height - 1));
  const double u = sx - 0.5, v = sy - 0.5;
  d.bearing = pixelBearing(camera, u, v);

  std::vector<double> distances;
  const int width = d.box.column_max - d.box.column_min + 1;
  const int third = width / 3;
  for (int row = d.box.row_min; row <= d.box.row_max; ++row)
    for (int column = d.box.column_min + third; column <= d.box.column_max - third; ++column)
    {
      const float depth = frame.depth[frame.index(column, row)];
      if (std::isfinite(depth))
        distances.push_back(pixelHorizontalDistance(camera, column, row, depth));
    }
  if (distances.empty())
  {
    d.range = std::numeric_limits<double>::quiet_NaN();
    return d;
  }
  const std::size_t k = static_cast<std::size_t>(kRangeQuantile * static_cast<double>(distances.size() - 1));
  std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k), distances.end());
  d.range = distances[k] + camera.plant.radius;
  return d;
}

void LearnedDetectorTraining::validate() const
{
  if (epochs < 1 || epochs > 1000)
    throw std::invalid_argument("learned detector training: key 'epochs': value " + std::to_string(epochs) +
                                " is invalid: expected 1..1000");
  if (batch_size < 1 || batch_size > 4096)
    throw std::invalid_argument("learned detector training: key 'batch_size': value " + std::to_string(batch_size) +
                                " is invalid: expected 1..4096");
  if (!(learning_rate > 0.0 && learning_rate < 1.0))
    throw std::invalid_argument("learned detector training: key 'learning_rate': value " +
                                std::to_string(learning_rate) + " is invalid: expected in (0, 1)");
  if (!(brightness_jitter >= 0.0 && brightness_jitter <= 0.5))
    throw std::invalid_argument("learned detector training: key 'brightness_jitter': value " +
                                std::to_string(brightness_jitter) + " is invalid: expected 0..0.5");
  if (!(colour_jitter >= 0.0 && colour_jitter <= 0.3))
    throw std::invalid_argument("learned detector training: key 'colour_jitter': value " +
                                std::to_string(colour_jitter) + " is invalid: expected 0..0.3");
}

/// One frame's training target on the cell grid.
struct CellTarget
{
  bool goal = false;
  int cell_x = 0, cell_y = 0;
  double offset_x = 0.0, offset_y = 0.0;  ///< the box centre's place in its cell [0, 1)
  double log_width = 0.0, log_height = 0.0;  ///< the box's size [log cells]
};

struct LearnedDetectorTrainer
{
  static DetectorNet& net(LearnedGoalDetector& detector) { return detector.impl_->net; }
};

namespace
{
/// `image` (imageTensor's 4 channels) with its colours under another light: a common gain and one per channel.
torch::Tensor jittered(const torch::Tensor& image, const LearnedDetectorTraining& training, std::mt19937_64& rng)
{
  const double brightness = uniformReal(rng, 1.0 - training.brightness_jitter, 1.0 + training.brightness_jitter);
  std::vector<float> gains(4, 1.0f);  // depth's stays 1
  for (int channel = 0; channel < 3; ++channel)
    gains[static_cast<std::size_t>(channel)] = static_cast<float>(
        brightness * uniformReal(rng, 1.0 - training.colour_jitter, 1.0 + training.colour_jitter));
  const torch::Tensor gain = torch::from_blob(gains.data(), { 4, 1, 1 }, torch::kFloat32).clone();
  return image.add(0.5).mul(gain).clamp(0.0, 1.0).sub(0.5);
}

CellTarget cellTarget(const DetectorLabel& label, bool mirrored, int width)
{
  CellTarget t;
  if (!label.visible)
    return t;
  const double cell = kDetectorCellPixels;
  double left = label.box.column_min, right = label.box.column_max + 1.0;  // continuous columns
  if (mirrored)
  {
    const double l = width - right;
    right = width - left;
    left = l;
  }
  const double sx = 0.5 * (left + right), sy = 0.5 * (label.box.row_min + label.box.row_max + 1.0);
  t.goal = true;
  t.cell_x = std::min(width / kDetectorCellPixels - 1, static_cast<int>(sx / cell));
  t.cell_y = static_cast<int>(sy / cell);
  t.offset_x = sx / cell - t.cell_x;
  t.offset_y = sy / cell - t.cell_y;
  t.log_width = std::log((right - left) / cell);
  t.log_height = std::log((label.box.row_max - label.box.row_min + 1.0) / cell);
  return t;
}
}  // namespace

void trainLearnedGoalDetector(LearnedGoalDetector& detector, const DetectorDataset& dataset,
                              const LearnedDetectorTraining& training, std::ostream& log)
{
  training.validate();
  const int width = detector.width(), height = detector.height();
  if (dataset.camera.width != width || dataset.camera.height != height)
    throw std::invalid_argument(dataset.directory + "/camera.yaml: image size " + std::to_string(dataset.camera.width) +
                                " x " + std::to_string(dataset.camera.height) + " is invalid: expected the network's " +
                                std::to_string(width) + " x " + std::to_string(height));
  std::vector<std::size_t> usable;
  std::vector<std::vector<std::uint8_t>> images, depths;
  for (std::size_t i = 0; i < dataset.labels.size(); ++i)
  {
    const DetectorLabel& label = dataset.labels[i];
    if (label.visible && label.goal_pixels >= 0 && label.goal_pixels < kGoalInViewPixels)
      continue;
    usable.push_back(i);
    CameraFrame frame = readDetectorFrame(dataset, label);
    images.push_back(std::move(frame.rgb));
    depths.push_back(depthCodes(frame.depth));
  }
  if (usable.empty())
    throw std::invalid_argument(dataset.directory + "/labels.csv: no usable frames");
  log << "training on " << usable.size() << " of " << dataset.labels.size() << " frames\n";

  DetectorNet& net = LearnedDetectorTrainer::net(detector);
  net->train();
  torch::optim::Adam optimiser(net->parameters(), torch::optim::AdamOptions(training.learning_rate));
  std::mt19937_64 rng(training.seed);
  const int cells_x = width / kDetectorCellPixels, cells_y = height / kDetectorCellPixels;
  std::vector<std::size_t> order(usable.size());
  std::iota(order.begin(), order.end(), 0);
  for (int epoch = 0; epoch < training.epochs; ++epoch)
  {
    if (epoch == training.epochs - std::max(1, training.epochs / 4))
      for (auto& group : optimiser.param_groups())
        static_cast<torch::optim::AdamOptions&>(group.options()).lr(training.learning_rate / 2);
    const auto start = std::chrono::steady_clock::now();
    std::shuffle(order.begin(), order.end(), rng);
    double loss_sum = 0.0;
    int batches = 0;
    for (std::size_t first = 0; first < order.size(); first += static_cast<std::size_t>(training.batch_size))
    {
      const std::size_t last = std::min(order.size(), first + static_cast<std::size_t>(training.batch_size));
      const std::int64_t n = static_cast<std::int64_t>(last - first);
      std::vector<torch::Tensor> inputs;
      torch::Tensor cls_target = torch::zeros({ n, cells_y, cells_x });
      std::vector<std::int64_t> pos_batch, pos_y, pos_x;
      std::vector<float> regression;
      for (std::size_t k = first; k < last; ++k)
      {
        const std::size_t j = order[k];
        const bool mirrored = (rng() & 1u) != 0;
        torch::Tensor image = imageTensor(images[j], depths[j], width, height);
        if (training.brightness_jitter > 0.0 || training.colour_jitter > 0.0)
          image = jittered(image, training, rng);
        inputs.push_back(mirrored ? image.flip({ 2 }) : image);
        const CellTarget t = cellTarget(dataset.labels[usable[j]], mirrored, width);
        if (!t.goal)
          continue;
        const std::int64_t b = static_cast<std::int64_t>(k - first);
        cls_target[b][t.cell_y][t.cell_x] = 1.0;
        pos_batch.push_back(b);
        pos_y.push_back(t.cell_y);
        pos_x.push_back(t.cell_x);
        for (double value : { t.offset_x, t.offset_y, t.log_width, t.log_height })
          regression.push_back(static_cast<float>(value));
      }
      const torch::Tensor out = net->forward(torch::stack(inputs));
      // Focal loss (gamma 2) over the cells, per goal: the many easy background cells weigh little, the hard ones
      // (green things of other shapes) much.
      const torch::Tensor logit = out.select(1, 0), p = torch::sigmoid(logit);
      const torch::Tensor focal = -(cls_target * (1 - p).pow(2) * torch::log_sigmoid(logit) +
                                    (1 - cls_target) * p.pow(2) * torch::log_sigmoid(-logit));
      torch::Tensor loss = focal.sum() / std::max<double>(1.0, static_cast<double>(pos_batch.size()));
      if (!pos_batch.empty())
      {
        const std::int64_t p = static_cast<std::int64_t>(pos_batch.size());
        const torch::Tensor bi = torch::tensor(pos_batch), yi = torch::tensor(pos_y), xi = torch::tensor(pos_x);
        const torch::Tensor at_goal = out.permute({ 0, 2, 3, 1 }).index({ bi, yi, xi });  // p x 5
        const torch::Tensor target = torch::from_blob(regression.data(), { p, 4 }, torch::kFloat32).clone();
        const torch::Tensor offsets = torch::sigmoid(at_goal.slice(1, 1, 3));
        loss = loss + torch::smooth_l1_loss(offsets, target.slice(1, 0, 2), at::Reduction::Mean, 0.1) * 4.0 +
               torch::smooth_l1_loss(at_goal.slice(1, 3, 5), target.slice(1, 2, 4), at::Reduction::Mean, 0.1);
      }
      optimiser.zero_grad();
      loss.backward();
      optimiser.step();
      loss_sum += loss.item<double>();
      ++batches;
    }
    log << "epoch " << epoch + 1 << "/" << training.epochs << ": mean loss " << loss_sum / batches << ", "
        << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n"
        << std::flush;
  }
  net->eval();
}

}  // namespace snake_ddqn
