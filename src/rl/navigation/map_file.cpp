#include "snake_ddqn/rl/navigation/map_file.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
namespace
{
/// An 8-bit grey image, row 0 at the top (PGM's order).
struct GreyImage
{
  int width = 0;
  int height = 0;
  std::vector<unsigned char> pixels;
};

/// The next header field of a PGM (a run of non-blanks after blanks and # comments), from `at`.
std::string headerField(const std::string& data, std::size_t& at)
{
  while (at < data.size())
  {
    if (data[at] == '#')
      while (at < data.size() && data[at] != '\n')
        ++at;
    else if (std::isspace(static_cast<unsigned char>(data[at])))
      ++at;
    else
      break;
  }
  const std::size_t start = at;
  while (at < data.size() && !std::isspace(static_cast<unsigned char>(data[at])) && data[at] != '#')
    ++at;
  return data.substr(start, at - start);
}

GreyImage readPgm(const std::string& path)
{
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error || !std::filesystem::is_regular_file(path))
    throw ConfigError(path + ": the map image cannot be read");
  if (size > kMaxMapImageBytes)
    throw ConfigError(path + ": the map image has " + std::to_string(size) + " bytes, more than " +
                      std::to_string(kMaxMapImageBytes));
  std::ifstream in(path, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t at = 0;
  const std::string magic = headerField(data, at);
  long long width = 0, height = 0, max_value = 0;
  const bool parsed = parseIntegerText(headerField(data, at), width) &&
                      parseIntegerText(headerField(data, at), height) &&
                      parseIntegerText(headerField(data, at), max_value);
  if (magic != "P5" || !parsed || width <= 0 || height <= 0 || max_value <= 0 || max_value > 255)
    throw ConfigError(path + ": expected an 8-bit binary PGM (P5, width, height, maxval <= 255)");
  ++at;  // the one blank after maxval
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (at > data.size() || data.size() - at < count)
    throw ConfigError(path + ": the map image is truncated: " + std::to_string(count) + " pixels expected");
  GreyImage image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  const auto first = data.begin() + static_cast<std::ptrdiff_t>(at);
  image.pixels.assign(first, first + static_cast<std::ptrdiff_t>(count));
  if (max_value != 255)
    for (unsigned char& p : image.pixels)
      p = static_cast<unsigned char>(std::lround(p * 255.0 / static_cast<double>(max_value)));
  return image;
}
}  // namespace

PriorMap loadMapFile(const std::string& path, const MappingConfig& grid)
{
  grid.validate();
  ConfigReader reader(loadYamlFile(path), path);
  if (!reader.has("image"))
    reader.fail("image", "<absent>", "the map image's file name (a PGM)");
  const std::string image_name = reader.getString("image", "");
  if (!reader.has("resolution"))
    reader.fail("resolution", "<absent>", "the side of a pixel [m]");
  const double resolution = reader.getDouble("resolution", 0.05, 1e-4, 100.0);
  if (!reader.has("origin"))
    reader.fail("origin", "<absent>", "[x, y, yaw] of the image's lower-left pixel [m, m, rad]");
  const std::vector<double> origin = reader.getDoubleList("origin", { 0.0, 0.0, 0.0 }, -1e6, 1e6, 3);
  if (origin[2] != 0.0)
    reader.fail("origin", "[" + doubleToYamlText(origin[0]) + ", " + doubleToYamlText(origin[1]) + ", " +
                              doubleToYamlText(origin[2]) + "]",
                "a yaw of 0 (the grid is not turned against the world frame)");
  const double occupied_thresh = reader.getDouble("occupied_thresh", 0.65, 0.0, 1.0);
  const double free_thresh = reader.getDouble("free_thresh", 0.196, 0.0, 1.0);
  if (!(free_thresh < occupied_thresh))
    reader.fail("free_thresh", doubleToYamlText(free_thresh),
                "below occupied_thresh (" + doubleToYamlText(occupied_thresh) + ")");
  const int negate = reader.getInt("negate", 0, 0, 1);
  reader.getString("mode", "trinary", { "trinary" });
  reader.finish();

  const std::filesystem::path image_path =
      std::filesystem::path(image_name).is_absolute() ? std::filesystem::path(image_name)
                                                      : std::filesystem::path(path).parent_path() / image_name;
  const GreyImage image = readPgm(image_path.string());

  PriorMap prior;
  prior.columns = grid.columns();
  prior.rows = grid.rows();
  prior.cells.assign(static_cast<std::size_t>(prior.columns) * static_cast<std::size_t>(prior.rows),
                     CellState::UNKNOWN);
  for (int row = 0; row < prior.rows; ++row)
    for (int column = 0; column < prior.columns; ++column)
    {
      // The pixel under the cell's centre; the image's first row is its top.
      const double x = grid.origin_x + (column + 0.5) * grid.resolution;
      const double y = grid.origin_y + (row + 0.5) * grid.resolution;
      const double px = std::floor((x - origin[0]) / resolution);
      const double py = std::floor((y - origin[1]) / resolution);
      if (!(px >= 0.0 && px < image.width && py >= 0.0 && py < image.height))
        continue;
      const std::size_t pixel = static_cast<std::size_t>(image.height - 1 - static_cast<int>(py)) *
                                    static_cast<std::size_t>(image.width) +
                                static_cast<std::size_t>(px);
      const double value = image.pixels[pixel] / 255.0;
      const double occupancy = negate ? value : 1.0 - value;
      CellState& cell = prior.cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(prior.columns) +
                                    static_cast<std::size_t>(column)];
      if (occupancy > occupied_thresh)
        cell = CellState::OCCUPIED;
      else if (occupancy < free_thresh)
        cell = CellState::FREE;
    }
  return prior;
}

}  // namespace snake_ddqn
