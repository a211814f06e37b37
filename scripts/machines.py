#!/usr/bin/env python3
"""Reads and validates a machines file (the hosts scripts/run.sh --machines spreads its jobs over), then writes
what the run needs into OUT_DIR: machines.tsv (one line per machine, for the shell) and <name>.launch (the
roslaunch <machine> entry of each machine).

usage: machines.py MACHINES_FILE OUT_DIR

Exit status 2 (bad input) with one message naming the key, its value and what was expected. The format is
described in config/machines.example.yaml.
"""
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import yaml

# keepalive_interval x keepalive_count: how long a machine may not answer before its job is stopped and re-run
# elsewhere (50 s; with the checks in progress and stopping roslaunch, a vanished host is detected within
# keepalive_interval x (keepalive_count + 2) + 10 s: 80 s).
TOP_KEYS = {"master_address": "", "attempts": 2, "keepalive_interval": 10, "keepalive_count": 5, "machines": None}
MACHINE_KEYS = ("name", "address", "user", "ssh_port", "env_loader", "jobs", "work_dir")
MACHINE_DEFAULTS = {"ssh_port": 22}


class MachinesError(Exception):
    pass


@dataclass
class Machine:
    """One host the jobs may run on."""
    name: str        # roslaunch machine name; also names the job's slot files
    address: str     # SSH address (host name or IP)
    user: str        # SSH login
    ssh_port: int
    env_loader: str  # script on the host: sources its catkin workspace, then execs "$@"
    jobs: int        # jobs at once on this host
    work_dir: str    # the host's directory for the jobs' outputs before they are copied back


def _integer(where, value, low, high=None):
    # YAML 'true' is a bool, which Python counts as an int: refuse it.
    if isinstance(value, bool) or not isinstance(value, int) or value < low or (high is not None and value > high):
        expected = f"an integer in [{low}, {high}]" if high is not None else f"an integer >= {low}"
        raise MachinesError(f"{where}: {value!r}: expected {expected}")
    return value


def _string(where, value, pattern, expected):
    if not isinstance(value, str) or not re.fullmatch(pattern, value):
        raise MachinesError(f"{where}: {value!r}: expected {expected}")
    return value


def _keys(where, mapping, allowed, required):
    if not isinstance(mapping, dict):
        raise MachinesError(f"{where}: {mapping!r}: expected a mapping with keys {', '.join(allowed)}")
    for key in mapping:
        if key not in allowed:
            raise MachinesError(f"{where}{'.' if where else ''}{key}: unknown key (expected one of {', '.join(allowed)})")
    for key in required:
        if key not in mapping:
            raise MachinesError(f"{where}{'.' if where else ''}{key}: missing (required)")


@dataclass
class Liveness:
    """How a machine's silence is detected (scripts/machine_job.sh, SSH's ServerAliveInterval/CountMax)."""
    interval: int  # seconds between keep-alives and checks; also SSH's ConnectTimeout
    count: int     # keep-alives missed in a row, checks failing for interval x count seconds: the machine is lost


def parse(document):
    """(master_address, attempts, Liveness, [Machine]) from the loaded YAML document."""
    _keys("", document, TOP_KEYS, ["machines"])
    master = document.get("master_address", TOP_KEYS["master_address"])
    if master != "":
        _string("master_address", master, r"[A-Za-z0-9.:_-]+", "this machine's address as the others reach it")
    attempts = _integer("attempts", document.get("attempts", TOP_KEYS["attempts"]), 1, 10)
    liveness = Liveness(
        interval=_integer("keepalive_interval", document.get("keepalive_interval", TOP_KEYS["keepalive_interval"]), 1, 60),
        count=_integer("keepalive_count", document.get("keepalive_count", TOP_KEYS["keepalive_count"]), 1, 10))
    entries = document["machines"]
    if not isinstance(entries, list) or not entries:
        raise MachinesError(f"machines: {entries!r}: expected a non-empty list of machines")
    machines = []
    for i, entry in enumerate(entries):
        where = f"machines[{i}]"
        _keys(where, entry, MACHINE_KEYS, [k for k in MACHINE_KEYS if k not in MACHINE_DEFAULTS])
        values = dict(MACHINE_DEFAULTS, **entry)
        machine = Machine(
            name=_string(f"{where}.name", values["name"], r"[A-Za-z][A-Za-z0-9_]*", "a name of letters, digits, _"),
            address=_string(f"{where}.address", values["address"], r"[A-Za-z0-9.:_-]+", "a host name or IP address"),
            user=_string(f"{where}.user", values["user"], r"[A-Za-z_][A-Za-z0-9_.-]*", "a login name"),
            ssh_port=_integer(f"{where}.ssh_port", values["ssh_port"], 1, 65535),
            env_loader=_string(f"{where}.env_loader", values["env_loader"], r"/[^\s'\"]+",
                               "an absolute path without spaces or quotes (a script on that host)"),
            jobs=_integer(f"{where}.jobs", values["jobs"], 1),
            work_dir=_string(f"{where}.work_dir", values["work_dir"], r"/[^\s'\"]*[^\s'\"/]",
                             "an absolute directory other than / without spaces or quotes"))
        if machine.name in (m.name for m in machines):
            raise MachinesError(f"{where}.name: {machine.name!r}: expected a name no other machine has")
        machines.append(machine)
    return master, attempts, liveness, machines


def launch_entry(machine):
    """The roslaunch file that declares `machine` (included beside the job's launch file)."""
    return ("<?xml version=\"1.0\"?>\n<!-- Generated by scripts/machines.py from the machines file. -->\n<launch>\n"
            f"  <machine name={quoteattr(machine.name)} address={quoteattr(machine.address)} "
            f"user={quoteattr(machine.user)} ssh-port={quoteattr(str(machine.ssh_port))} "
            f"env-loader={quoteattr(machine.env_loader)}/>\n</launch>\n")


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    path, out_dir = Path(argv[1]), Path(argv[2])
    try:
        with path.open() as handle:
            document = yaml.safe_load(handle)
        master, attempts, liveness, machines = parse(document)
    except OSError as error:
        print(f"machines.py: {path}: {error.strerror}", file=sys.stderr)
        return 2
    except yaml.YAMLError as error:
        print(f"machines.py: {path}: not YAML: {error}", file=sys.stderr)
        return 2
    except MachinesError as error:
        print(f"machines.py: {path}: {error}", file=sys.stderr)
        return 2
    out_dir.mkdir(parents=True, exist_ok=True)
    lines = [f"master_address\t{master}", f"attempts\t{attempts}", f"keepalive_interval\t{liveness.interval}",
             f"keepalive_count\t{liveness.count}"]
    for m in machines:
        lines.append("\t".join(["machine", m.name, m.address, m.user, str(m.ssh_port), m.env_loader, str(m.jobs),
                                m.work_dir]))
        (out_dir / f"{m.name}.launch").write_text(launch_entry(m))
    (out_dir / "machines.tsv").write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
