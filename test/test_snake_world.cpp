// SnakeWorld / SnakeSimulator: what each gait physically does on every shipped terrain, friction as the
// only propulsion, determinism, long-run stability and blow-up detection.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "snake_ddqn/sim/snake_simulator.h"
#include "snake_ddqn/sim/terrain.h"

namespace snake_ddqn
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
const std::string kConfigDir = std::string(SNAKE_DDQN_SOURCE_DIR) + "/config";

double wrap(double a)
{
  while (a > kPi)
    a -= 2 * kPi;
  while (a <= -kPi)
    a += 2 * kPi;
  return a;
}

/// Roll of a link about its own forward axis (ZYX Euler) [rad]; about +-pi/2 once the snake lies on its side.
double roll(const LinkPose& p)
{
  return std::atan2(2.0 * (p.qy * p.qz + p.qw * p.qx), 1.0 - 2.0 * (p.qx * p.qx + p.qy * p.qy));
}

struct Com
{
  double x = 0.0, y = 0.0;
};

Com centreOfMass(const SnakeWorld& w)  // all links have the same mass
{
  Com c;
  const auto poses = w.linkPoses();
  for (const auto& p : poses)
  {
    c.x += p.x / poses.size();
    c.y += p.y / poses.size();
  }
  return c;
}

/// What one gait did over `actions` actions after one warm-up action, from (0, 0) heading +x.
struct GaitEffect
{
  double forward_per_action = 0.0;  ///< head displacement along the start heading / action [m]
  double path_per_action = 0.0;     ///< head path (action-end to action-end) / action [m]
  double turn_per_action = 0.0;     ///< heading change / action [deg]
  bool ok = true;
};

class SnakeWorldTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    snake_ = loadSnakeConfig(kConfigDir + "/snake.yaml");
    gaits_ = loadGaitConfig(kConfigDir + "/gaits.yaml");
    terrains_ = TerrainLibrary::load(kConfigDir + "/terrains.yaml");
  }

  GaitEffect measure(const TerrainConfig& terrain, Gait gait, int actions) const
  {
    SnakeSimulator sim(snake_, gaits_, terrain);
    sim.reset(0.0, 0.0, 0.0);
    GaitEffect e;
    e.ok = sim.executeAction(gait);
    const double x0 = sim.world().headX(), y0 = sim.world().headY(), yaw0 = sim.world().headYaw();
    double px = x0, py = y0, yaw = yaw0, turned = 0.0, path = 0.0;
    for (int i = 0; i < actions && e.ok; ++i)
    {
      e.ok = sim.executeAction(gait);
      const SnakeWorld& w = sim.world();
      turned += wrap(w.headYaw() - yaw);
      yaw = w.headYaw();
      path += std::hypot(w.headX() - px, w.headY() - py);
      px = w.headX();
      py = w.headY();
    }
    e.forward_per_action = ((px - x0) * std::cos(yaw0) + (py - y0) * std::sin(yaw0)) / actions;
    e.path_per_action = path / actions;
    e.turn_per_action = turned * 180.0 / kPi / actions;
    return e;
  }

  SnakeConfig snake_;
  GaitConfig gaits_;
  TerrainLibrary terrains_;
};

std::vector<LinkPose> runRandomGaits(SnakeSimulator& sim, unsigned seed, int actions)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, kGaitCount - 1);
  for (int i = 0; i < actions; ++i)
    EXPECT_TRUE(sim.executeAction(static_cast<Gait>(pick(rng))));
  return sim.world().linkPoses();
}

bool bitIdentical(const std::vector<LinkPose>& a, const std::vector<LinkPose>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(LinkPose)) == 0;
}
}  // namespace

