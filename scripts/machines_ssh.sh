# Sourced by scripts/run.sh and scripts/machine_job.sh: the machines of a machines file (machines.tsv, as
# scripts/machines.py writes it) and SSH / rsync to them. ssh reads the SSH configuration roslaunch reads
# (paramiko, through $HOME): $HOME/.ssh/config when it exists, so both agree on keys and known hosts. Every ssh
# (and rsync's) sends a keep-alive every KEEPALIVE_INTERVAL seconds and gives up after KEEPALIVE_COUNT unanswered
# ones, so a host that vanishes without closing the connection ends it within interval x count seconds;
# roslaunch's own connection (paramiko) has no such keep-alives: scripts/machine_job.sh watches it.

read_machines() {  # read_machines <machines.tsv>: sets ATTEMPTS, KEEPALIVE_INTERVAL, KEEPALIVE_COUNT,
  # FILE_MASTER_ADDRESS and the M_* arrays
  local key a b c d e f g
  M_NAME=() M_ADDRESS=() M_USER=() M_PORT=() M_ENV_LOADER=() M_JOBS=() M_WORK_DIR=()
  while IFS=$'\t' read -r key a b c d e f g; do
    case "$key" in
      master_address) FILE_MASTER_ADDRESS="$a" ;;
      attempts) ATTEMPTS="$a" ;;
      keepalive_interval) KEEPALIVE_INTERVAL="$a" ;;
      keepalive_count) KEEPALIVE_COUNT="$a" ;;
      machine)
        M_NAME+=("$a") M_ADDRESS+=("$b") M_USER+=("$c") M_PORT+=("$d") M_ENV_LOADER+=("$e") M_JOBS+=("$f")
        M_WORK_DIR+=("$g")
        ;;
    esac
  done < "$1"
}

ssh_options() {  # ssh_options <machine index>: the options of every ssh to that machine
  local options=(-o BatchMode=yes -o ConnectTimeout="$KEEPALIVE_INTERVAL" -o ServerAliveInterval="$KEEPALIVE_INTERVAL"
    -o ServerAliveCountMax="$KEEPALIVE_COUNT" -p "${M_PORT[$1]}")
  [[ ! -f "$HOME/.ssh/config" ]] || options=(-F "$HOME/.ssh/config" "${options[@]}")
  echo "${options[@]@Q}"
}

machine_target() {  # machine_target <machine index>: user@address
  echo "${M_USER[$1]}@${M_ADDRESS[$1]}"
}

machine_ssh() {  # machine_ssh <machine index> <remote command words...>
  local index="$1"
  shift
  eval "ssh $(ssh_options "$index") ${M_USER[index]@Q}@${M_ADDRESS[index]@Q}" '"$@"' < /dev/null
}

machine_rsync() {  # machine_rsync <machine index> <source> <destination>: one of them <target>:<path>
  rsync -a --delete -e "ssh $(ssh_options "$1")" "$2" "$3" < /dev/null
}

is_loopback() {  # is_loopback <address>
  [[ "$1" == localhost || "$1" == 127.* || "$1" == ::1 ]]
}

check_machine() {  # check_machine <machine index>: prints the address its nodes advertise (ROS_HOSTNAME or ROS_IP
  # as its env loader sets them); otherwise a message and status 1 (unreachable) or 2 (the host's set-up)
  local i="$1" out rc host what="machine ${M_NAME[$1]} (${M_USER[$1]}@${M_ADDRESS[$1]}, SSH port ${M_PORT[$1]})"
  out="$(machine_ssh "$i" "${M_ENV_LOADER[i]}" printenv 2>&1)"
  rc=$?
  if ((rc == 255)); then
    echo "run.sh: $what: unreachable over SSH: $(tail -1 <<<"$out")" >&2
    return 1
  elif ((rc != 0)); then
    echo "run.sh: $what: env_loader ${M_ENV_LOADER[i]} did not run 'printenv' (exit status $rc): $(tail -1 <<<"$out")" >&2
    return 2
  fi
  host="$(sed -n 's/^ROS_HOSTNAME=//p' <<<"$out")"
  [[ -n "$host" ]] || host="$(sed -n 's/^ROS_IP=//p' <<<"$out")"
  if [[ -z "$host" ]]; then
    echo "run.sh: $what: env_loader ${M_ENV_LOADER[i]} sets neither ROS_HOSTNAME nor ROS_IP: expected the host's address as the master reaches it" >&2
    return 2
  fi
  if ! out="$(machine_ssh "$i" "${M_ENV_LOADER[i]}" rospack find snake_ddqn 2>&1)"; then
    echo "run.sh: $what: snake_ddqn is not in the workspace of env_loader ${M_ENV_LOADER[i]}: $(tail -1 <<<"$out")" >&2
    return 2
  fi
  if ! machine_ssh "$i" command -v rsync > /dev/null 2>&1; then
    echo "run.sh: $what: rsync is not installed there (the outputs are copied back with it)" >&2
    return 2
  fi
  echo "$host"
}
