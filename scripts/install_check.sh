#!/usr/bin/env bash
# Builds the install space (catkin_make install in .catkin_ws/, scripts/setup.sh: the build the tests
# use, so nothing is compiled twice; the install space is .catkin_ws/install/) and runs the
# shipped launch files from it as a ROS user would: evaluate.launch with its defaults (2 episodes, the
# shipped models/best.pt) and train.launch (a few tiny episodes via an overrides file). Each run is one
# test; checks that it ends cleanly, writes under $ROS_HOME/snake_ddqn/ and writes nothing into share/.
# Ends with 'N passed, N failed'. CI (.ci/run) runs it.
set -uo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WS="$REPO/.catkin_ws"
mkdir -p "$WS"
rm -rf "$WS/install"  # a fresh install space: nothing left from an earlier layout or build
SNAKE_DDQN_INSTALL=1 "$REPO/scripts/setup.sh" > "$WS/install.log" 2>&1 ||
  { echo "[install] building the install space failed (see $WS/install.log)"; echo "0 passed, 1 failed"; exit 1; }

export PATH="/usr/bin:$PATH"
set +u
# shellcheck disable=SC1091
source "$WS/install/setup.bash"
set -u
SHARE="$(rospack find snake_ddqn)"
[[ "$SHARE" == "$WS/install/share/snake_ddqn" ]] ||
  { echo "[install] rospack finds snake_ddqn in '$SHARE', not in the install space"; echo "0 passed, 1 failed"; exit 1; }

TMP="$(mktemp -d /tmp/snake_ddqn_install.XXXXXX)"
trap 'rm -rf "$TMP"' EXIT
export ROS_HOME="$TMP/ros_home"
# roslaunch starts a master of its own on this port, on this machine only.
export ROS_MASTER_URI="http://localhost:${SNAKE_DDQN_TEST_PORT:-11411}"
export ROS_HOSTNAME=localhost
touch "$TMP/start"
passed=0
failed=0
check() {  # name, then the command; passes if the command exits 0
  local name="$1"
  shift
  if "$@" > "$TMP/$name.log" 2>&1; then
    passed=$((passed + 1))
    echo "[install] $name: passed"
  else
    failed=$((failed + 1))
    echo "[install] $name: FAILED; its output:"
    tail -40 "$TMP/$name.log"
  fi
}
# roslaunch ends with 0 when a required node dies: the node's own report (on stderr) says how it ended.
launch_ok() {  # launch file, then its arguments
  roslaunch snake_ddqn "$@" 2>&1 | tee "$TMP/last_launch.log" && grep -q "process has finished cleanly" "$TMP/last_launch.log"
}
evaluate_launch() {  # the defaults: models/best.pt on mud, the CSV files under $ROS_HOME
  printf 'training: {max_episode_steps: 4}\n' > "$TMP/evaluate.yaml"
  launch_ok evaluate.launch episodes:=2 overrides:="$TMP/evaluate.yaml" &&
    test -s "$ROS_HOME/snake_ddqn/eval/checkpoint/mud_summary.csv"
}
train_launch() {
  printf 'training: {episodes: 3, max_episode_steps: 4, checkpoint_every: 1}\ngaits: {action_duration: 0.25, transition_time: 0.1}\n' \
    > "$TMP/train.yaml"
  launch_ok train.launch terrain:=default overrides:="$TMP/train.yaml" && test -s "$ROS_HOME/snake_ddqn/train/best.pt"
}
probe_config() {  # snake_probe reads the config installed beside it: an unknown terrain names that terrains.yaml
  local probe="$WS/install/lib/snake_ddqn/snake_probe"
  "$probe" --terrain mud --gait rectilinear --actions 1 &&
    { "$probe" --terrain no_such --gait rectilinear --actions 1 2>&1 || true; } | grep -F "$SHARE/config/terrains.yaml"
}
no_link_into_the_repository() {  # an install space stands alone: copies, not links to the sources
  local links
  links="$(find "$WS/install" -type l -lname "$REPO/*" -print)"
  [[ -z "$links" ]] || { echo "links into the repository: $links"; return 1; }
}
nothing_in_share() {
  local written
  written="$(find "$SHARE" -newer "$TMP/start" -print)"
  [[ -z "$written" ]] || { echo "written into share/: $written"; return 1; }
}

check evaluate_launch evaluate_launch
check train_launch train_launch
check probe_config probe_config
check no_link_into_the_repository no_link_into_the_repository
check nothing_in_share nothing_in_share
echo "${passed} passed, ${failed} failed"
((failed == 0))