TEST_F(SnakeWorldTest, ResetPutsAStraightSnakeAtRest)
{
  SnakeWorld world(snake_, terrains_.get("default"));
  for (double yaw : { 0.0, 1.0, -2.5, kPi })
  {
    world.reset(1.5, -0.7, yaw);
    EXPECT_EQ(world.time(), 0.0);
    EXPECT_FALSE(world.blownUp());
    EXPECT_NEAR(world.headX(), 1.5, 1e-6);
    EXPECT_NEAR(world.headY(), -0.7, 1e-6);
    EXPECT_NEAR(wrap(world.headYaw() - yaw), 0.0, 1e-6);
    EXPECT_GT(world.headYaw(), -kPi);
    EXPECT_LE(world.headYaw(), kPi);
    const auto q = world.jointAngles();
    ASSERT_EQ(q.size(), 10u);
    for (double a : q)
      EXPECT_EQ(a, 0.0);
    const auto poses = world.linkPoses();
    ASSERT_EQ(poses.size(), 11u);
    // Links lie one behind the other along -heading, resting on the ground.
    for (std::size_t i = 0; i < poses.size(); ++i)
    {
      const double back = 0.1 * static_cast<double>(i);
      EXPECT_NEAR(poses[i].x, 1.5 - back * std::cos(yaw), 1e-5) << i;
      EXPECT_NEAR(poses[i].y, -0.7 - back * std::sin(yaw), 1e-5) << i;
      EXPECT_NEAR(poses[i].z, 0.03, 1e-6) << i;
    }
  }
  world.reset(0, 0, -kPi);
  EXPECT_NEAR(world.headYaw(), kPi, 1e-6) << "headYaw is in (-pi, pi]";
}

TEST_F(SnakeWorldTest, AtRestWithStraightTargetsTheSnakeStaysPut)
{
  SnakeWorld world(snake_, terrains_.get("metallic"));
  world.reset(0.3, 0.2, 0.5);
  world.setJointTargets(std::vector<double>(10, 0.0));
  const long steps = std::lround(2.0 / snake_.physics.time_step);
  for (long i = 0; i < steps; ++i)
    world.step();
  EXPECT_NEAR(world.time(), 2.0, 1e-9);
  EXPECT_NEAR(world.headX(), 0.3, 0.002);
  EXPECT_NEAR(world.headY(), 0.2, 0.002);
  EXPECT_NEAR(world.headYaw(), 0.5, 0.01);
  EXPECT_FALSE(world.blownUp());
}

