#!/usr/bin/env python3
"""Benchmark: the snake world of src/tools/bench_bare_bullet.cpp written with pybullet (Bullet's own
Python binding), as a Python user would write it, stepped with the same joint targets (the BenchGait of
src/tools/bench_common.h, same gait sequence).

The same bodies (11 boxes, 10 revolute joints alternating pitch/yaw, the middle link as the base), position
motors (POSITION_CONTROL is Bullet's btMultiBodyJointMotor with the same kp, kd, torque and velocity limit),
ground plane, contact parameters, time step and solver iterations; pybullet's own solver defaults are set
back to Bullet's (contact ERP 0.8, warm starting 0.85, no slop, batch size 128) where the API allows.
Differences that remain are pybullet's: its link collision shapes are compounds around the box, its box
margin is 0.001 m (ours 0.003 m), and a command goes through its client/server layer.

  bench_pybullet.py --config DIR [--terrain NAME] [--actions N] [--reps R] [--gait G]
(--gait 0..2 runs that gait only; default: the pseudo-random sequence of bench::gaitOfAction).

Prints "RESULT key value unit" lines (see scripts/bench.sh). Needs pybullet and PyYAML.
"""
import argparse
import math
import sys
import time

import yaml

try:
    import pybullet as pb
except ImportError:  # bench.sh installs it; say so plainly when run by hand
    sys.stderr.write("bench_pybullet.py: pybullet is not installed (scripts/bench.sh installs it)\n")
    sys.exit(3)

GAITS = ("rectilinear", "left_serpentine", "right_serpentine")
MASK = (1 << 64) - 1


def gait_of_action(i):
    """bench::gaitOfAction: splitmix64 of i, modulo 3."""
    z = (i + 0x9E3779B97F4A7C15) & MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    z ^= z >> 31
    return z % 3


