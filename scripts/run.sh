#!/usr/bin/env bash
# The main job of snake_ddqn. Sets up (installs + builds), then runs the gait demo: every gait on every
# shipped terrain through snake_probe, printing speed and turning rate.
# (Training, evaluation and Table II are added by the end-to-end reproduction.)
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$REPO/scripts/setup.sh"
export PATH="/usr/bin:$PATH"
# ROS setup files read unset variables: source them without -u.
set +u
# shellcheck disable=SC1091
source "$REPO/.catkin_ws/devel/setup.bash"
set -u
"$REPO/scripts/gait_table.sh" "${SNAKE_DDQN_DEMO_ACTIONS:-10}"
