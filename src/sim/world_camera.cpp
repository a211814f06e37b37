// SnakeWorld's camera: the plant and the frame of a camera on the head, the world described as a CameraScene.
#include <array>
#include <cmath>

#include "camera_renderer.h"
#include "snake_world_impl.h"

namespace snake_ddqn
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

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

  // The camera on the head: the head's axes (x forward, y left, z up), the mounting point, the pitch down.
  const btTransform& head = m.colliders.front()->getWorldTransform();
  const btMatrix3x3& r = head.getBasis();
  const Vec3 hf = column(r, 0), hl = column(r, 1), hu = column(r, 2);
  const btVector3& o = head.getOrigin();
  const CameraMountConfig& mount = camera.mount;
  CameraPose pose;
  for (std::size_t k = 0; k < 3; ++k)
    pose.position[k] = static_cast<double>(o[static_cast<int>(k)]) + mount.x * hf[k] + mount.y * hl[k] + mount.z * hu[k];
  const double c = std::cos(mount.pitch * kPi / 180.0), s = std::sin(mount.pitch * kPi / 180.0);
  for (std::size_t k = 0; k < 3; ++k)
  {
    pose.forward[k] = c * hf[k] - s * hu[k];
    pose.up[k] = s * hf[k] + c * hu[k];
    pose.left[k] = hl[k];
  }
  renderCameraScene(camera, pose, scene, frame);
  frame.stamp = time();
}

}  // namespace snake_ddqn
