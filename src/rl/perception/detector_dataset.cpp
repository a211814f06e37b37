#include "snake_ddqn/rl/perception/detector_dataset.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "snake_ddqn/common/angles.h"
#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
namespace
{
namespace fs = std::filesystem;

constexpr double kMillimetre = 0.001;  // [m] the PGM's depth unit
constexpr int kMaxDepthCode = 65535;

const std::vector<std::string>& requiredColumns()
{
  static const std::vector<std::string> names = { "image",      "depth",   "visible", "column_min",
                                                  "column_max", "row_min", "row_max" };
  return names;
}
const std::vector<std::string>& optionalColumns()
{
  static const std::vector<std::string> names = { "bearing_deg", "range_m",           "occlusion", "at_edge",
                                                  "goal_pixels", "green_distractors", "obstacles", "noise_sigma",
                                                  "plant_sized_green_pixels", "head_roll_deg", "head_pitch_deg" };
  return names;
}

std::string header()
{
  std::string out;
  for (const auto* list : { &requiredColumns(), &optionalColumns() })
    for (const std::string& name : *list)
      out += (out.empty() ? "" : ",") + name;
  return out;
}

std::string number(double value)
{
  if (!std::isfinite(value))
    return "nan";
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

std::vector<std::string> splitCsv(const std::string& line)
{
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ','))
    cells.push_back(cell);
  if (!line.empty() && line.back() == ',')
    cells.emplace_back();
  return cells;
}

/// Reads the next header token of a PNM file (skipping whitespace and # comments).
std::string pnmToken(std::istream& in)
{
  std::string token;
  char c;
  while (in.get(c))
  {
    if (c == '#')
    {
      std::string rest;
      std::getline(in, rest);
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c)))
    {
      if (!token.empty())
        return token;
      continue;
    }
    token += c;
  }
  return token;
}

/// Opens a PNM file and checks its header: magic, width, height, maxval.
std::ifstream openPnm(const std::string& path, const std::string& magic, int width, int height, int maxval)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path + ": cannot open");
  const std::string m = pnmToken(in), w = pnmToken(in), h = pnmToken(in), mv = pnmToken(in);
  if (m != magic)
    throw std::runtime_error(path + ": magic number '" + m + "' is invalid: expected '" + magic + "'");
  if (w != std::to_string(width) || h != std::to_string(height))
    throw std::runtime_error(path + ": size " + w + " x " + h + " is invalid: expected " + std::to_string(width) +
                             " x " + std::to_string(height) + " (the data set's camera.yaml)");
  if (mv != std::to_string(maxval))
    throw std::runtime_error(path + ": maxval '" + mv + "' is invalid: expected " + std::to_string(maxval));
  return in;
}

void writeFile(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out)
    throw std::runtime_error(path + ": cannot write");
}

double parseDouble(const std::string& text, const std::string& where)
{
  if (text.empty() || text == "nan")
    return std::numeric_limits<double>::quiet_NaN();
  try
  {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size())
      return v;
  }
  catch (const std::exception&)
  {
  }
  throw std::runtime_error(where + ": value '" + text + "' is invalid: expected a number or nan");
}

int parseInt(const std::string& text, const std::string& where, int unknown)
{
  if (text.empty() || text == "nan")
    return unknown;
  try
  {
    std::size_t used = 0;
    const long v = std::stol(text, &used);
    if (used == text.size() && v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max())
      return static_cast<int>(v);
  }
  catch (const std::exception&)
  {
  }
  throw std::runtime_error(where + ": value '" + text + "' is invalid: expected an integer");
}
}  // namespace

