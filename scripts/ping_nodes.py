#!/usr/bin/env python3
"""Asks every node registered with a ROS master for its pid (XML-RPC getPid, as rosnode ping does), all at once,
each waiting at most TIMEOUT seconds: scripts/machine_job.sh's check that a job's nodes on a machine still answer
(a node whose host vanished or whose processes are stopped never does).

usage: ping_nodes.py MASTER_URI TIMEOUT

Exit status 0 when every node answered or is gone (unregistered, or its port closed: it ended, which roslaunch
reports); 1 when a node did not answer, one line per such node (name, URI, error); 2 when the master did not
answer (the job is ending: nothing to say about its nodes).
"""
import socket
import sys
import xmlrpc.client
from concurrent.futures import ThreadPoolExecutor

CALLER_ID = "/snake_ddqn_ping_nodes"


def silence(node, uri):
    """None when `node` at `uri` answered or has ended, else why it did not answer."""
    try:
        xmlrpc.client.ServerProxy(uri).getPid(CALLER_ID)
        return None
    except ConnectionRefusedError:
        return None  # its host is up and its port closed: the node ended
    except (OSError, xmlrpc.client.Error) as error:  # socket.timeout is an OSError
        return f"{node} ({uri}): {error or type(error).__name__}"


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    master_uri, timeout = argv[1], float(argv[2])
    socket.setdefaulttimeout(timeout)  # every connection below, the master's too
    try:
        master = xmlrpc.client.ServerProxy(master_uri)
        code, _, state = master.getSystemState(CALLER_ID)
        if code != 1:
            return 2
        nodes = sorted({name for kind in state for _, names in kind for name in names})
        uris = {}
        for node in nodes:
            code, _, uri = master.lookupNode(CALLER_ID, node)
            if code == 1:
                uris[node] = uri
    except (OSError, xmlrpc.client.Error) as error:
        print(f"master {master_uri}: {error}", file=sys.stderr)
        return 2
    if not uris:
        return 0
    with ThreadPoolExecutor(max_workers=len(uris)) as pool:
        silent = [s for s in pool.map(lambda item: silence(*item), uris.items()) if s is not None]
    for line in silent:
        print(line)
    return 1 if silent else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
