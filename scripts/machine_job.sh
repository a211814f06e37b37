#!/usr/bin/env bash
# One job of scripts/run.sh --machines: runs a launch file's nodes on a machine of the machines file through
# roslaunch <machine> (the master and roslaunch stay here), copies the job's outputs back into the run
# directory, in the layout a local run has, and checks them. A job that fails (a node died, the host is
# unreachable, outputs missing) is reported with machine, job and reason, and re-run, on another machine if
# there is one, at most `attempts` times (the machines file). Exit 0 when the job succeeded, 1 when every
# attempt failed.
#
# usage: machine_job.sh JOB REL_DIR INPUT CHECK PORT LAUNCH_FILE [ARG:=VALUE ...]
#   JOB       name in messages and logs (logs/JOB.log; earlier attempts logs/JOB.attempt<K>.log)
#   REL_DIR   the job's output directory relative to the run directory (seed_1/train)
#   INPUT     a file the job reads, relative to the run directory, copied to the machine first; - for none
#   CHECK     shell test of the copied-back outputs (the paths in it are local)
#   PORT      port of the job's own master
#   ARG:=VALUE  launch arguments; @RUN@ in them is the run directory on the machine (work_dir/<run>)
# Environment (set by run.sh): OUT (the run directory), RUN_NAME, MACHINES_DIR (machines.tsv, <name>.launch,
# <name>.ros_hostname, the slot locks), MASTER_ADDRESS; console messages go to file descriptor 3.
# SNAKE_DDQN_FAULT_KILL=JOB:NODE (tests only): on the job's first attempt, kill -9 NODE on its machine over
# SSH as soon as it has registered with the master.
set -uo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=scripts/machines_ssh.sh
source "$REPO/scripts/machines_ssh.sh"

JOB="$1" REL_DIR="$2" INPUT="$3" CHECK="$4" PORT="$5" LAUNCH_FILE="$6"
shift 6
read_machines "$MACHINES_DIR/machines.tsv"

report() {  # report <message>: on the console and in the run's log of job failures
  echo "[run] $*" >&3
  echo "$(date -u +%FT%TZ) $*" >> "$OUT/logs/jobs.log"
}

