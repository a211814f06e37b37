// The material colours of the simulated scene, one place for the camera's renderer and the displays.
#ifndef SNAKE_DDQN_SIM_COLOURS_H
#define SNAKE_DDQN_SIM_COLOURS_H

namespace snake_ddqn
{
/// A linear RGB colour, each channel in [0, 1].
struct Colour
{
  double r, g, b;
};

constexpr Colour kHeadColour{ 0.85, 0.15, 0.1 };
constexpr Colour kBodyColour{ 0.95, 0.6, 0.1 };
constexpr Colour kStaticObstacleColour{ 0.45, 0.45, 0.55 };
constexpr Colour kMovingObstacleColour{ 0.3, 0.45, 0.9 };
/// The goal: the paper's plant.
constexpr Colour kGoalColour{ 0.1, 0.8, 0.2 };
/// The terrain's ground (sand-brown, unlike every body).
constexpr Colour kGroundColour{ 0.55, 0.45, 0.35 };
/// What a camera pixel shows where it sees nothing within its far range.
constexpr Colour kSkyColour{ 0.7, 0.8, 0.95 };

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_SIM_COLOURS_H
