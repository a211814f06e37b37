#!/usr/bin/env bash
# Prints a Markdown table of speed [m/s] and turning rate [deg/s] of every gait on every shipped terrain,
# measured with snake_probe over N actions (default 10) from the origin heading +x.
# Needs a built workspace (scripts/setup.sh).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ACTIONS="${1:-10}"
PROBE="$REPO/.catkin_ws/devel/lib/snake_ddqn/snake_probe"
TERRAINS=(concrete default metallic mud wooden)
GAITS=(rectilinear left_serpentine right_serpentine)
echo "| terrain | gait | speed [m/s] | turning rate [deg/s] | real-time factor |"
echo "|---|---|---:|---:|---:|"
for terrain in "${TERRAINS[@]}"; do
  for gait in "${GAITS[@]}"; do
    "$PROBE" --terrain "$terrain" --gait "$gait" --actions "$ACTIONS" | tail -n 1 |
      /usr/bin/python3 -c '
import json, sys
s = json.loads(sys.stdin.read())
print("| %s | %s | %.3f | %+.1f | %.0f |" % (s["terrain"], s["gait"], s["speed"], s["turn_rate_deg_s"], s["real_time_factor"]))'
  done
done