class BenchGait:
    """bench::BenchGait: serpenoid waves, linear blend of the parameters over transition_time on a switch."""

    def __init__(self, gaits, joints, first_pitch):
        self.f = gaits["frequency"]
        self.transition = gaits["transition_time"]
        self.waves = [(tuple(gaits["gaits"][g]["pitch"][k] for k in ("amplitude", "offset", "phase_lag")),
                       tuple(gaits["gaits"][g]["yaw"][k] for k in ("amplitude", "offset", "phase_lag")))
                      for g in GAITS]
        self.joints = joints
        self.is_pitch = [((k % 2) == 0) == first_pitch for k in range(joints)]
        self.from_p = self.from_y = self.to_p = self.to_y = (0.0, 0.0, 0.0)
        self.switch = 0.0
        self.started = False

    def _blended(self, t):
        s = 1.0
        if self.transition > 0.0:
            s = min(1.0, max(0.0, (t - self.switch) / self.transition))
        p = tuple(a + s * (b - a) for a, b in zip(self.from_p, self.to_p))
        y = tuple(a + s * (b - a) for a, b in zip(self.from_y, self.to_y))
        return p, y

    def select(self, g, t):
        p, y = self._blended(t)
        self.from_p, self.from_y = p, y
        self.to_p, self.to_y = self.waves[g]
        if not self.started:
            self.from_p = (p[0], p[1], self.to_p[2])
            self.from_y = (y[0], y[1], self.to_y[2])
            self.started = True
        self.switch = t

    def command(self, t):
        p, y = self._blended(t)
        phase = 2.0 * math.pi * self.f * t
        out = []
        for k in range(self.joints):
            amplitude, offset, lag = p if self.is_pitch[k] else y
            out.append(offset + amplitude * math.sin(phase + (k // 2) * lag))
        return out


def build(client, snake, terrain):
    """The ground and the snake (head at the origin, heading +x, straight, at rest). Returns the body id."""
    phys, body = snake["physics"], snake["body"]
    pb.resetSimulation(physicsClientId=client)
    pb.setGravity(0, 0, -phys["gravity"], physicsClientId=client)
    pb.setPhysicsEngineParameter(fixedTimeStep=phys["time_step"], numSubSteps=0,
                                 numSolverIterations=phys["solver_iterations"],
                                 contactERP=0.8, erp=0.2, frictionERP=0.2, contactSlop=0.0,
                                 warmStartingFactor=0.85, solverResidualThreshold=0.0,
                                 minimumSolverIslandSize=128, enableConeFriction=1,
                                 deterministicOverlappingPairs=1, physicsClientId=client)
    plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=client)
    ground = pb.createMultiBody(0, plane, useMaximalCoordinates=True, physicsClientId=client)
    ground_args = dict(lateralFriction=terrain["friction"], restitution=terrain["restitution"],
                       rollingFriction=terrain["rolling_friction"], spinningFriction=terrain["spinning_friction"])
    if terrain["contact_stiffness"] > 0.0:
        ground_args.update(contactStiffness=terrain["contact_stiffness"], contactDamping=terrain["contact_damping"])
    pb.changeDynamics(ground, -1, physicsClientId=client, **ground_args)

    n = body["link_count"]
    length, mass = body["link_length"], body["link_mass"]
    half_extents = [length / 2, body["link_width"] / 2, body["link_height"] / 2]
    half = length / 2
    base = (n - 1) // 2

    def box(dx):
        return pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half_extents, collisionFramePosition=[dx, 0, 0],
                                       physicsClientId=client)

    base_box, head_box, tail_box = box(0.0), box(half), box(-half)
    # Link frames sit at the joints (URDF convention); a link's centre is half a link further out.
    masses, shapes, positions, inertial, parents, axes, body_of_link = [], [], [], [], [], [], []
    link_of_body = {}

    def add(b, parent_b, joint):
        pitch = ((joint % 2) == 0) == body["first_joint_is_pitch"]
        head_side = b < parent_b
        sign = 1.0 if head_side else -1.0
        dx = half if head_side else -half
        parent_is_base = parent_b == base
        masses.append(mass)
        shapes.append(head_box if head_side else tail_box)
        positions.append([dx if parent_is_base else 2 * dx, 0, 0])
        inertial.append([dx, 0, 0])
        parents.append(0 if parent_is_base else link_of_body[parent_b] + 1)
        axes.append([0, sign, 0] if pitch else [0, 0, sign])
        link_of_body[b] = len(masses) - 1
        body_of_link.append(joint)

    for b in range(base - 1, -1, -1):
        add(b, b + 1, b)
    for b in range(base + 1, n):
        add(b, b - 1, b - 1)
    count = len(masses)
    snake_id = pb.createMultiBody(
        baseMass=mass, baseCollisionShapeIndex=base_box, basePosition=[-base * length, 0, body["link_height"] / 2],
        linkMasses=masses, linkCollisionShapeIndices=shapes, linkVisualShapeIndices=[-1] * count,
        linkPositions=positions, linkOrientations=[[0, 0, 0, 1]] * count, linkInertialFramePositions=inertial,
        linkInertialFrameOrientations=[[0, 0, 0, 1]] * count, linkParentIndices=parents,
        linkJointTypes=[pb.JOINT_REVOLUTE] * count, linkJointAxis=axes, physicsClientId=client)
    dyn = dict(lateralFriction=1.0, restitution=1.0, rollingFriction=0.0, spinningFriction=0.0,
               anisotropicFriction=[terrain["anisotropy_along"], terrain["anisotropy_side"], terrain["anisotropy_along"]],
               linearDamping=terrain["linear_damping"], angularDamping=terrain["angular_damping"])
    for link in range(-1, count):
        pb.changeDynamics(snake_id, link, physicsClientId=client, **dyn)
        pb.changeDynamics(snake_id, link, activationState=pb.ACTIVATION_STATE_DISABLE_SLEEPING, physicsClientId=client)
    # joint_index[j] = the pybullet joint of snake joint j (0 next to the head); head link = the one of body 0.
    joint_index = [0] * count
    for link, joint in enumerate(body_of_link):
        joint_index[joint] = link
    head_link = link_of_body[0]
    # Servo velocity limit: set once per joint (pybullet keeps it in the motor).
    for j in range(count):
        pb.setJointMotorControl2(snake_id, joint_index[j], pb.POSITION_CONTROL, targetPosition=0.0,
                                 force=body["motor_torque_limit"], positionGain=body["motor_position_gain"],
                                 velocityGain=body["motor_velocity_gain"], maxVelocity=body["motor_max_velocity"],
                                 physicsClientId=client)
    return snake_id, joint_index, head_link


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", required=True)
    parser.add_argument("--terrain", default="default")
    parser.add_argument("--actions", type=int, default=20)
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--gait", type=int, default=-1, choices=(-1, 0, 1, 2))
    args = parser.parse_args()
    with open(f"{args.config}/snake.yaml") as f:
        snake = yaml.safe_load(f)
    with open(f"{args.config}/terrains.yaml") as f:
        terrain = yaml.safe_load(f)["terrains"][args.terrain]
    with open(f"{args.config}/gaits.yaml") as f:
        gaits = yaml.safe_load(f)
    body = snake["body"]
    dt = snake["physics"]["time_step"]
    steps_per_action = round(gaits["action_duration"] / dt)
    limit = body["joint_limit"]
    joints = body["link_count"] - 1
    forces = [body["motor_torque_limit"]] * joints
    kps = [body["motor_position_gain"]] * joints
    kds = [body["motor_velocity_gain"]] * joints

    client = pb.connect(pb.DIRECT)
    rates, cpu_rates = [], []
    head = (0.0, 0.0)
    for _ in range(args.reps):
        snake_id, joint_index, head_link = build(client, snake, terrain)
        gait = BenchGait(gaits, joints, body["first_joint_is_pitch"])
        steps = 0
        wall0, cpu0 = time.perf_counter(), time.process_time()
        for a in range(args.actions):
            gait.select(args.gait if args.gait >= 0 else gait_of_action(a), steps * dt)
            for _ in range(steps_per_action):
                t = steps * dt
                q = gait.command(t)
                q_next = gait.command(t + dt)
                pb.setJointMotorControlArray(
                    snake_id, joint_index, pb.POSITION_CONTROL,
                    targetPositions=[max(-limit, min(limit, x)) for x in q],
                    targetVelocities=[(b - x) / dt for x, b in zip(q, q_next)],
                    forces=forces, positionGains=kps, velocityGains=kds, physicsClientId=client)
                pb.stepSimulation(physicsClientId=client)
                steps += 1
        cpu = time.process_time() - cpu0
        rates.append(steps / (time.perf_counter() - wall0))
        cpu_rates.append(steps / cpu)
        state = pb.getLinkState(snake_id, head_link, physicsClientId=client)
        head = (state[0][0], state[0][1])
    pb.disconnect(client)
    rates.sort()
    cpu_rates.sort()
    med = rates[len(rates) // 2] if len(rates) % 2 else 0.5 * (rates[len(rates) // 2 - 1] + rates[len(rates) // 2])
    cmed = (cpu_rates[len(cpu_rates) // 2] if len(cpu_rates) % 2
            else 0.5 * (cpu_rates[len(cpu_rates) // 2 - 1] + cpu_rates[len(cpu_rates) // 2]))
    print(f"RESULT pybullet_steps_per_s {med:.6g} steps/s")
    print(f"RESULT pybullet_cpu_steps_per_s {cmed:.6g} steps/s")
    print(f"RESULT pybullet_rtf {med * dt:.6g} x")
    print(f"RESULT pybullet_head_x {head[0]:.6g} m")
    print(f"RESULT pybullet_head_y {head[1]:.6g} m")


if __name__ == "__main__":
    main()
