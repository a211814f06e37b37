// The paper's state encoding (Eq. 8-11) and reward (Eq. 12), free of torch and physics.
#ifndef SNAKE_DDQN_RL_STATE_ENCODING_H
#define SNAKE_DDQN_RL_STATE_ENCODING_H

#include <array>

namespace snake_ddqn
{
constexpr int kStateBins = 121;  ///< i in 0..120 (Eq. 10)
constexpr int kStateRows = 6;    ///< V^i replicated 6 times (the 6 x 121 input)

/// Wraps an angle [deg] into [-180, 180]; values already in that range (both ends included) are unchanged,
/// others map into [-180, 180).
double wrapDegrees(double angle_deg);
/// Eq. 8-9: beta = theta - yaw [deg] in [-180, 180], theta = atan2(qy - py, qx - px) (all four quadrants).
/// Head (px, py) and goal (qx, qy) [m], yaw [rad].
double computeBeta(double head_x, double head_y, double yaw_rad, double goal_x, double goal_y);
/// Eq. 10: i = floor(beta / 3 + 60), clamped to 0..120 (beta = 180 gives 120). Throws std::invalid_argument
/// for a non-finite beta.
int betaToBin(double beta_deg);
/// Eq. 11: V^i, 1 at i, 0.75 at i +- 1, 0.5 at i +- 2, 0 elsewhere (neighbours outside 0..120 dropped).
/// Throws std::out_of_range for a bin outside 0..120.
std::array<float, kStateBins> encodeBin(int bin);
/// The network input of a bin: V^i replicated into kStateRows rows, row-major (6 x 121).
std::array<float, kStateRows * kStateBins> encodeState(int bin);
/// Eq. 12 for a non-terminal state: -1 - |beta / scale|, beta [deg].
double stepReward(double beta_deg, double scale = 20.0);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_STATE_ENCODING_H
