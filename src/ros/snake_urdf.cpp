#include "snake_ddqn/ros/snake_urdf.h"

#include <array>
#include <sstream>

#include "snake_ddqn/sim/colours.h"

namespace snake_ddqn
{
namespace
{
/// "r g b 1" of a material colour (colours.h).
std::string rgba(const Colour& c)
{
  std::ostringstream out;
  out << c.r << ' ' << c.g << ' ' << c.b << " 1";
  return out.str();
}

std::string framePrefix(const std::string& base_frame)
{
  const std::size_t slash = base_frame.rfind('/');
  return slash == std::string::npos ? "" : base_frame.substr(0, slash + 1);
}
}  // namespace

std::string linkFrame(const std::string& base_frame, int link)
{
  if (link == 0)
    return base_frame;
  return framePrefix(base_frame) + "link_" + std::to_string(link);
}

std::string scanFrame(const std::string& base_frame)
{
  return framePrefix(base_frame) + "scan_link";
}

std::string cameraOpticalFrame(const std::string& base_frame)
{
  return framePrefix(base_frame) + "camera_optical_frame";
}

std::string jointName(int joint)
{
  return "joint_" + std::to_string(joint + 1);
}

std::string snakeUrdf(const SnakeConfig& snake, const std::string& base_frame, const CameraMountConfig& camera)
{
  const SnakeBodyConfig& b = snake.body;
  std::ostringstream out;
  out.precision(15);  // 0.1 prints as 0.1; a millimetre of a metre keeps 12 digits
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- Generated from the snake configuration by snake_ddqn's snake_urdf: do not edit. -->\n"
      << "<robot name=\"snake\">\n"
      << "  <material name=\"head\"><color rgba=\"" << rgba(kHeadColour) << "\"/></material>\n"
      << "  <material name=\"body\"><color rgba=\"" << rgba(kBodyColour) << "\"/></material>\n";
  const double half = 0.5 * b.link_length;
  // Box inertia about the centre [kg m^2].
  const double m = b.link_mass;
  const double ixx = m * (b.link_width * b.link_width + b.link_height * b.link_height) / 12.0;
  const double iyy = m * (b.link_length * b.link_length + b.link_height * b.link_height) / 12.0;
  const double izz = m * (b.link_length * b.link_length + b.link_width * b.link_width) / 12.0;
  for (int link = 0; link < b.link_count; ++link)
  {
    // The head's frame is at its centre; the others' at their head-side joint, the box behind it.
    const double cx = link == 0 ? 0.0 : -half;
    out << "  <link name=\"" << linkFrame(base_frame, link) << "\">\n"
        << "    <visual>\n"
        << "      <origin xyz=\"" << cx << " 0 0\" rpy=\"0 0 0\"/>\n"
        << "      <geometry><box size=\"" << b.link_length << ' ' << b.link_width << ' ' << b.link_height
        << "\"/></geometry>\n"
        << "      <material name=\"" << (link == 0 ? "head" : "body") << "\"/>\n"
        << "    </visual>\n"
        << "    <inertial>\n"
        << "      <origin xyz=\"" << cx << " 0 0\" rpy=\"0 0 0\"/>\n"
        << "      <mass value=\"" << m << "\"/>\n"
        << "      <inertia ixx=\"" << ixx << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << iyy << "\" iyz=\"0\" izz=\"" << izz
        << "\"/>\n"
        << "    </inertial>\n"
        << "  </link>\n";
  }
  for (int joint = 0; joint < snake.jointCount(); ++joint)
  {
    const bool is_pitch = ((joint % 2) == 0) == b.first_joint_is_pitch;
    // From the parent's frame to the joint: half a link behind the head's centre, a whole link behind a
    // joint-framed link's joint.
    const double x = joint == 0 ? -half : -b.link_length;
    out << "  <joint name=\"" << jointName(joint) << "\" type=\"revolute\">\n"
        << "    <parent link=\"" << linkFrame(base_frame, joint) << "\"/>\n"
        << "    <child link=\"" << linkFrame(base_frame, joint + 1) << "\"/>\n"
        << "    <origin xyz=\"" << x << " 0 0\" rpy=\"0 0 0\"/>\n"
        << "    <axis xyz=\"" << (is_pitch ? "0 -1 0" : "0 0 -1") << "\"/>\n"
        << "    <limit lower=\"" << -b.joint_limit << "\" upper=\"" << b.joint_limit << "\" effort=\""
        << b.motor_torque_limit << "\" velocity=\"" << b.motor_max_velocity << "\"/>\n"
        << "  </joint>\n";
  }
  const OpticalPose optical = opticalPose(camera);
  const std::array<double, 3> rpy = optical.rpy();
  out << "  <link name=\"" << cameraOpticalFrame(base_frame) << "\"/>\n"
      << "  <joint name=\"camera_optical_joint\" type=\"fixed\">\n"
      << "    <parent link=\"" << base_frame << "\"/>\n"
      << "    <child link=\"" << cameraOpticalFrame(base_frame) << "\"/>\n"
      << "    <origin xyz=\"" << optical.origin[0] << ' ' << optical.origin[1] << ' ' << optical.origin[2] << "\" rpy=\""
      << rpy[0] << ' ' << rpy[1] << ' ' << rpy[2] << "\"/>\n"
      << "  </joint>\n";
  out << "</robot>\n";
  return out.str();
}

}  // namespace snake_ddqn
