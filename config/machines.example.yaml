# The machines scripts/run.sh --machines FILE spreads its jobs over (docs/several_machines.md). Copy this file,
# change it to your lab's hosts, and run:  scripts/run.sh --machines my_machines.yaml
# Every job (one training per seed, one evaluation per seed, the baselines) runs its nodes on one machine
# through roslaunch <machine>; its master and roslaunch stay on this machine. Without --machines every job
# runs here. ROS 1 has no authentication: use this on a trusted lab network only (docs/security.md).

# This machine's address as the machines reach it: the masters (ROS_MASTER_URI) and roslaunch listen on it.
# Optional; default: the source address of the route to the first machine (ip route get). A loopback address
# works only when every machine is this one.
master_address: 192.168.1.10

# Tries per job: a job whose node died, whose host was unreachable or whose outputs are missing is re-run on
# another machine if there is one; after this many failures the run fails (exit status 1). Optional, default 2.
attempts: 2

# A machine that stops answering without closing its connections (network gone, host hung): every ssh sends a
# keep-alive every keepalive_interval seconds (also its connect timeout), and while a job runs the machine must
# answer over SSH and the job's nodes over XML-RPC that often (roslaunch's own SSH connection sends no
# keep-alives). After keepalive_interval x keepalive_count seconds without an answer the job is stopped and re-run
# on another machine, and no job goes to that machine again in this run. Detected within
# keepalive_interval x (keepalive_count + 2) + 10 s: 80 s with these defaults. Optional, defaults 10 and 5.
keepalive_interval: 10          # seconds, 1-60
keepalive_count: 5              # 1-10

machines:
  - name: lab1                  # letters, digits, _; the roslaunch machine name
    address: 192.168.1.21       # SSH address; host name or IP
    user: snake                 # SSH login; key-based, no password (docs/several_machines.md)
    ssh_port: 22                # optional, default 22
    # A script on that host that sources its catkin workspace, exports ROS_HOSTNAME (or ROS_IP) = this
    # host's address as the master reaches it, then runs its arguments ("exec "$@"", as roslaunch requires).
    env_loader: /home/snake/catkin_ws/env_loader.sh
    jobs: 2                     # jobs at once on this host: about its cores (a training uses one)
    work_dir: /home/snake/snake_ddqn_jobs   # the jobs write here; their files are copied back afterwards
  - name: lab2
    address: 192.168.1.22
    user: snake
    env_loader: /home/snake/catkin_ws/env_loader.sh
    jobs: 4
    work_dir: /home/snake/snake_ddqn_jobs
