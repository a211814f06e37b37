// The camera's and the plant's parameters (config/camera.yaml), read and checked in one place.
#include "snake_ddqn/sim/camera.h"

#include <cmath>

#include "snake_ddqn/common/config_fields.h"

namespace snake_ddqn
{
namespace
{

const FieldTable<CameraConfig>& cameraFields()
{
  using C = CameraConfig;
  static const FieldTable<C> table = {
    field("enabled", &C::enabled, "render one frame per action"),
    field("width", &C::width, 8, 4096, "px", "image columns"),
    field("height", &C::height, 8, 4096, "px", "image rows"),
    field("horizontal_fov", &C::horizontal_fov, 1.0, 170.0, "deg", "horizontal field of view"),
    field("near", &C::near, 0.001, 10.0, "m", "nearer surfaces read depth -inf"),
    field("far", &C::far, 0.01, 1000.0, "m", "farther surfaces are not seen"),
  };
  return table;
}

const FieldTable<CameraMountConfig>& mountFields()
{
  using M = CameraMountConfig;
  static const FieldTable<M> table = {
    field("x", &M::x, -1.0, 1.0, "m", "forward of the head link's centre"),
    field("y", &M::y, -1.0, 1.0, "m", "left of the head link's centre"),
    field("z", &M::z, -1.0, 1.0, "m", "above the head link's centre"),
    field("pitch", &M::pitch, -90.0, 90.0, "deg", "tilt of the view, positive down"),
  };
  return table;
}

const FieldTable<PlantConfig>& plantFields()
{
  using P = PlantConfig;
  static const FieldTable<P> table = {
    field("radius", &P::radius, 0.005, 1.0, "m", "of the stem and its round top"),
    field("height", &P::height, 0.005, 5.0, "m", "ground to the top of the round top"),
  };
  return table;
}
}  // namespace

void CameraMountConfig::validate() const
{
  checkFields("mount", mountFields(), *this);
}

void PlantConfig::validate() const
{
  checkFields("plant", plantFields(), *this);
  if (!(height >= radius))
    throw ConfigError("plant: key 'height': value '" + doubleToYamlText(height) +
                      "' is invalid: expected at least radius (" + doubleToYamlText(radius) + " m)");
}

void CameraConfig::validate() const
{
  checkFields("camera", cameraFields(), *this);
  if (!(near < far))
    throw ConfigError("camera: key 'far': value '" + doubleToYamlText(far) + "' is invalid: expected more than near (" +
                      doubleToYamlText(near) + " m)");
  mount.validate();
  plant.validate();
  if (intrinsics)
  {
    struct Value
    {
      const char* key;
      double value;
      bool positive;  ///< a focal length
    };
    const CameraIntrinsics& k = *intrinsics;
    for (const Value& v : { Value{ "fx", k.fx, true }, Value{ "fy", k.fy, true }, Value{ "cx", k.cx, false },
                            Value{ "cy", k.cy, false } })
      if (!std::isfinite(v.value) || (v.positive && !(v.value > 0.0)))
        throw ConfigError(std::string("camera: key 'intrinsics.") + v.key + "': value '" + doubleToYamlText(v.value) +
                          "' is invalid: expected a finite number" + (v.positive ? " above 0" : "") + " [px]");
  }
}

CameraIntrinsics cameraIntrinsics(const CameraConfig& camera)
{
  if (camera.intrinsics)
    return *camera.intrinsics;
  const double f = camera.width / 2.0 / std::tan(camera.horizontal_fov * M_PI / 360.0);
  return CameraIntrinsics{ f, f, camera.width / 2.0 - 0.5, camera.height / 2.0 - 0.5 };
}

OpticalPose opticalPose(const CameraMountConfig& mount)
{
  const double c = std::cos(mount.pitch * M_PI / 180.0), s = std::sin(mount.pitch * M_PI / 180.0);
  // Columns: x right = -left, y down = -(pitched up), z forward (pitched down), in the head frame.
  const std::array<double, 3> x{ 0.0, -1.0, 0.0 }, y{ -s, 0.0, -c }, z{ c, 0.0, -s };
  OpticalPose pose;
  pose.origin = { mount.x, mount.y, mount.z };
  for (std::size_t i = 0; i < 3; ++i)
    pose.rotation[i] = { x[i], y[i], z[i] };
  return pose;
}

std::array<double, 3> OpticalPose::rpy() const
{
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  const auto& r = rotation;
  // + 0.0: a pitch of -0 (no pitch) prints as 0 in the URDF.
  return { std::atan2(r[2][1], r[2][2]), std::asin(-r[2][0]) + 0.0, std::atan2(r[1][0], r[0][0]) };
}

std::array<double, 4> OpticalPose::quaternion() const
{
  const auto& r = rotation;
  const double trace = r[0][0] + r[1][1] + r[2][2];
  double x, y, z, w;
  if (trace > 0.0)
  {
    const double s = 2.0 * std::sqrt(1.0 + trace);
    w = 0.25 * s;
    x = (r[2][1] - r[1][2]) / s;
    y = (r[0][2] - r[2][0]) / s;
    z = (r[1][0] - r[0][1]) / s;
  }
  else if (r[0][0] > r[1][1] && r[0][0] > r[2][2])
  {
    const double s = 2.0 * std::sqrt(1.0 + r[0][0] - r[1][1] - r[2][2]);
    w = (r[2][1] - r[1][2]) / s;
    x = 0.25 * s;
    y = (r[0][1] + r[1][0]) / s;
    z = (r[0][2] + r[2][0]) / s;
  }
  else if (r[1][1] > r[2][2])
  {
    const double s = 2.0 * std::sqrt(1.0 + r[1][1] - r[0][0] - r[2][2]);
    w = (r[0][2] - r[2][0]) / s;
    x = (r[0][1] + r[1][0]) / s;
    y = 0.25 * s;
    z = (r[1][2] + r[2][1]) / s;
  }
  else
  {
    const double s = 2.0 * std::sqrt(1.0 + r[2][2] - r[0][0] - r[1][1]);
    w = (r[1][0] - r[0][1]) / s;
    x = (r[0][2] + r[2][0]) / s;
    y = (r[1][2] + r[2][1]) / s;
    z = 0.25 * s;
  }
  return { x, y, z, w };
}

CameraConfig cameraConfigFromYaml(const YAML::Node& root, const std::string& source)
{
  ConfigReader reader(root, source);
  CameraConfig config;
  readFields(reader, cameraFields(), config);
  readChildFields(reader, "mount", mountFields(), config.mount);
  readChildFields(reader, "plant", plantFields(), config.plant);
  reader.finish();
  validateFrom(source, config);
  return config;
}

CameraConfig loadCameraConfig(const std::string& path)
{
  return cameraConfigFromYaml(loadYamlFile(path), path);
}

YAML::Node cameraConfigToYaml(const CameraConfig& config)
{
  YAML::Node node = fieldsToYaml(cameraFields(), config);
  node["mount"] = fieldsToYaml(mountFields(), config.mount);
  node["plant"] = fieldsToYaml(plantFields(), config.plant);
  return node;
}

}  // namespace snake_ddqn
