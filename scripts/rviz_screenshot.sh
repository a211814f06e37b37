#!/usr/bin/env bash
# Shows a short evaluation in RViz under a virtual X server (Xvfb), takes a screenshot (ImageMagick's import)
# and checks that it is not blank: the snake's links (orange) and the goal (green) must be drawn.
#   scripts/rviz_screenshot.sh [OUT.png]      default docs/rviz_evaluate.png
#   scripts/rviz_screenshot.sh OUT.png planner
#       the avoider on maze_two_turns with config/planner.yaml: the Map (snake/map) and the Path (snake/plan,
#       cyan) displays must be drawn too (the map's free cells in grey, the plan's cyan line)
# Needs the built workspace (scripts/setup.sh) and the Debian packages xvfb and imagemagick (setup.sh installs
# them). Runs its own ROS master on SNAKE_DDQN_TEST_PORT (default 11411) on this machine only.
# Exit status: 0 when the screenshot shows the snake and the goal, 1 otherwise.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$(realpath -m "${1:-$REPO/docs/rviz_evaluate.png}")"
MODE="${2:-}"
[[ -z "$MODE" || "$MODE" == planner ]] || { echo "rviz_screenshot.sh: unknown mode '$MODE' (expected planner)" >&2; exit 2; }
EVALUATION=(policy:=heuristic)
[[ "$MODE" == planner ]] && EVALUATION=(policy:=avoider task:=obstacles map:=maze_two_turns
                                        overrides:="$REPO/config/planner.yaml")
export PATH="/usr/bin:$PATH"
set +u  # the catkin setup files read unset variables
# shellcheck disable=SC1091
source "$REPO/.catkin_ws/devel/setup.bash"
set -u
export ROS_MASTER_URI="http://localhost:${SNAKE_DDQN_TEST_PORT:-11411}"
export ROS_HOSTNAME=localhost
WORK="$(mktemp -d /tmp/snake_ddqn_rviz.XXXXXX)"
export ROS_HOME="$WORK/ros_home"
PIDS=()
cleanup() {
  for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$WORK"
}
trap cleanup EXIT

# A display number nobody uses.
display=90
while [[ -e "/tmp/.X11-unix/X$display" || -e "/tmp/.X$display-lock" ]]; do display=$((display + 1)); done
export DISPLAY=":$display"
Xvfb "$DISPLAY" -screen 0 1280x880x24 -nolisten tcp >"$WORK/xvfb.log" 2>&1 &
PIDS+=($!)
roscore -p "${SNAKE_DDQN_TEST_PORT:-11411}" >"$WORK/roscore.log" 2>&1 &
PIDS+=($!)
for _ in $(seq 100); do rostopic list >/dev/null 2>&1 && break; sleep 0.2; done

# RViz first, then an evaluation at real time so that it is seen moving (20 episodes: it outlasts the wait).
roslaunch snake_ddqn view.launch >"$WORK/view.log" 2>&1 &
PIDS+=($!)
roslaunch snake_ddqn evaluate.launch "${EVALUATION[@]}" episodes:=20 real_time_factor:=1.0 publish_rate:=30.0 \
  output_dir:="$WORK/eval" >"$WORK/evaluate.log" 2>&1 &
PIDS+=($!)
mkdir -p "$(dirname "$OUT")"
# RViz takes a few seconds to come up, longer on a loaded machine: a screenshot every 5 s from the 20th second
# until one shows the snake and the goal, for at most SNAKE_DDQN_RVIZ_WAIT seconds (default 90).
sleep 20
deadline=$((SECONDS + ${SNAKE_DDQN_RVIZ_WAIT:-90} - 20))
while true; do
  import -window root "$OUT"
  if python3 - "$OUT" "$MODE" <<'PY'
import sys
from PIL import Image

image = Image.open(sys.argv[1]).convert('RGB')
# The markers' colours under RViz's lighting: link boxes orange (0.95, 0.6, 0.1), the head red, the goal green.
# With the planner also the plan (cyan, 25 220 255) and the map's free cells (white at alpha 0.6 over the
# background: grey 131; the panels of RViz's window have about 2,600 pixels of such greys, the map 100,000).
planner = len(sys.argv) > 2 and sys.argv[2] == 'planner'
orange = green = cyan = grey = 0
for r, g, b in image.getdata():
    if r > 150 and 70 < g < 190 and b < 80 and r > g + 40:
        orange += 1
    elif g > 120 and r < 110 and b < 120 and g > r + 50:
        green += 1
    elif b > 200 and g > 170 and r < 100:
        cyan += 1
    elif min(r, g, b) >= 120 and max(r, g, b) <= 145 and max(r, g, b) - min(r, g, b) < 6:
        grey += 1
print('%s: %dx%d, %d orange (snake) and %d green (goal) pixels' % ((sys.argv[1],) + image.size + (orange, green)) +
      (', %d cyan (plan) and %d grey (free cells of the map)' % (cyan, grey) if planner else ''))
sys.exit(0 if orange >= 50 and green >= 20 and (not planner or (cyan >= 20 and grey >= 20000)) else 1)
PY
  then
    exit 0
  fi
  ((SECONDS < deadline)) || exit 1
  sleep 5
done
