// How the camera's renderer draws the world when a data set wants it to look different: the ground's colours and
// pattern, the obstacles' and the sky's colours, the light, and visual-only distractor objects. The defaults draw
// exactly today's frames (SnakeWorld::renderCamera without an appearance), bit for bit.
#ifndef SNAKE_DDQN_SIM_CAMERA_APPEARANCE_H
#define SNAKE_DDQN_SIM_CAMERA_APPEARANCE_H

#include <array>
#include <cstdint>
#include <vector>

#include "snake_ddqn/sim/colours.h"

namespace snake_ddqn
{
/// What the ground looks like at a point (x, y) of the world [m].
enum class GroundPattern
{
  PLAIN,    ///< `ground` everywhere
  CHECKER,  ///< squares of side `ground_tile`, alternately `ground` and `ground_alternate`
  STRIPES,  ///< stripes of width `ground_tile` across the world's x axis, alternately the two colours
  MOTTLED,  ///< squares of side `ground_tile`, each a blend of the two colours by a hash of the square
};

/// The kinds of distractor: a camera-only object (no Bullet body) the data sets place beside the plant.
enum class DistractorShape
{
  BOX,       ///< an upright box: length x width x height, turned by yaw about the vertical
  CYLINDER,  ///< upright, radius and height, standing on the ground
  SPHERE,    ///< radius, resting on the ground
};

/// One distractor standing on the ground (its bottom at z = 0) at (x, y) [m]; label kLabelDistractor.
struct Distractor
{
  DistractorShape shape = DistractorShape::BOX;
  double x = 0.0, y = 0.0;  ///< [m]
  double yaw = 0.0;         ///< BOX only [rad]
  double length = 0.2, width = 0.2, height = 0.2;  ///< BOX [m]
  double radius = 0.1;      ///< CYLINDER, SPHERE [m]; CYLINDER's height is `height`
  Colour colour{ 0.1, 0.8, 0.2 };
};

/// The label of every distractor pixel (camera.h's labels: 0-3 and obstacles from 16).
constexpr std::uint16_t kLabelDistractor = 4;

/// Everything the renderer may vary. Shading is ambient + diffuse * max(0, n . light) times a material's colour.
struct CameraAppearance
{
  GroundPattern ground_pattern = GroundPattern::PLAIN;
  Colour ground = kGroundColour;
  Colour ground_alternate = kGroundColour;
  double ground_tile = 0.25;  ///< [m], > 0
  Colour static_obstacle = kStaticObstacleColour;
  Colour moving_obstacle = kMovingObstacleColour;
  Colour goal = kGoalColour;
  Colour sky = kSkyColour;
  /// Towards the light, in the world (normalised by the renderer) [1].
  std::array<double, 3> light_direction{ 0.4, 0.25, 0.88 };
  double ambient = 0.45;  ///< [1]
  double diffuse = 0.55;  ///< [1]
  std::vector<Distractor> distractors;

  /// Throws ConfigError "camera_appearance: key '<key>': value '<v>' is invalid: expected ..." for a colour
  /// channel outside [0, 1], ambient or diffuse outside [0, 2], a zero light direction, ground_tile <= 0 or a
  /// distractor with a size <= 0.
  void validate() const;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_CAMERA_APPEARANCE_H
