// A pinhole camera on the snake's head and the plant that marks the goal (config/camera.yaml): plain data,
// read and checked in one place, and the frame the SnakeWorld renders for it.
#ifndef SNAKE_DDQN_SIM_CAMERA_H
#define SNAKE_DDQN_SIM_CAMERA_H

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snake_ddqn
{
/// Where the camera sits on the head link and how it looks. The head frame: x forward along the head, y to
/// its left, z up, origin at the head link's centre.
struct CameraMountConfig
{
  double x = 0.05;    ///< [m] the head's front face (half of a 0.10 m link)
  double y = 0.0;     ///< [m]
  double z = 0.0;     ///< [m] on the head's axis (0.03 m above flat ground)
  double pitch = 0.0; ///< tilt of the view about the head's y axis [deg]; positive looks down
  void validate() const;
};

/// The goal as the camera sees it: the paper's plant, an upright green cylinder with a round (hemisphere)
/// top, standing on the ground at the goal. Visual only: it never collides and the range sensor does not see it.
struct PlantConfig
{
  double radius = 0.06;  ///< of the stem and its round top [m]
  double height = 0.3;   ///< from the ground to the top of the round top [m], at least radius
  void validate() const;
};

/// The pinhole model of a camera in ROS's CameraInfo convention: pixel (u, v) = (column, row), the centre of
/// pixel (0, 0) at (0, 0); a point at (x, y, z) in the optical frame (REP 103: z forward, x right, y down)
/// appears at u = fx x / z + cx, v = fy y / z + cy.
struct CameraIntrinsics
{
  double fx, fy, cx, cy;  ///< [px]
};

/// config/camera.yaml: {enabled, width, height, horizontal_fov, near, far, mount: {...}, plant: {...}}; absent
/// keys keep these defaults (a small wide-angle module on a snake's head, rendered once per action).
struct CameraConfig
{
  /// The task renders one frame per action (snake_task.h). Off (the default): no frame, the paper's task bit
  /// for bit.
  bool enabled = false;
  int width = 160;              ///< [px]
  int height = 120;             ///< [px]
  double horizontal_fov = 100;  ///< [deg]; square pixels, the vertical field of view follows from the aspect
  double near = 0.02;           ///< nearer surfaces read depth -infinity (REP 118: too close) [m]
  double far = 4.0;             ///< farther surfaces are not seen: depth +infinity, label kLabelNone [m]
  CameraMountConfig mount;
  PlantConfig plant;
  /// A device's own pinhole model (its CameraInfo's K), which cameraIntrinsics then returns instead of the
  /// symmetric one of width and horizontal_fov: a real camera's fx, fy and principal point differ from it. No
  /// key of camera.yaml; the simulator never sets it. fx, fy > 0 and all finite (validate).
  std::optional<CameraIntrinsics> intrinsics;

  /// Throws ConfigError "camera: key '<key>': value '<v>' is invalid: expected ..." for a field out of its
  /// table's range or near >= far.
  void validate() const;
};

/// camera.intrinsics if set, else the symmetric model: fx = fy = width / 2 / tan(horizontal_fov / 2), the
/// principal point at the image's centre.
CameraIntrinsics cameraIntrinsics(const CameraConfig& camera);

/// The optical frame on the head link: its origin at the mount [m] and its rotation, the optical axes (x right,
/// y down, z forward) as the columns of a matrix in the head frame (x forward, y left, z up), pitched down by
/// mount.pitch.
struct OpticalPose
{
  std::array<double, 3> origin;
  std::array<std::array<double, 3>, 3> rotation;  ///< [row][column]
  /// The same rotation as URDF roll-pitch-yaw (fixed axes x, y, z) [rad] and as a quaternion (x, y, z, w).
  std::array<double, 3> rpy() const;
  std::array<double, 4> quaternion() const;
};
OpticalPose opticalPose(const CameraMountConfig& mount);

/// What a pixel of a label image sees. Obstacle i of SnakeWorld::obstacles() is kLabelFirstObstacle + i.
constexpr std::uint16_t kLabelNone = 0;  ///< nothing within the far range
constexpr std::uint16_t kLabelGround = 1;
constexpr std::uint16_t kLabelSnake = 2;  ///< a link of the snake's own body
constexpr std::uint16_t kLabelGoal = 3;   ///< the plant
constexpr std::uint16_t kLabelFirstObstacle = 16;

/// One rendered frame, row-major from the top-left pixel.
struct CameraFrame
{
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]
  double stamp = 0.0;  ///< the world's simulated time when it was taken [s]
  std::vector<std::uint8_t> rgb;      ///< 3 bytes a pixel (rgb8), shaded material colours (colours.h)
  /// Along the optical axis (REP 118) [m]: +infinity where nothing is within `far`, -infinity nearer than `near`.
  std::vector<float> depth;
  std::vector<std::uint16_t> labels;  ///< kLabel... per pixel

  std::size_t index(int column, int row) const
  {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(column);
  }
};

/// Reads camera.yaml's keys from `root`; unknown keys (with a "did you mean"), values out of range and the rules
/// between fields are ConfigErrors naming `source`, the key, the value and what was expected.
CameraConfig cameraConfigFromYaml(const YAML::Node& root, const std::string& source);
CameraConfig loadCameraConfig(const std::string& path);
/// The values in effect, in the layout of camera.yaml (what cameraConfigFromYaml reads back).
YAML::Node cameraConfigToYaml(const CameraConfig& config);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_CAMERA_H
