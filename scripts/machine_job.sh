#!/usr/bin/env bash
# One job of scripts/run.sh --machines: runs a launch file's nodes on a machine of the machines file through
# roslaunch <machine> (the master and roslaunch stay here), copies the job's outputs back into the run
# directory, in the layout a local run has, and checks them. A job that fails (a node died, the host is
# unreachable, outputs missing) is reported with machine, job and reason, and re-run, on another machine if
# there is one, at most `attempts` times (the machines file). Exit 0 when the job succeeded, 1 when every
# attempt failed.
# A host that vanishes (network gone, the SSH connection never closed) is noticed by a watchdog: roslaunch's own
# SSH connection (paramiko) sends no keep-alives, so every keepalive_interval seconds the machine must answer over
# SSH and the job's nodes over XML-RPC (scripts/ping_nodes.py); after keepalive_interval x keepalive_count seconds
# without a check that both answered, roslaunch is stopped, the attempt fails and, when SSH was what went
# unanswered, the machine is lost: no job goes there again in this run (MACHINES_DIR/lost/<name> says why).
#
# usage: machine_job.sh JOB REL_DIR INPUT CHECK PORT LAUNCH_FILE [ARG:=VALUE ...]
#   JOB       name in messages and logs (logs/JOB.log; earlier attempts logs/JOB.attempt<K>.log)
#   REL_DIR   the job's output directory relative to the run directory (seed_1/train)
#   INPUT     a file the job reads, relative to the run directory, copied to the machine first; - for none
#   CHECK     shell test of the copied-back outputs (the paths in it are local)
#   PORT      port of the job's own master
#   ARG:=VALUE  launch arguments; @RUN@ in them is the run directory on the machine (work_dir/<run>)
# Environment (set by run.sh): OUT (the run directory), RUN_NAME, MACHINES_DIR (machines.tsv, <name>.launch,
# <name>.ros_hostname, the slot locks, lost/), MASTER_ADDRESS; console messages go to file descriptor 3.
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
is_lost() {  # is_lost <machine index>
  [[ -e "$MACHINES_DIR/lost/${M_NAME[$1]}" ]]
}

