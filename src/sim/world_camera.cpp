// SnakeWorld's camera: the plant and the frame of a camera on the head, the world described as a CameraScene.
#include <array>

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
  camera.validate();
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
    m.obstacle_bodies->addToScene(scene);
  if (m.has_plant)
  {
    // A stem up to the centre of the round top, a hemisphere (the sphere's lower half inside the stem) on it.
    const Material green{ kLabelGoal, kGoalColour };
    const double stem = m.plant.height - m.plant.radius;
    if (stem > 0.0)
      scene.cylinders.push_back(
          SceneCylinder{ Vec3{ m.plant_at.x, m.plant_at.y, stem / 2 }, m.plant.radius, stem / 2, green });
    scene.spheres.push_back(SceneSphere{ Vec3{ m.plant_at.x, m.plant_at.y, stem }, m.plant.radius, green });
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
  renderCameraScene(camera, pose, scene, frame);
  frame.stamp = time();
}

}  // namespace snake_ddqn
