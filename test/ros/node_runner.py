"""Helpers of the snake_ddqn rostest checkers: run a node of the package as a child process (after the checker
has subscribed, so that no message is lost) and collect messages."""
import os
import signal
import subprocess
import threading
import time

import roslib.packages
import rospy


def node_executable(node_type):
    paths = roslib.packages.find_node('snake_ddqn', node_type)
    if not paths:
        raise RuntimeError('cannot find snake_ddqn/%s (is the workspace sourced?)' % node_type)
    return paths[0]


class Collector(object):
    """Every message of one topic, with its arrival time."""

    def __init__(self, topic, msg_type):
        self.topic = topic
        self.messages = []
        self._lock = threading.Lock()
        self._sub = rospy.Subscriber(topic, msg_type, self._callback, queue_size=10000)

    def _callback(self, msg):
        with self._lock:
            self.messages.append(msg)

    def snapshot(self):
        with self._lock:
            return list(self.messages)

    def wait_for(self, count, timeout):
        deadline = time.time() + timeout
        while time.time() < deadline and len(self.snapshot()) < count:
            time.sleep(0.05)
        return len(self.snapshot()) >= count

    def close(self):
        self._sub.unregister()


class ChildProcess(object):
    """A program run with `args` (environment: this one updated with `env`), its output collected."""

    def __init__(self, args, env=None):
        environment = dict(os.environ)
        environment.update(env or {})
        self.process = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                        universal_newlines=True, env=environment)
        self.output = ''
        self._reader = threading.Thread(target=self._read)
        self._reader.daemon = True
        self._reader.start()

    def _read(self):
        for line in self.process.stdout:
            self.output += line

    def wait(self, timeout):
        """The exit code, or None after `timeout` [s] (the process is then killed)."""
        try:
            code = self.process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
            code = None
        self._reader.join(5.0)
        return code

    def interrupt(self):
        self.process.send_signal(signal.SIGINT)

    def terminate(self):
        self.process.send_signal(signal.SIGTERM)


class NodeProcess(ChildProcess):
    """A snake_ddqn node started with `__name:=name` (its private parameters must be set already)."""

    def __init__(self, node_type, name, extra_args=()):
        self.name = name
        ChildProcess.__init__(self, [node_executable(node_type), '__name:=' + name] + list(extra_args))


def set_private_params(name, params):
    for key, value in params.items():
        rospy.set_param('/%s/%s' % (name, key), value)
