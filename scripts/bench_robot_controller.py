#!/usr/bin/python3
"""Benchmark: the CPU that snake_controller's loop takes while it drives the stand-in in real time
(robot_sim.launch mode:=real_time, a command every physics step of 1/120 s), over evaluation episodes run
by scripts/robot_eval.py --attach. Prints RESULT lines for scripts/bench.sh:

  RESULT robot_controller_cpu_percent X %        the controller process's CPU time over the wall time
  RESULT robot_controller_cpu_percent_at_100hz X %   the same scaled to 100 commands per second
  RESULT robot_stand_in_cpu_percent X %          snake_robot_sim (the Bullet snake) for comparison
  RESULT robot_command_rate_hz X Hz              commands per second of wall time (simulated steps / wall)

usage: bench_robot_controller.py [--episodes N] [--port N]
"""
import argparse
import csv
import os
import signal
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PHYSICS_RATE = 120.0  # [Hz], the default model's physics step: one command per step


def cpu_seconds(pid):
    with open('/proc/%d/stat' % pid) as f:
        fields = f.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')  # utime + stime


def pid_of(name, parent):
    """The pid of the node executable `name` that roslaunch (`parent`) started."""
    out = subprocess.run(['pgrep', '-P', str(parent), '-f', '/%s( |$)' % name], stdout=subprocess.PIPE,
                         text=True).stdout.split()
    if len(out) != 1:
        raise RuntimeError('expected one %s process, found %d' % (name, len(out)))
    return int(out[0])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--episodes', type=int, default=3)
    parser.add_argument('--port', type=int, default=11571)
    args = parser.parse_args()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % args.port)
    with tempfile.TemporaryDirectory() as out:
        env['ROS_HOME'] = os.path.join(out, 'ros_home')
        launch = subprocess.Popen(['roslaunch', '-p', str(args.port), 'snake_ddqn', 'robot_sim.launch', 'output:=log',
                                   'mode:=real_time'], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                  start_new_session=True)
        try:
            deadline = time.monotonic() + 60.0
            while True:
                try:
                    controller, stand_in = pid_of('snake_controller', launch.pid), pid_of('snake_robot_sim', launch.pid)
                    break
                except RuntimeError:
                    if time.monotonic() > deadline:
                        raise
                    time.sleep(0.2)
            eval_command = [os.path.join(REPO, 'scripts', 'robot_eval.py'), '--attach', '--mode', 'real_time',
                            '--episodes', str(args.episodes), '--out', os.path.join(out, 'eval')]
            # The nodes up and a first goal through (the policy loaded), then the measured episodes.
            subprocess.run(eval_command[:-4] + ['--episodes', '1', '--out', os.path.join(out, 'warm_up')], env=env,
                           check=True, stdout=subprocess.DEVNULL)
            start_wall = time.monotonic()
            start_cpu = cpu_seconds(controller), cpu_seconds(stand_in)
            subprocess.run(eval_command, env=env, check=True, stdout=subprocess.DEVNULL)
            wall = time.monotonic() - start_wall
            controller_cpu = cpu_seconds(controller) - start_cpu[0]
            stand_in_cpu = cpu_seconds(stand_in) - start_cpu[1]
            with open(os.path.join(out, 'eval', 'checkpoint', 'mud_summary.csv')) as f:
                sim_time = float(next(csv.DictReader(f))['total_sim_time'])
        finally:
            os.killpg(launch.pid, signal.SIGINT)
            launch.wait(timeout=30)
    percent = 100.0 * controller_cpu / wall
    print('RESULT robot_controller_cpu_percent %.3f %%' % percent)
    print('RESULT robot_controller_cpu_percent_at_100hz %.3f %%' % (percent * 100.0 / PHYSICS_RATE))
    print('RESULT robot_stand_in_cpu_percent %.3f %%' % (100.0 * stand_in_cpu / wall))
    print('RESULT robot_command_rate_hz %.1f Hz' % (PHYSICS_RATE * sim_time / wall))
    return 0


if __name__ == '__main__':
    sys.exit(main())