acquire_slot() {  # acquire_slot <machines to avoid...>: waits for a free slot of a machine that is not lost, sets
  # machine and slot_fd; status 1 when every machine is lost
  local avoid=" $* " candidates i s fd
  mkdir -p "$MACHINES_DIR/slots"
  while true; do
    candidates=()
    for i in "${!M_NAME[@]}"; do is_lost "$i" || [[ "$avoid" == *" $i "* ]] || candidates+=("$i"); done
    if ((${#candidates[@]} == 0)); then  # every machine failed once: any that is not lost will do
      for i in "${!M_NAME[@]}"; do is_lost "$i" || candidates+=("$i"); done
      ((${#candidates[@]})) || return 1
    fi
    for i in "${candidates[@]}"; do
      for ((s = 0; s < M_JOBS[i]; s++)); do
        exec {fd}> "$MACHINES_DIR/slots/${M_NAME[i]}.$s"
        # Lost while this job waited: its last job marks it lost before it frees the slot.
        if flock -n "$fd" && ! is_lost "$i"; then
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

ssh_answers() {  # ssh_answers: status 0 when the machine answers over SSH within about KEEPALIVE_INTERVAL seconds
  # (ssh's ConnectTimeout covers the connection and the banner, timeout(1) the log-in after them); else prints why not
  local out
  out="$(eval "timeout -k 1 $((KEEPALIVE_INTERVAL + 1)) ssh $(ssh_options "$machine")" \
    "${M_USER[machine]@Q}@${M_ADDRESS[machine]@Q} true" < /dev/null 2>&1)" && return 0
  echo "no answer over SSH${out:+: $(tail -1 <<<"$out")}${out:- within $((KEEPALIVE_INTERVAL + 1)) s}"
  return 1
}

heartbeat() {  # heartbeat: status 0 when the machine answers over SSH and the job's nodes answer (each within about
  # KEEPALIVE_INTERVAL seconds); else prints why not, and status 2 when SSH went unanswered
  local out rc=0
  ssh_answers || return 2
  # ping_nodes.py's status 2 (the master does not answer: the job is ending) says nothing about the machine.
  out="$(timeout -k 1 $((KEEPALIVE_INTERVAL + 2)) /usr/bin/python3 "$REPO/scripts/ping_nodes.py" \
    "http://$MASTER_ADDRESS:$PORT" "$KEEPALIVE_INTERVAL" 2> /dev/null)" || rc=$?
  if ((rc != 0 && rc != 2)); then
    out="${out%%$'\n'*}"  # the first node that did not answer
    echo "nodes not answering: ${out:-no answer within $((KEEPALIVE_INTERVAL + 2)) s}"
    return 1
  fi
}

watchdog() {  # watchdog <file>: checks the machine until killed, a check starting every KEEPALIVE_INTERVAL seconds
  # (or when the previous one ended, if it took longer); once none has succeeded for KEEPALIVE_INTERVAL x
  # KEEPALIVE_COUNT seconds, counted from the start of the last one that did, writes '<status> <reason>' to <file>:
  # status 2 when SSH went unanswered (asked once more when the last check failed on the nodes: a host that
  # vanished just after answering over SSH is lost, not only its job), 1 when only the nodes did
  local last_answer=$SECONDS start pause why rc limit=$((KEEPALIVE_INTERVAL * KEEPALIVE_COUNT)) ssh_why
  while true; do
    start=$SECONDS
    rc=0
    why="$(heartbeat)" || rc=$?
    if ((rc == 0)); then
      last_answer=$start
    elif ((SECONDS - last_answer >= limit)); then
      if ((rc == 1)) && ! ssh_why="$(ssh_answers)"; then
        rc=2
        why="$why; $ssh_why"
      fi
      echo "$rc no answer for $((SECONDS - last_answer)) s (limit ${limit} s, a check every $KEEPALIVE_INTERVAL s): $why" > "$1"
      return
    fi
    pause=$((start + KEEPALIVE_INTERVAL - SECONDS))
    ((pause <= 0)) || sleep "$pause"
  done
}

descendants() {  # descendants <pid>: the pids of its children, theirs, ...
  local child
  for child in $(pgrep -P "$1"); do
    echo "$child"
    descendants "$child"
  done
}

stop_launch() {  # stop_launch <pid>: SIGTERM to roslaunch; if it has not ended 5 s later (its shutdown waits for an
  # answer from the lost machine), SIGKILL to it and to its processes (the job's master, rosout)
  local pid="$1" i
  kill -TERM "$pid" 2> /dev/null
  for ((i = 0; i < 50; i++)); do
    kill -0 "$pid" 2> /dev/null || return 0
    sleep 0.1
  done
  # shellcheck disable=SC2046
  kill -KILL $(descendants "$pid") "$pid" 2> /dev/null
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
  if ! acquire_slot "${failed_on[@]}"; then
    report "job $JOB: every machine is lost ($(cd "$MACHINES_DIR/lost" && echo *)); giving up after $((attempt - 1)) of $ATTEMPTS attempts"
    exit 1
  fi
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
    silence="$MACHINES_DIR/$JOB.silence"
    rm -f "$silence"
    # Neither the slot's lock nor the console: a check still running when the job ends must hold neither.
    watchdog "$silence" {slot_fd}>&- 3>&- > /dev/null 2>&1 &
    watchdog_pid=$!
    # A required node ends the machine's roslaunch, not this one, which keeps its master up: stop it then. Its
    # shutdown asks the machine to stop too, and waits for it: the watchdog still watches.
    terminated=0
    while kill -0 "$launch_pid" 2> /dev/null; do
      if ((!terminated)) && grep -q "\] process has died" "$log"; then
        sleep 2  # the machine's last messages, relayed over XML-RPC, may still be on their way
        kill -TERM "$launch_pid"
        terminated=1
      elif [[ -s "$silence" ]]; then
        echo "[watchdog] $(cut -d' ' -f2- "$silence"): stopping roslaunch" >> "$log"
        stop_launch "$launch_pid"
        break
      fi
      sleep 1
    done
    wait "$launch_pid"
    rc=$?
    # shellcheck disable=SC2046
    kill $(descendants "$watchdog_pid") "$watchdog_pid" 2> /dev/null
    wait "$watchdog_pid"
    [[ -z "$fault_pid" ]] || { kill "$fault_pid" 2> /dev/null; wait "$fault_pid"; }
    rm -rf "${OUT:?}/$REL_DIR"
    mkdir -p "$OUT/$REL_DIR"
    if [[ -s "$silence" ]]; then  # nothing to copy back from a machine that does not answer
      read -r silent_rc reason < "$silence"
      if ((silent_rc == 2)); then
        reason="host lost: $reason"
        mkdir -p "$MACHINES_DIR/lost"
        echo "$reason" > "$MACHINES_DIR/lost/$name"
      else
        reason="job stalled: $reason"
      fi
      rm -f "$silence"
    elif ! machine_rsync "$machine" "$(machine_target "$machine"):$remote_run/$REL_DIR/" "$OUT/$REL_DIR/" >> "$log" 2>&1; then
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
  [[ "$reason" != "host lost: "* ]] || report "machine $name is lost: no more jobs go there in this run"
  failed_on+=("$machine")
done
exit 1