TEST_F(SnakeWorldTest, ServosFollowTheirTargets)
{
  SnakeWorld world(snake_, terrains_.get("default"));
  std::vector<double> target(10, 0.0);
  target[1] = 0.4;   // a yaw joint
  target[4] = -0.3;  // a pitch joint
  target[7] = 5.0;   // beyond the joint limit: clamped to 1.2
  world.setJointTargets(target);
  // The first step pushes each joint hard towards its target, and never past the torque limit.
  world.step();
  const double limit = snake_.body.motor_torque_limit;
  EXPECT_GT(world.jointTorques()[7], 0.5 * limit);
  EXPECT_LT(world.jointTorques()[4], -0.5 * limit);
  double worst = 0.0;
  while (world.time() < 1.0 - 1e-9)
  {
    world.step();
    for (double torque : world.jointTorques())
      worst = std::max(worst, std::abs(torque));
  }
  EXPECT_LE(worst, limit * (1 + 1e-6));
  EXPECT_GT(std::abs(world.jointTorques()[4]), 0.05) << "holding part of the body up takes torque";
  const auto q = world.jointAngles();
  EXPECT_NEAR(q[1], 0.4, 0.005);
  // The pitch joint holds part of the body up against gravity and the ground contacts, which the 5 solver
  // iterations do not fully converge: 0.021 rad short at 120 Hz, 0.011 at 240 Hz, 0.003 with 20 iterations.
  EXPECT_NEAR(q[4], -0.3, 0.025);
  EXPECT_NEAR(q[7], snake_.body.joint_limit, 0.01);
  EXPECT_NEAR(q[0], 0.0, 0.005);
  EXPECT_THROW(world.setJointTargets(std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST_F(SnakeWorldTest, YawJointsBendLeftForPositiveAngles)
{
  // Positive yaw angles curve the body counter-clockwise from tail to head, like the path of a left
  // turn: seen from the head, the tail then lies behind and to the left.
  SnakeWorld world(snake_, terrains_.get("default"));
  std::vector<double> target(10, 0.0);
  for (int k = 1; k < 10; k += 2)
    target[k] = 0.2;
  world.setJointTargets(target);
  for (int i = 0; i < 240; ++i)
    world.step();
  const auto poses = world.linkPoses();
  const double heading = world.headYaw();
  const double side = -(poses.back().x - poses.front().x) * std::sin(heading) +
                      (poses.back().y - poses.front().y) * std::cos(heading);
  EXPECT_GT(side, 0.1);
}

TEST_F(SnakeWorldTest, EveryGaitDoesWhatItsNameSaysOnEveryTerrain)
{
  // From the origin heading +x, after one warm-up action, over 6 actions of 1 s. Thresholds are about
  // half of what the shipped tuning gives on the slowest terrain (mud), so they catch a broken gait
  // (wrong direction, no propulsion, no turn) without pinning the tuning.
  const int actions = 6;
  for (const auto& name : terrains_.names())
  {
    SCOPED_TRACE("terrain " + name);
    const TerrainConfig& terrain = terrains_.get(name);
    const GaitEffect rect = measure(terrain, Gait::RECTILINEAR, actions);
    const GaitEffect left = measure(terrain, Gait::LEFT_SERPENTINE, actions);
    const GaitEffect right = measure(terrain, Gait::RIGHT_SERPENTINE, actions);
    std::printf("%-9s rectilinear %.3f m/action (turn %+5.1f deg)  left %+5.1f deg %.3f m  right %+5.1f deg %.3f m\n",
                name.c_str(), rect.forward_per_action, rect.turn_per_action, left.turn_per_action,
                left.path_per_action, right.turn_per_action, right.path_per_action);
    EXPECT_TRUE(rect.ok && left.ok && right.ok);
    // rectilinear: forward along its heading, little turning.
    EXPECT_GT(rect.forward_per_action, 0.1);
    EXPECT_LT(std::abs(rect.turn_per_action), 4.0);
    // left_serpentine turns counter-clockwise, right_serpentine clockwise, both while moving.
    EXPECT_GT(left.turn_per_action, 10.0);
    EXPECT_LT(right.turn_per_action, -10.0);
    EXPECT_GT(left.path_per_action, 0.1);
    EXPECT_GT(right.path_per_action, 0.1);
    // A half turn takes at most ~10 actions, and not a single one.
    EXPECT_LT(left.turn_per_action, 90.0);
    EXPECT_GT(right.turn_per_action, -90.0);
  }
}

TEST_F(SnakeWorldTest, WithoutFrictionTheSnakeDoesNotAdvance)
{
  // Joint torques are internal forces: without ground friction nothing pushes the body horizontally,
  // so its centre of mass stays where it is whatever the gait.
  for (const auto& name : terrains_.names())
  {
    SCOPED_TRACE("terrain " + name);
    TerrainConfig terrain = terrains_.get(name);
    terrain.friction = 0.0;
    terrain.linear_damping = 0.0;  // no medium either
    terrain.angular_damping = 0.0;
    for (int g = 0; g < kGaitCount; ++g)
    {
      SnakeSimulator sim(snake_, gaits_, terrain);
      sim.reset(0, 0, 0);
      const Com start = centreOfMass(sim.world());
      for (int i = 0; i < 4; ++i)
        ASSERT_TRUE(sim.executeAction(static_cast<Gait>(g)));
      const Com end = centreOfMass(sim.world());
      // Rounding only: the momentum correction removes what Bullet's first-order integration adds.
      const double moved = std::hypot(end.x - start.x, end.y - start.y);
      std::printf("%-9s %-16s without friction: centre of mass moved %.4f m in 4 actions\n", name.c_str(),
                  gaitName(static_cast<Gait>(g)), moved);
      EXPECT_LT(moved, 0.001) << gaitName(static_cast<Gait>(g));
    }
  }
  // ... while with friction the same gaits move it by decimetres.
  SnakeSimulator sim(snake_, gaits_, terrains_.get("default"));
  sim.reset(0, 0, 0);
  const Com start = centreOfMass(sim.world());
  for (int i = 0; i < 4; ++i)
    sim.executeAction(Gait::RECTILINEAR);
  const Com end = centreOfMass(sim.world());
  EXPECT_GT(std::hypot(end.x - start.x, end.y - start.y), 0.3);
}

/// Drift of a gait on a frictionless copy of `default` (every friction value 0), between the ends of actions
/// 10 and 40, so that the body's change of shape over the first actions does not count.
struct FrictionlessDrift
{
  double com_speed = 0.0;   ///< centre-of-mass displacement / 30 s [m/s]
  double head_speed = 0.0;  ///< head displacement / 30 s [m/s]
  double turn_rate = 0.0;   ///< head heading change / 30 s [deg/s]
};

FrictionlessDrift frictionlessDrift(const SnakeConfig& snake, const GaitConfig& gaits, const TerrainConfig& base,
                                    Gait gait)
{
  TerrainConfig terrain = base;
  terrain.friction = 0.0;
  terrain.rolling_friction = 0.0;
  terrain.spinning_friction = 0.0;
  SnakeSimulator sim(snake, gaits, terrain);
  sim.reset(0, 0, 0);
  Com com10;
  double head_x10 = 0.0, head_y10 = 0.0, yaw = 0.0, turned = 0.0;
  for (int i = 1; i <= 40; ++i)
  {
    EXPECT_TRUE(sim.executeAction(gait));
    if (i > 10)
      turned += wrap(sim.world().headYaw() - yaw);
    yaw = sim.world().headYaw();
    if (i == 10)
    {
      com10 = centreOfMass(sim.world());
      head_x10 = sim.world().headX();
      head_y10 = sim.world().headY();
    }
  }
  const double seconds = 30.0 * gaits.action_duration;
  const Com com40 = centreOfMass(sim.world());
  FrictionlessDrift d;
  d.com_speed = std::hypot(com40.x - com10.x, com40.y - com10.y) / seconds;
  d.head_speed = std::hypot(sim.world().headX() - head_x10, sim.world().headY() - head_y10) / seconds;
  d.turn_rate = turned * 180.0 / kPi / seconds;
  return d;
}

TEST_F(SnakeWorldTest, WithoutFrictionMomentumDoesNotComeFromNowhere)
{
  // No friction: no horizontal external force and no torque about the vertical, so the centre of mass must
  // stay put (linear momentum 0) under every gait. Rectilinear does not bend sideways, so its head stays put
  // as well. A serpentine's curved body does turn in place with zero angular momentum (like a falling cat),
  // at a rate that must not depend on the physics step: the same at 120 and 480 Hz.
  const TerrainConfig& base = terrains_.get("default");
  const double limit = 0.003;  // [m/s]
  for (int g = 0; g < kGaitCount; ++g)
  {
    const Gait gait = static_cast<Gait>(g);
    const FrictionlessDrift d = frictionlessDrift(snake_, gaits_, base, gait);
    std::printf("%-16s frictionless, actions 10 -> 40: COM %.4f cm/s, head %.4f cm/s, turning %+.2f deg/s\n",
                gaitName(gait), 100 * d.com_speed, 100 * d.head_speed, d.turn_rate);
    EXPECT_LT(d.com_speed, limit) << gaitName(gait);
    if (gait == Gait::RECTILINEAR)
    {
      EXPECT_LT(d.head_speed, limit);
      EXPECT_LT(std::abs(d.turn_rate), 0.2);
    }
    else
    {
      SnakeConfig fine = snake_;
      fine.physics.time_step /= 4;
      fine.body.motor_position_gain /= 4;  // the same servo time constant
      const FrictionlessDrift converged = frictionlessDrift(fine, gaits_, base, gait);
      std::printf("%-16s the same at 4x the physics rate: turning %+.2f deg/s\n", gaitName(gait), converged.turn_rate);
      EXPECT_GT(std::abs(d.turn_rate), 1.0);  // it does turn ...
      EXPECT_NEAR(d.turn_rate, converged.turn_rate, 0.1 * std::abs(converged.turn_rate));  // ... and converged
      EXPECT_GT(d.turn_rate * (gait == Gait::LEFT_SERPENTINE ? 1 : -1), 0.0);
    }
  }
  // Without the momentum correction, Bullet's first-order integration makes the same rectilinear snake creep
  // (the check above can fail).
  SnakeConfig uncorrected = snake_;
  uncorrected.physics.momentum_correction = false;
  const FrictionlessDrift creeping = frictionlessDrift(uncorrected, gaits_, base, Gait::RECTILINEAR);
  std::printf("rectilinear      without the correction: COM %.4f cm/s, head %.4f cm/s\n", 100 * creeping.com_speed,
              100 * creeping.head_speed);
  EXPECT_GT(creeping.head_speed, limit);
}

TEST_F(SnakeWorldTest, TerrainsDiffer)
{
  // Every pair of shipped terrains gives a measurably different speed or turning rate for some gait.
  const auto names = terrains_.names();
  std::vector<std::vector<GaitEffect>> effects;
  for (const auto& name : names)
  {
    std::vector<GaitEffect> e;
    for (int g = 0; g < kGaitCount; ++g)
      e.push_back(measure(terrains_.get(name), static_cast<Gait>(g), 4));
    effects.push_back(e);
  }
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    for (std::size_t j = i + 1; j < names.size(); ++j)
    {
      double speed_ratio = 1.0, turn_difference = 0.0;
      for (int g = 0; g < kGaitCount; ++g)
      {
        const double a = effects[i][g].path_per_action, b = effects[j][g].path_per_action;
        speed_ratio = std::max(speed_ratio, std::max(a, b) / std::max(1e-6, std::min(a, b)));
        turn_difference =
            std::max(turn_difference, std::abs(effects[i][g].turn_per_action - effects[j][g].turn_per_action));
      }
      EXPECT_TRUE(speed_ratio > 1.1 || turn_difference > 3.0)
          << names[i] << " vs " << names[j] << ": speeds within " << speed_ratio << "x, turning within "
          << turn_difference << " deg/action";
    }
  }
  // And in the expected order: mud is the slowest terrain for rectilinear and for turning.
  const GaitEffect mud = measure(terrains_.get("mud"), Gait::RECTILINEAR, 4);
  const GaitEffect concrete = measure(terrains_.get("concrete"), Gait::RECTILINEAR, 4);
  EXPECT_LT(mud.forward_per_action, 0.8 * concrete.forward_per_action);
}

TEST_F(SnakeWorldTest, SameInputsGiveBitIdenticalPoses)
{
  const TerrainConfig& mud = terrains_.get("mud");  // soft contact and drag: the most code paths
  SnakeSimulator a(snake_, gaits_, mud);
  SnakeSimulator b(snake_, gaits_, mud);
  a.reset(0.5, -0.5, 0.3);
  b.reset(0.5, -0.5, 0.3);
  const auto pa = runRandomGaits(a, 11, 12);
  const auto pb = runRandomGaits(b, 11, 12);
  EXPECT_TRUE(bitIdentical(pa, pb));

  // A reset world forgets its past: the same episode again gives the same poses, bit for bit, also
  // after a different episode in between.
  runRandomGaits(a, 99, 5);
  a.reset(0.5, -0.5, 0.3);
  EXPECT_TRUE(bitIdentical(runRandomGaits(a, 11, 12), pa));

  // ... and different inputs do give different poses (the comparison can fail).
  b.reset(0.5, -0.5, 0.3);
  EXPECT_FALSE(bitIdentical(runRandomGaits(b, 12, 12), pa));
}

TEST_F(SnakeWorldTest, TenMinutesOfRandomGaitsNeverBlowUpOrRollOver)
{
  // 600 actions of 1 s (10 simulated minutes) over all terrains, a new random start every 40 actions;
  // no blow-up, and the snake never ends an action lying on its side (the gaits assume it upright).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-2.5, 2.5), uy(-1.5, 1.5), uyaw(-kPi, kPi);
  std::uniform_int_distribution<int> pick(0, kGaitCount - 1);
  const auto names = terrains_.names();
  const int actions = static_cast<int>(std::lround(600.0 / gaits_.action_duration));
  const int per_terrain = actions / static_cast<int>(names.size());
  long long steps = 0;
  double worst_roll = 0.0, worst_height = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& name : names)
  {
    SnakeSimulator sim(snake_, gaits_, terrains_.get(name));
    for (int i = 0; i < per_terrain; ++i)
    {
      if (i % 40 == 0)
        sim.reset(ux(rng), uy(rng), uyaw(rng));
      ASSERT_TRUE(sim.executeAction(static_cast<Gait>(pick(rng)))) << name << " action " << i;
      steps += sim.stepsPerAction();
      for (const auto& p : sim.world().linkPoses())
      {
        worst_roll = std::max(worst_roll, std::abs(roll(p)));
        worst_height = std::max(worst_height, p.z);
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%lld physics steps in %.2f s: %.0f steps/s, %.0fx real time; worst link roll %.0f deg, "
              "highest link %.2f m\n",
              steps, seconds, steps / seconds, steps * snake_.physics.time_step / seconds, worst_roll * 180 / kPi,
              worst_height);
  EXPECT_LT(worst_roll, 45.0 * kPi / 180.0);
  EXPECT_LT(worst_height, 0.4);
}

TEST_F(SnakeWorldTest, BlowUpIsDetectedAndSticksUntilReset)
{
  // NaN never gets in through the targets ...
  SnakeWorld world(snake_, terrains_.get("default"));
  std::vector<double> target(10, 0.0);
  target[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(world.setJointTargets(target), std::invalid_argument);

  // ... but an absurd world (NaN gravity) poisons the state on the first step, and that is caught.
  SnakeConfig nan_gravity = snake_;
  nan_gravity.physics.gravity = std::numeric_limits<double>::quiet_NaN();
  SnakeWorld poisoned(nan_gravity, terrains_.get("default"));
  EXPECT_FALSE(poisoned.blownUp());
  poisoned.step();
  EXPECT_TRUE(poisoned.blownUp());
  const double t = poisoned.time();
  poisoned.step();
  EXPECT_EQ(poisoned.time(), t) << "a blown-up world is not integrated further";
  poisoned.reset(0, 0, 0);
  EXPECT_FALSE(poisoned.blownUp()) << "reset() starts afresh";

  // A medium that pushes instead of dragging (negative damping: the parser would refuse it) feeds energy
  // into every motion until the links fly off; the speed limit catches it, executeAction stops, says so.
  TerrainConfig pushing = terrains_.get("default");
  pushing.linear_damping = -20.0;
  pushing.angular_damping = -20.0;
  SnakeSimulator wild(snake_, gaits_, pushing);
  bool ok = true;
  int actions = 0;
  for (; actions < 10 && ok; ++actions)
    ok = wild.executeAction(Gait::LEFT_SERPENTINE);
  EXPECT_FALSE(ok);
  EXPECT_TRUE(wild.world().blownUp());
  std::printf("negative damping blew up in action %d\n", actions);

  // An absurd speed limit: ordinary crawling already counts as blown up; the action stops early.
  SnakeConfig strict = snake_;
  strict.physics.max_link_speed = 0.05;
  SnakeSimulator sim(strict, gaits_, terrains_.get("default"));
  EXPECT_FALSE(sim.executeAction(Gait::LEFT_SERPENTINE));
  EXPECT_TRUE(sim.world().blownUp());
  EXPECT_LT(sim.world().time(), gaits_.action_duration) << "the action stops at the blow-up";

  // The shipped speed limit is not hit by the same action.
  SnakeSimulator normal(snake_, gaits_, terrains_.get("default"));
  EXPECT_TRUE(normal.executeAction(Gait::LEFT_SERPENTINE));
  EXPECT_FALSE(normal.world().blownUp());
}

TEST_F(SnakeWorldTest, GaitSwitchesDoNotJerkTheJoints)
{
  // The servos follow a continuous command, so across gait switches no joint moves faster than the
  // waves themselves need (2 pi f A ~ 6 rad/s) plus the blend: measured per physics step.
  SnakeSimulator sim(snake_, gaits_, terrains_.get("concrete"));
  std::vector<double> previous = sim.world().jointAngles();
  double worst = 0.0;
  auto observer = [&](const SnakeWorld& w) {
    const auto q = w.jointAngles();
    for (std::size_t k = 0; k < q.size(); ++k)
      worst = std::max(worst, std::abs(q[k] - previous[k]));
    previous = q;
  };
  for (Gait g : { Gait::LEFT_SERPENTINE, Gait::RIGHT_SERPENTINE, Gait::RECTILINEAR, Gait::LEFT_SERPENTINE,
                  Gait::RECTILINEAR, Gait::RIGHT_SERPENTINE, Gait::LEFT_SERPENTINE })
    ASSERT_TRUE(sim.executeAction(g, observer));
  EXPECT_LT(worst / snake_.physics.time_step, 12.0) << "fastest joint [rad/s]";
}

TEST_F(SnakeWorldTest, ActionTimingAndConfigChecks)
{
  SnakeSimulator sim(snake_, gaits_, terrains_.get("default"));
  EXPECT_EQ(sim.stepsPerAction(), static_cast<int>(std::lround(gaits_.action_duration / snake_.physics.time_step)));
  int calls = 0;
  sim.executeAction(Gait::RECTILINEAR, [&](const SnakeWorld&) { ++calls; });
  EXPECT_EQ(calls, sim.stepsPerAction());
  EXPECT_NEAR(sim.world().time(), gaits_.action_duration, 1e-9);

  SnakeConfig bad = snake_;
  bad.body.link_count = 1;
  EXPECT_THROW(SnakeWorld(bad, terrains_.get("default")), ConfigError);
  GaitConfig too_short = gaits_;
  too_short.action_duration = 1e-4;
  EXPECT_THROW(SnakeSimulator(snake_, too_short, terrains_.get("default")), ConfigError);
}

}  // namespace snake_ddqn

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
