#include "snake_ddqn/sim/camera_appearance.h"

#include <cmath>
#include <string>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
namespace
{
[[noreturn]] void refuse(const std::string& key, double value, const std::string& expected)
{
  throw ConfigError("camera_appearance: key '" + key + "': value '" + doubleToYamlText(value) +
                    "' is invalid: expected " + expected);
}

void checkColour(const std::string& key, const Colour& c)
{
  const double channels[3] = { c.r, c.g, c.b };
  const char* names[3] = { ".r", ".g", ".b" };
  for (int k = 0; k < 3; ++k)
    if (!(channels[k] >= 0.0 && channels[k] <= 1.0))
      refuse(key + names[k], channels[k], "a colour channel in [0, 1]");
}

void checkPositive(const std::string& key, double value)
{
  if (!(value > 0.0 && std::isfinite(value)))
    refuse(key, value, "a finite size > 0 [m]");
}
}  // namespace

void CameraAppearance::validate() const
{
  checkColour("ground", ground);
  checkColour("ground_alternate", ground_alternate);
  checkColour("static_obstacle", static_obstacle);
  checkColour("moving_obstacle", moving_obstacle);
  checkColour("goal", goal);
  checkColour("sky", sky);
  checkPositive("ground_tile", ground_tile);
  if (!(ambient >= 0.0 && ambient <= 2.0))
    refuse("ambient", ambient, "in [0, 2]");
  if (!(diffuse >= 0.0 && diffuse <= 2.0))
    refuse("diffuse", diffuse, "in [0, 2]");
  const double n = std::sqrt(light_direction[0] * light_direction[0] + light_direction[1] * light_direction[1] +
                             light_direction[2] * light_direction[2]);
  if (!(n > 1e-9 && std::isfinite(n)))
    refuse("light_direction", n, "a finite non-zero direction (its length shown)");
  for (std::size_t i = 0; i < distractors.size(); ++i)
  {
    const Distractor& d = distractors[i];
    const std::string key = "distractors[" + std::to_string(i) + "]";
    if (!std::isfinite(d.x) || !std::isfinite(d.y))
      refuse(key + ".x", std::isfinite(d.x) ? d.y : d.x, "a finite position [m]");
    checkColour(key + ".colour", d.colour);
    if (d.shape == DistractorShape::BOX)
    {
      checkPositive(key + ".length", d.length);
      checkPositive(key + ".width", d.width);
      checkPositive(key + ".height", d.height);
    }
    else
    {
      checkPositive(key + ".radius", d.radius);
      if (d.shape == DistractorShape::CYLINDER)
        checkPositive(key + ".height", d.height);
    }
  }
}

}  // namespace snake_ddqn
