// The camera's renderer: one ray per pixel cast against the scene's shapes (the ground plane, boxes, upright
// cylinders, spheres) in closed form, each shape tried only on the pixels that its box (clipped to the part in
// front of the camera) or, for a sphere, its bounding sphere projects to. No Bullet here: SnakeWorld describes its
// bodies as a CameraScene. Private to src/sim.
#ifndef SNAKE_DDQN_SIM_CAMERA_RENDERER_H
#define SNAKE_DDQN_SIM_CAMERA_RENDERER_H

#include <array>
#include <cstdint>
#include <vector>

#include "snake_ddqn/sim/camera.h"
#include "snake_ddqn/sim/camera_appearance.h"
#include "snake_ddqn/sim/colours.h"

namespace snake_ddqn
{
using Vec3 = std::array<double, 3>;

/// A surface's material: what its label image says and its colour before shading.
struct Material
{
  std::uint16_t label;
  Colour colour;
};

/// A box: centre, world-from-local rotation (rows), half extents along its local axes [m].
struct SceneBox
{
  Vec3 centre;
  std::array<Vec3, 3> rotation;
  Vec3 half_extents;
  Material material;
};

/// A cylinder about the world's vertical through `centre` [m].
struct SceneCylinder
{
  Vec3 centre;
  double radius;
  double half_height;
  Material material;
};

struct SceneSphere
{
  Vec3 centre;
  double radius;
  Material material;
};

/// What the camera can see: the ground z = 0 (seen from above only) and the bodies.
struct CameraScene
{
  std::vector<SceneBox> boxes;
  std::vector<SceneCylinder> cylinders;
  std::vector<SceneSphere> spheres;
};

/// The camera's optical centre and its unit axes in the world: forward (the optical z), left (-x), up (-y).
struct CameraPose
{
  Vec3 position;
  Vec3 forward, left, up;
};

/// Renders `scene` from `pose` into `frame` (resized to the camera's width x height; its stamp is left as is).
/// Each pixel sees the nearest surface in front of the camera along its ray through the pixel's centre;
/// a shape whose surface the ray leaves without entering (the camera inside it) is not seen. The ground's colour
/// and pattern, the sky's colour and the light come from `appearance` (the scene's materials carry their own
/// colours); its default draws the frames of before appearances existed.
void renderCameraScene(const CameraConfig& camera, const CameraPose& pose, const CameraScene& scene,
                       CameraFrame& frame, const CameraAppearance& appearance = CameraAppearance());

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_CAMERA_RENDERER_H
