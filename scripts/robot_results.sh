#!/usr/bin/env bash
# The measurements of the controller over ROS against the stand-in (docs/robot.md, docs/results/robot.md):
# every part is a set of scripts/robot_eval.py runs, each resumable, so the script can be stopped and run
# again; then scripts/robot_table.py writes the tables and the robustness plot.
#
#   scripts/robot_results.sh [--out DIR] [--parts "lockstep faults robustness obstacles real_time"]
#
#   lockstep    the shipped model, no faults, 50 episodes (Table II's seed) on each terrain, compared with
#               snake_evaluate's episodes action by action                                    (~2 s/episode)
#   faults      the same episodes with config/faults/lab.yaml (2 cm, 3 deg, 100 ms, 10% drops, 50 ms)
#   robustness  mud, 30 episodes per level of each fault alone (noise 1-5 cm with 2-10 deg, pose latency
#               100-500 ms, drops 10-50%) and without faults, the shipped model and the heuristic
#   obstacles   models/obstacles.pt among random_static obstacles, 50 episodes on mud
#   real_time   mud, 20 goals, the stand-in in wall-clock real time                     (~steps s/episode)
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$REPO/results/robot"
PARTS="lockstep faults robustness obstacles real_time"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) OUT="$2"; shift 2 ;;
    --parts) PARTS="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0"; exit 0 ;;
    *) echo "robot_results.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for part in $PARTS; do
  [[ " lockstep faults robustness obstacles real_time " == *" $part "* ]] ||
    { echo "robot_results.sh: --parts: unknown part '$part'" >&2; exit 2; }
done
EVAL="$REPO/scripts/robot_eval.py"
TERRAINS="concrete default metallic mud wooden"
mkdir -p "$OUT"

# A fault file of one level (robustness): robustness/faults/<name>.yaml with the given keys.
fault_file() {
  local name="$1"; shift
  mkdir -p "$OUT/robustness/faults"
  printf '%s\n' "$@" "seed: 1" > "$OUT/robustness/faults/$name.yaml"
  echo "$OUT/robustness/faults/$name.yaml"
}

for part in $PARTS; do
  echo "[robot_results] $part ($(date -u +%H:%M:%S))"
  case "$part" in
    lockstep)
      for terrain in $TERRAINS; do
        "$EVAL" --out "$OUT/lockstep" --terrain "$terrain" --episodes 50 --compare
      done ;;
    faults)
      for terrain in $TERRAINS; do
        "$EVAL" --out "$OUT/faults" --terrain "$terrain" --episodes 50 --faults "$REPO/config/faults/lab.yaml"
      done ;;
    robustness)
      for policy in checkpoint heuristic; do
        "$EVAL" --out "$OUT/robustness" --policy "$policy" --episodes 30 --stem none
        for k in 1 2 3 4 5; do
          yaw=$(awk -v k="$k" 'BEGIN { printf "%.6f", 2 * k * 3.141592653589793 / 180 }')
          "$EVAL" --out "$OUT/robustness" --policy "$policy" --episodes 30 --stem "noise_${k}cm" \
            --faults "$(fault_file "noise_${k}cm" "pose_noise_position: 0.0$k" "pose_noise_yaw: $yaw")"
          # The stand-in's reset leaves the pose stream silent for one latency (the poses in flight showed the
          # old place): the watchdog at 2 x latency + 0.5 s, or it ends each episode at its start from 300 ms on.
          "$EVAL" --out "$OUT/robustness" --policy "$policy" --episodes 30 --stem "latency_${k}00ms" \
            --faults "$(fault_file "latency_${k}00ms" "pose_latency: 0.$k")" --pose-timeout "$(awk -v k="$k" 'BEGIN { print 0.2 * k + 0.5 }')"
          "$EVAL" --out "$OUT/robustness" --policy "$policy" --episodes 30 --stem "drops_${k}0pct" \
            --faults "$(fault_file "drops_${k}0pct" "pose_drop_rate: 0.$k")"
        done
      done ;;
    obstacles)
      "$EVAL" --out "$OUT/obstacles" --task obstacles --map random_static --episodes 50 --stem mud_random_static \
        --compare ;;
    real_time)
      "$EVAL" --out "$OUT/real_time" --mode real_time --episodes 20 ;;
  esac
done
echo "[robot_results] done ($(date -u +%H:%M:%S)); tables: scripts/robot_table.py $OUT"
