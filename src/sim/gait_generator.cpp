// Commanded joint angles of the three gaits (compound serpenoid, Tesch et al. 2009).
#include "snake_ddqn/sim/gait_generator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace snake_ddqn
{
namespace
{
constexpr double kTwoPi = 6.283185307179586476925286766559;

/// Smooth 0 -> 1 over s in [0, 1] with zero slope at both ends (C1 blend, no kink in the command).
double smoothStep(double s)
{
  if (s <= 0.0)
    return 0.0;
  if (s >= 1.0)
    return 1.0;
  return s * s * (3.0 - 2.0 * s);
}

/// Blend weight at transition progress s in [0, 1] for a parameter going from `from` to `to`: what
/// shrinks does so in the first half of the transition, what grows in the second half, what keeps its
/// size (e.g. an offset changing sign) over the whole transition. So a switch from lateral undulation to
/// the vertical wave first straightens the body and only then lifts it: lifting a curved body tips the
/// square-section snake onto its side.
double blendWeight(double s, double from, double to)
{
  const double a = std::abs(from);
  const double b = std::abs(to);
  if (b < a)
    return smoothStep(2.0 * s);
  if (b > a)
    return smoothStep(2.0 * s - 1.0);
  return smoothStep(s);
}

SerpenoidWave blend(const SerpenoidWave& a, const SerpenoidWave& b, double s)
{
  SerpenoidWave out;
  const double w_amplitude = blendWeight(s, a.amplitude, b.amplitude);
  out.amplitude = a.amplitude + w_amplitude * (b.amplitude - a.amplitude);
  out.offset = a.offset + blendWeight(s, a.offset, b.offset) * (b.offset - a.offset);
  // The spatial phase moves with the amplitude, so it changes while the wave is small.
  out.phase_lag = a.phase_lag + w_amplitude * (b.phase_lag - a.phase_lag);
  return out;
}
}  // namespace

const char* gaitName(Gait gait)
{
  switch (gait)
  {
    case Gait::RECTILINEAR:
      return "rectilinear";
    case Gait::LEFT_SERPENTINE:
      return "left_serpentine";
    case Gait::RIGHT_SERPENTINE:
      return "right_serpentine";
  }
  return "unknown";
}

Gait gaitFromName(const std::string& name)
{
  for (int i = 0; i < kGaitCount; ++i)
  {
    const Gait gait = static_cast<Gait>(i);
    if (name == gaitName(gait))
      return gait;
  }
  std::ostringstream msg;
  std::vector<std::string> names;
  msg << "unknown gait '" << name << "': expected one of";
  for (int i = 0; i < kGaitCount; ++i)
  {
    names.push_back(gaitName(static_cast<Gait>(i)));
    msg << (i == 0 ? " " : ", ") << names.back();
  }
  const std::string near = closestMatch(name, names);
  if (!near.empty())
    msg << " (did you mean '" << near << "'?)";
  throw ConfigError(msg.str());
}

GaitGenerator::GaitGenerator(const GaitConfig& config, int joint_count, bool first_joint_is_pitch)
  : config_(config), joint_count_(joint_count), first_joint_is_pitch_(first_joint_is_pitch)
{
  if (joint_count_ < 1)
    throw ConfigError("GaitGenerator: joint_count must be >= 1, got " + std::to_string(joint_count_));
  if (config_.gaits.size() != static_cast<std::size_t>(kGaitCount))
    throw ConfigError("GaitGenerator: expected " + std::to_string(kGaitCount) + " gaits, got " +
                      std::to_string(config_.gaits.size()));
  for (int i = 0; i < kGaitCount; ++i)
  {
    const std::string expected = gaitName(static_cast<Gait>(i));
    if (config_.gaits[i].name != expected)
      throw ConfigError("GaitGenerator: gait " + std::to_string(i) + " must be '" + expected + "', got '" +
                        config_.gaits[i].name + "'");
  }
  if (!(config_.frequency >= 0.0) || !(config_.transition_time >= 0.0))
    throw ConfigError("GaitGenerator: frequency and transition_time must be >= 0");
  reset();
}

void GaitGenerator::reset()
{
  // A straight body: all amplitudes and offsets zero. The first select() blends from it, which ramps the
  // waves up from rest. The phase lags are taken from the first gait so that only amplitudes ramp.
  from_pitch_ = SerpenoidWave{};
  from_yaw_ = SerpenoidWave{};
  from_pitch_.phase_lag = config_.gaits[0].pitch.phase_lag;
  from_yaw_.phase_lag = config_.gaits[0].yaw.phase_lag;
  to_pitch_ = from_pitch_;
  to_yaw_ = from_yaw_;
  switch_time_ = 0.0;
  has_gait_ = false;
  current_ = Gait::RECTILINEAR;
}

void GaitGenerator::blended(double t, SerpenoidWave& pitch, SerpenoidWave& yaw) const
{
  double s = 1.0;  // progress of the transition
  if (config_.transition_time > 0.0)
    s = std::min(1.0, std::max(0.0, (t - switch_time_) / config_.transition_time));
  pitch = blend(from_pitch_, to_pitch_, s);
  yaw = blend(from_yaw_, to_yaw_, s);
}

void GaitGenerator::select(Gait gait, double t)
{
  const int index = static_cast<int>(gait);
  if (index < 0 || index >= kGaitCount)
    throw std::invalid_argument("GaitGenerator::select: gait index " + std::to_string(index) + " out of range");
  // Start the new blend from wherever the parameters are now (possibly mid-blend): continuous command.
  SerpenoidWave pitch_now, yaw_now;
  blended(t, pitch_now, yaw_now);
  if (!has_gait_)
  {
    // From a straight body, keep the new gait's phase lags so that only amplitudes and offsets ramp.
    pitch_now.phase_lag = config_.gaits[index].pitch.phase_lag;
    yaw_now.phase_lag = config_.gaits[index].yaw.phase_lag;
  }
  from_pitch_ = pitch_now;
  from_yaw_ = yaw_now;
  to_pitch_ = config_.gaits[index].pitch;
  to_yaw_ = config_.gaits[index].yaw;
  switch_time_ = t;
  has_gait_ = true;
  current_ = gait;
}

void GaitGenerator::command(double t, std::vector<double>& angles) const
{
  angles.resize(static_cast<std::size_t>(joint_count_));
  SerpenoidWave pitch, yaw;
  blended(t, pitch, yaw);
  const double phase = kTwoPi * config_.frequency * t;
  for (int k = 0; k < joint_count_; ++k)
  {
    const bool is_pitch = ((k % 2) == 0) == first_joint_is_pitch_;
    const SerpenoidWave& wave = is_pitch ? pitch : yaw;
    const int index_in_group = k / 2;  // joints alternate, so each group has every second joint
    angles[static_cast<std::size_t>(k)] =
        wave.offset + wave.amplitude * std::sin(phase + static_cast<double>(index_in_group) * wave.phase_lag);
  }
}

bool GaitGenerator::isPitchJoint(int k) const
{
  return ((k % 2) == 0) == first_joint_is_pitch_;
}

}  // namespace snake_ddqn
