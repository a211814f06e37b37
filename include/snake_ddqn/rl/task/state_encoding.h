// The paper's state encoding (Eq. 8-11) and reward (Eq. 12), free of torch and physics.
#ifndef SNAKE_DDQN_RL_STATE_ENCODING_H
#define SNAKE_DDQN_RL_STATE_ENCODING_H

#include <array>
#include <memory>
#include <string>

#include "snake_ddqn/common/angles.h"
#include "snake_ddqn/rl/task/observation.h"

namespace snake_ddqn
{
constexpr int kStateBins = 121;  ///< i in 0..120 (Eq. 10)
constexpr int kStateRows = 6;    ///< V^i replicated 6 times (the 6 x 121 input)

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
/// The centre of bin i's beta interval (Eq. 10 inverted) [deg], clamped to [-180, 180].
double binCentreDegrees(int bin);

/// The paper's observation (Eq. 10-11): one code, the beta bin i in 0..120, encoded as V^i in each of the
/// 6 rows of the 6 x 121 input (encodeState). Every row is the same, so the agent's fast path applies.
class BetaBinEncoder : public ObservationEncoder
{
public:
  int codeCount() const override { return 1; }
  int codeRange() const override { return kStateBins; }
  int rows() const override { return kStateRows; }
  int columns() const override { return kStateBins; }
  void encode(const ObservationCode* codes, float* out) const override;
  int rowReplicatedCodes() const override { return kStateBins; }
  std::string name() const override { return "paper"; }
};
/// The one BetaBinEncoder, shared (it is stateless).
std::shared_ptr<const ObservationEncoder> betaBinEncoder();

/// An observation of one bin per row, rows that differ: `rows` codes in 0..120, row r encoded as V^(code r)
/// (Eq. 11). E.g. the codes {57, 60, 60, 60, 60, 60}: row 0 as in the paper's input for beta = -6.5 deg,
/// rows 1..5 peaked at column 60. The general path of the agent; with all codes equal it gives the
/// paper's input.
class BinRowsEncoder : public ObservationEncoder
{
public:
  /// `name`: what the codes mean (ObservationEncoder::name). Throws std::invalid_argument for rows < 1.
  explicit BinRowsEncoder(int rows, std::string name = "bin_rows");
  int codeCount() const override { return rows_; }
  int codeRange() const override { return kStateBins; }
  int rows() const override { return rows_; }
  int columns() const override { return kStateBins; }
  void encode(const ObservationCode* codes, float* out) const override;
  std::string name() const override { return name_; }

private:
  int rows_;
  std::string name_;
};

/// Eq. 12 for a non-terminal state: -1 - |beta / scale|, beta [deg].
double stepReward(double beta_deg, double scale = 20.0);

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_STATE_ENCODING_H