slot_fd=""
machine=-1
acquire_slot() {  # acquire_slot <machines to avoid...>: waits for a free slot, sets machine and slot_fd
  local avoid=" $* " candidates=() i s fd
  for i in "${!M_NAME[@]}"; do [[ "$avoid" == *" $i "* ]] || candidates+=("$i"); done
  ((${#candidates[@]})) || candidates=("${!M_NAME[@]}")  # every machine failed once: any will do
  mkdir -p "$MACHINES_DIR/slots"
  while true; do
    for i in "${candidates[@]}"; do
      for ((s = 0; s < M_JOBS[i]; s++)); do
        exec {fd}> "$MACHINES_DIR/slots/${M_NAME[i]}.$s"
        if flock -n "$fd"; then
          slot_fd=$fd
          machine=$i
          return
        fi
        exec {fd}>&-
      done
    done
    sleep 1
  done
}

kill_node_once() {  # kill_node_once <node> <log>: the fault injection of the tests
  local node="$1" log="$2" pid="" t
  while true; do
    pid="$(ROS_MASTER_URI="http://$MASTER_ADDRESS:$PORT" rosnode info "$node" 2> /dev/null | sed -n 's/^Pid: //p')"
    if [[ -n "$pid" ]]; then
      echo "[fault injection] kill -9 $node (pid $pid) on ${M_NAME[machine]}" >> "$log"
      machine_ssh "$machine" kill -9 "$pid"
      return
    fi
    sleep 0.2
  done
}

failure_reason() {  # failure_reason <log> <launch exit status>: why the attempt failed, from roslaunch's log
  local log="$1" rc="$2" line
  line="$(grep -m1 -E "failed to launch on|Unable to establish ssh|network connection refused|network error connecting|Authentication to remote computer|not in your SSH known_hosts" "$log")" &&
    { echo "host unreachable or refused: ${line#*: }"; return; }
  # "REQUIRED process [train_node-2] has died!" and "process has died [pid 7, exit code -9, cmd ...]", or one line
  line="$(sed 's/\x1b\[[0-9;]*m//g' "$log" | grep -m1 -B1 -E "process has died \[pid [0-9]+, exit code -?[1-9]" |
    tr '\n' ' ' | sed 's/, cmd .*/]/')" && { echo "node died: $line"; return; }
  local part
  while read -r part; do  # the first test of CHECK that fails
    bash -c "$part" > /dev/null 2>&1 || { echo "outputs missing or incomplete after the launch: '$part' failed (roslaunch exit status $rc)"; return; }
  done <<<"${CHECK// && /$'\n'}"
  echo "outputs missing or incomplete after the launch (roslaunch exit status $rc)"
}

failed_on=()
for ((attempt = 1; attempt <= ATTEMPTS; attempt++)); do
  acquire_slot "${failed_on[@]}"
  name="${M_NAME[machine]}"
  remote_run="${M_WORK_DIR[machine]}/$RUN_NAME"
  log="$OUT/logs/$JOB.log"
  [[ ! -e "$log" ]] || mv "$log" "$OUT/logs/$JOB.attempt$((attempt - 1)).log"
  echo "[run] $JOB: attempt $attempt of $ATTEMPTS on $name" >&3
  reason=""
  input_dir="$(dirname "$INPUT")"
  if ! machine_ssh "$machine" rm -rf "$remote_run/$REL_DIR" "&&" mkdir -p "$remote_run/$REL_DIR" "$remote_run/$input_dir" > "$log" 2>&1; then
    reason="host unreachable: $(tail -1 "$log")"
  elif [[ "$INPUT" != "-" ]] && ! machine_rsync "$machine" "$OUT/$INPUT" "$(machine_target "$machine"):$remote_run/$INPUT" >> "$log" 2>&1; then
    reason="copying $INPUT to the machine failed: $(tail -1 "$log")"
  else
    args=()
    for arg in "$@"; do args+=("${arg//@RUN@/$remote_run}"); done
    fault_pid=""
    if [[ $attempt -eq 1 && "${SNAKE_DDQN_FAULT_KILL:-}" == "$JOB:"* ]]; then
      kill_node_once "${SNAKE_DDQN_FAULT_KILL#*:}" "$log" {slot_fd}>&- &
      fault_pid=$!
    fi
    ROS_MASTER_URI="http://$MASTER_ADDRESS:$PORT" roslaunch -p "$PORT" "$MACHINES_DIR/$name.launch" "$LAUNCH_FILE" \
      machine:="$name" ros_hostname:="$(cat "$MACHINES_DIR/$name.ros_hostname")" "${args[@]}" {slot_fd}>&- >> "$log" 2>&1 &
    launch_pid=$!
    # A required node ends the machine's roslaunch, not this one, which keeps its master up: stop it then.
    while kill -0 "$launch_pid" 2> /dev/null; do
      if grep -q "\] process has died" "$log"; then
        sleep 2  # the machine's last messages, relayed over XML-RPC, may still be on their way
        kill -TERM "$launch_pid"
        break
      fi
      sleep 1
    done
    wait "$launch_pid"
    rc=$?
    [[ -z "$fault_pid" ]] || { kill "$fault_pid" 2> /dev/null; wait "$fault_pid"; }
    rm -rf "${OUT:?}/$REL_DIR"
    mkdir -p "$OUT/$REL_DIR"
    if ! machine_rsync "$machine" "$(machine_target "$machine"):$remote_run/$REL_DIR/" "$OUT/$REL_DIR/" >> "$log" 2>&1; then
      reason="copying the outputs back failed: $(tail -1 "$log")"
    elif ! bash -c "$CHECK" >> "$log" 2>&1; then
      reason="$(failure_reason "$log" "$rc")"
    fi
  fi
  exec {slot_fd}>&-
  if [[ -z "$reason" ]]; then
    machine_ssh "$machine" rm -rf "$remote_run/$REL_DIR" >> "$log" 2>&1  # copied: the machine's disk stays clean
    echo "[run] $JOB: done on $name" >&3
    exit 0
  fi
  rm -rf "${OUT:?}/$REL_DIR"  # never leave a partial job's files where a complete one's belong
  if ((attempt < ATTEMPTS)); then
    report "job $JOB failed on machine $name (attempt $attempt of $ATTEMPTS): $reason; re-running it"
  else
    report "job $JOB failed on machine $name (attempt $attempt of $ATTEMPTS): $reason; giving up (log: $log)"
  fi
  failed_on+=("$machine")
done
exit 1
