// SnakeWorld's camera: the plant and the frame of a camera on the head, the world described as a CameraScene.
#include <array>
#include <cmath>

#include "camera_renderer.h"
#include "snake_world_impl.h"

namespace snake_ddqn
{
namespace
{
Vec3 column(const btMatrix3x3& r, int k)
{
  return Vec3{ r[0][k], r[1][k], r[2][k] };
}
}  // namespace

void SnakeWorld::setPlant(const PlantConfig& plant, double x, double y)
{
  plant.validate();
  impl_->has_plant = true;
  impl_->plant = plant;
  impl_->plant_at = PlanePoint{ x, y };
}

void SnakeWorld::clearPlant()
{
  impl_->has_plant = false;
}

void SnakeWorld::renderCamera(const CameraConfig& camera, CameraFrame& frame) const
{
  renderCamera(camera, CameraAppearance(), frame);
}

void SnakeWorld::renderCamera(const CameraConfig& camera, const CameraAppearance& appearance, CameraFrame& frame) const
{
  camera.validate();
  appearance.validate();
  const Impl& m = *impl_;
  CameraScene scene;
  const SnakeBodyConfig& body = m.snake.body;
  const Vec3 half{ body.link_length / 2, body.link_width / 2, body.link_height / 2 };
  for (std::size_t b = 0; b < m.colliders.size(); ++b)
  {
    const btTransform& tr = m.colliders[b]->getWorldTransform();
    const btVector3& p = tr.getOrigin();
    const btMatrix3x3& r = tr.getBasis();
    scene.boxes.push_back(SceneBox{ Vec3{ p.x(), p.y(), p.z() }, { column(r, 0), column(r, 1), column(r, 2) }, half,
                                    Material{ kLabelSnake, b == 0 ? kHeadColour : kBodyColour } });
  }
  if (m.obstacle_bodies)
    m.obstacle_bodies->addToScene(scene, appearance.static_obstacle, appearance.moving_obstacle);
  if (m.has_plant)
  {
    // A stem up to the centre of the round top, a hemisphere (the sphere's lower half inside the stem) on it.
    const Material green{ kLabelGoal, appearance.goal };
    const double stem = m.plant.height - m.plant.radius;
    if (stem > 0.0)
      scene.cylinders.push_back(
          SceneCylinder{ Vec3{ m.plant_at.x, m.plant_at.y, stem / 2 }, m.plant.radius, stem / 2, green });
    scene.spheres.push_back(SceneSphere{ Vec3{ m.plant_at.x, m.plant_at.y, stem }, m.plant.radius, green });
  }
  for (const Distractor& d : appearance.distractors)
  {
    const Material material{ kLabelDistractor, d.colour };
    switch (d.shape)
    {
      case DistractorShape::BOX:
      {
        const double c = std::cos(d.yaw), s = std::sin(d.yaw);
        scene.boxes.push_back(SceneBox{ Vec3{ d.x, d.y, d.height / 2 },
                                        { Vec3{ c, s, 0.0 }, Vec3{ -s, c, 0.0 }, Vec3{ 0.0, 0.0, 1.0 } },
                                        Vec3{ d.length / 2, d.width / 2, d.height / 2 }, material });
        break;
      }
      case DistractorShape::CYLINDER:
        scene.cylinders.push_back(SceneCylinder{ Vec3{ d.x, d.y, d.height / 2 }, d.radius, d.height / 2, material });
        break;
      case DistractorShape::SPHERE:
        scene.spheres.push_back(SceneSphere{ Vec3{ d.x, d.y, d.radius }, d.radius, material });
        break;
    }
  }

  // The camera on the head: the optical frame's axes on the head link (opticalPose) in the world.
  const btTransform& head = m.colliders.front()->getWorldTransform();
  const btMatrix3x3& r = head.getBasis();
  const btVector3& o = head.getOrigin();
  const OpticalPose optical = opticalPose(camera.mount);
  auto inWorld = [&](const Vec3& v) {
    Vec3 w;
    for (int k = 0; k < 3; ++k)
      w[static_cast<std::size_t>(k)] = r[k][0] * v[0] + r[k][1] * v[1] + r[k][2] * v[2];
    return w;
  };
  auto axis = [&](std::size_t j, double sign) {
    return inWorld(Vec3{ sign * optical.rotation[0][j], sign * optical.rotation[1][j], sign * optical.rotation[2][j] });
  };
  CameraPose pose;
  const Vec3 mount = inWorld(optical.origin);
  pose.position = Vec3{ o.x() + mount[0], o.y() + mount[1], o.z() + mount[2] };
  pose.forward = axis(2, 1.0);
  pose.left = axis(0, -1.0);
  pose.up = axis(1, -1.0);
  renderCameraScene(camera, pose, scene, frame, appearance);
  frame.stamp = time();
}

}  // namespace snake_ddqn