void writePpm(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb)
{
  if (rgb.size() != 3u * static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::invalid_argument(path + ": rgb has " + std::to_string(rgb.size()) +
                                " bytes, expected 3 x width x height");
  std::string bytes = "P6\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  bytes.append(reinterpret_cast<const char*>(rgb.data()), rgb.size());
  writeFile(path, bytes);
}

void writeDepthPgm(const std::string& path, int width, int height, const std::vector<float>& depth)
{
  if (depth.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::invalid_argument(path + ": depth has " + std::to_string(depth.size()) +
                                " pixels, expected width x height");
  std::string bytes = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n65535\n";
  for (float d : depth)
  {
    long code = 0;
    if (std::isfinite(d) && d > 0.0f)
      code = std::lround(d / kMillimetre);
    if (code > kMaxDepthCode)
      code = 0;
    bytes.push_back(static_cast<char>((code >> 8) & 0xff));
    bytes.push_back(static_cast<char>(code & 0xff));
  }
  writeFile(path, bytes);
}

std::vector<std::uint8_t> readPpm(const std::string& path, int width, int height)
{
  std::ifstream in = openPnm(path, "P6", width, height, 255);
  std::vector<std::uint8_t> rgb(3u * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  in.read(reinterpret_cast<char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
  if (in.gcount() != static_cast<std::streamsize>(rgb.size()))
    throw std::runtime_error(path + ": " + std::to_string(in.gcount()) + " bytes of pixels, expected " +
                             std::to_string(rgb.size()));
  return rgb;
}

std::vector<float> readDepthPgm(const std::string& path, int width, int height)
{
  std::ifstream in = openPnm(path, "P5", width, height, kMaxDepthCode);
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::string bytes(2 * n, '\0');
  in.read(&bytes[0], static_cast<std::streamsize>(bytes.size()));
  if (in.gcount() != static_cast<std::streamsize>(bytes.size()))
    throw std::runtime_error(path + ": " + std::to_string(in.gcount()) + " bytes of pixels, expected " +
                             std::to_string(bytes.size()));
  std::vector<float> depth(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const int code = (static_cast<unsigned char>(bytes[2 * i]) << 8) | static_cast<unsigned char>(bytes[2 * i + 1]);
    depth[i] = code == 0 ? std::numeric_limits<float>::infinity() : static_cast<float>(code * kMillimetre);
  }
  return depth;
}

void createDetectorDataset(const std::string& directory, const CameraConfig& camera)
{
  camera.validate();
  std::error_code error;
  fs::create_directories(directory, error);
  if (error)
    throw std::runtime_error(directory + ": cannot create the data set's directory: " + error.message());
  YAML::Emitter yaml;
  yaml << cameraConfigToYaml(camera);
  writeFile(directory + "/camera.yaml", std::string(yaml.c_str()) + "\n");
  writeFile(directory + "/labels.csv", header() + "\n");
}

void appendDetectorSample(const std::string& directory, const DetectorLabel& label, const CameraFrame& frame)
{
  for (const std::string& file : { label.image, label.depth })
    if (!file.empty())
    {
      std::error_code error;
      fs::create_directories(fs::path(directory + "/" + file).parent_path(), error);
    }
  writePpm(directory + "/" + label.image, frame.width, frame.height, frame.rgb);
  if (!label.depth.empty())
    writeDepthPgm(directory + "/" + label.depth, frame.width, frame.height, frame.depth);
  std::ofstream out(directory + "/labels.csv", std::ios::app);
  out << label.image << ',' << label.depth << ',' << (label.visible ? 1 : 0) << ',' << label.box.column_min << ','
      << label.box.column_max << ',' << label.box.row_min << ',' << label.box.row_max << ','
      << number(label.bearing / kRadiansPerDegree) << ',' << number(label.range) << ',' << number(label.occlusion) << ','
      << label.at_edge << ',' << label.goal_pixels << ',' << label.green_distractors << ',' << label.obstacles << ','
      << number(label.noise_sigma) << ',' << label.plant_sized_green_pixels << ','
      << number(label.head_roll / kRadiansPerDegree) << ',' << number(label.head_pitch / kRadiansPerDegree) << '\n';
  if (!out)
    throw std::runtime_error(directory + "/labels.csv: cannot append");
}

DetectorDataset readDetectorDataset(const std::string& directory)
{
  DetectorDataset dataset;
  dataset.directory = directory;
  const std::string camera_path = directory + "/camera.yaml";
  if (!fs::exists(camera_path))
    throw std::runtime_error(camera_path + ": missing: expected the camera the frames were taken with");
  dataset.camera = loadCameraConfig(camera_path);
  const std::string csv_path = directory + "/labels.csv";
  std::ifstream in(csv_path);
  if (!in)
    throw std::runtime_error(csv_path + ": cannot open");
  std::string line;
  if (!std::getline(in, line))
    throw std::runtime_error(csv_path + ": empty: expected a header line (" + header() + ")");
  std::map<std::string, std::size_t> column;
  const std::vector<std::string> names = splitCsv(line);
  for (std::size_t c = 0; c < names.size(); ++c)
  {
    bool known = false;
    for (const auto* list : { &requiredColumns(), &optionalColumns() })
      for (const std::string& name : *list)
        known = known || name == names[c];
    if (!known)
      throw std::runtime_error(csv_path + ": line 1: column '" + names[c] + "' is unknown: expected one of " +
                               header());
    if (!column.emplace(names[c], c).second)
      throw std::runtime_error(csv_path + ": line 1: column '" + names[c] + "' appears twice");
  }
  for (const std::string& name : requiredColumns())
    if (!column.count(name))
      throw std::runtime_error(csv_path + ": line 1: column '" + name + "' is missing: the columns " +
                               "image, depth, visible, column_min, column_max, row_min, row_max are required");
  const int width = dataset.camera.width, height = dataset.camera.height;
  int line_number = 1;
  while (std::getline(in, line))
  {
    ++line_number;
    if (line.empty())
      continue;
    const std::vector<std::string> cells = splitCsv(line);
    const std::string where_line = csv_path + ": line " + std::to_string(line_number);
    if (cells.size() != names.size())
      throw std::runtime_error(where_line + ": " + std::to_string(cells.size()) + " cells, expected " +
                               std::to_string(names.size()) + " (the header's columns)");
    auto cell = [&](const std::string& name) -> std::string {
      auto it = column.find(name);
      return it == column.end() ? std::string() : cells[it->second];
    };
    auto where = [&](const std::string& name) { return where_line + ": column '" + name + "'"; };
    DetectorLabel label;
    label.image = cell("image");
    if (label.image.empty())
      throw std::runtime_error(where("image") + ": empty: expected the PPM's path");
    label.depth = cell("depth");
    const int visible = parseInt(cell("visible"), where("visible"), -1);
    if (visible != 0 && visible != 1)
      throw std::runtime_error(where("visible") + ": value '" + cell("visible") + "' is invalid: expected 0 or 1");
    label.visible = visible == 1;
    label.box.column_min = parseInt(cell("column_min"), where("column_min"), 0);
    label.box.column_max = parseInt(cell("column_max"), where("column_max"), -1);
    label.box.row_min = parseInt(cell("row_min"), where("row_min"), 0);
    label.box.row_max = parseInt(cell("row_max"), where("row_max"), -1);
    if (label.visible &&
        !(label.box.column_min >= 0 && label.box.column_min <= label.box.column_max && label.box.column_max < width &&
          label.box.row_min >= 0 && label.box.row_min <= label.box.row_max && label.box.row_max < height))
      throw std::runtime_error(where_line + ": the box [" + cell("column_min") + ", " + cell("column_max") + "] x [" +
                               cell("row_min") + ", " + cell("row_max") + "] is invalid: expected 0 <= min <= max < " +
                               std::to_string(width) + " (columns) and " + std::to_string(height) + " (rows)");
    label.bearing = parseDouble(cell("bearing_deg"), where("bearing_deg")) * kRadiansPerDegree;
    label.range = parseDouble(cell("range_m"), where("range_m"));
    label.occlusion = parseDouble(cell("occlusion"), where("occlusion"));
    label.at_edge = parseInt(cell("at_edge"), where("at_edge"), -1);
    label.goal_pixels = parseInt(cell("goal_pixels"), where("goal_pixels"), -1);
    label.green_distractors = parseInt(cell("green_distractors"), where("green_distractors"), -1);
    label.obstacles = parseInt(cell("obstacles"), where("obstacles"), -1);
    label.noise_sigma = parseDouble(cell("noise_sigma"), where("noise_sigma"));
    label.plant_sized_green_pixels =
        parseInt(cell("plant_sized_green_pixels"), where("plant_sized_green_pixels"), -1);
    label.head_roll = parseDouble(cell("head_roll_deg"), where("head_roll_deg")) * kRadiansPerDegree;
    label.head_pitch = parseDouble(cell("head_pitch_deg"), where("head_pitch_deg")) * kRadiansPerDegree;
    dataset.labels.push_back(label);
  }
  return dataset;
}

DetectorDataset readDetectorDatasets(const std::vector<std::string>& directories)
{
  if (directories.empty())
    throw std::invalid_argument("readDetectorDatasets: no data set's directory");
  if (directories.size() == 1)
    return readDetectorDataset(directories.front());
  auto cameraText = [](const CameraConfig& camera) {
    YAML::Emitter yaml;
    yaml << cameraConfigToYaml(camera);
    return std::string(yaml.c_str());
  };
  DetectorDataset merged;
  for (std::size_t i = 0; i < directories.size(); ++i)
  {
    const std::string& directory = directories[i];
    DetectorDataset part = readDetectorDataset(directory);
    if (i == 0)
    {
      merged.directory = part.directory;
      merged.camera = part.camera;
    }
    else if (cameraText(part.camera) != cameraText(merged.camera))
      throw std::runtime_error(directory + "/camera.yaml: another camera than " + merged.directory +
                               "/camera.yaml's: expected every data set's frames taken with the same camera");
    const fs::path root = fs::absolute(directory);
    for (DetectorLabel& label : part.labels)
    {
      label.image = (root / label.image).string();
      if (!label.depth.empty())
        label.depth = (root / label.depth).string();
      merged.labels.push_back(std::move(label));
    }
  }
  return merged;
}

CameraFrame readDetectorFrame(const DetectorDataset& dataset, const DetectorLabel& label)
{
  CameraFrame frame;
  frame.width = dataset.camera.width;
  frame.height = dataset.camera.height;
  // A path joined to the directory, or absolute (readDetectorDatasets').
  const fs::path directory(dataset.directory);
  frame.rgb = readPpm((directory / label.image).string(), frame.width, frame.height);
  if (label.depth.empty())
    frame.depth.assign(static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height),
                       std::numeric_limits<float>::infinity());
  else
    frame.depth = readDepthPgm((directory / label.depth).string(), frame.width, frame.height);
  return frame;
}

}  // namespace snake_ddqn
