#!/usr/bin/env bash
# The benchmark: builds snake_ddqn in Release (scripts/setup.sh), runs the benchmark programs
# (src/tools/bench_*.cpp) and scripts (scripts/bench_*.py) several times, interleaved, and prints each figure
# as the median over the repetitions; writes them to bench/results.md with the CPU model and the load.
#   scripts/bench.sh            physics, environment, DDQN update, a short protocol run (overlapped and sequential),
#                               memory soak to 100k steps, the robot controller's loop over ROS (about 11 minutes
#                               on an idle machine)
#   scripts/bench.sh --quick    the same with fewer repetitions and shorter runs, a 10k-step soak
#   scripts/bench.sh --full     the default run plus the full paper protocol (662 training episodes on mud,
#                               5 x 50 evaluation episodes; several minutes)
# Environment: SNAKE_DDQN_SKIP_APT=1 skips apt (set-up and python3-torch); SNAKE_DDQN_BENCH_OUT=FILE.md writes
# the report (and FILE.log, the raw RESULT lines) elsewhere than bench/results.md; SNAKE_DDQN_BENCH_BIN=DIR takes the programs from DIR (a build of
# your own) instead of building the workspace.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:$PATH"
PY=/usr/bin/python3

MODE=default
for arg in "$@"; do
  case "$arg" in
    --quick) MODE=quick ;;
    --full) MODE=full ;;
    -h|--help) sed -n '2,12p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "bench.sh: unknown argument '$arg' (expected --quick or --full)" >&2; exit 2 ;;
  esac
done

if [[ "$MODE" == quick ]]; then
  REPS=3; ACTIONS=10; UPDATES=100; SOAK_STEPS=10000; ENV_ACTIONS=20; SLOW_REPS=1; SHORT_EPISODES=10
  SHORT_EVAL=2
else
  REPS=7; ACTIONS=20; UPDATES=200; SOAK_STEPS=100000; ENV_ACTIONS=40; SLOW_REPS=3; SHORT_EPISODES=25
  SHORT_EVAL=5
fi

# --- what the comparisons need --------------------------------------------------------------------------
# PyTorch: Debian's python3-torch, the same libtorch 1.13.1 as the project's libtorch-dev.
if ! "$PY" -c "import torch" 2>/dev/null; then
  if [[ "${SNAKE_DDQN_SKIP_APT:-0}" == "1" ]]; then
    echo "[bench] python3-torch is missing and SNAKE_DDQN_SKIP_APT=1: the PyTorch comparison is skipped" >&2
  else
    SUDO=""
    [[ $(id -u) -ne 0 ]] && SUDO="sudo"
    echo "[bench] installing python3-torch (Debian) for the PyTorch comparison"
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends python3-torch >/dev/null ||
      { $SUDO apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive \
          $SUDO apt-get install -y -q --no-install-recommends python3-torch >/dev/null; } ||
      echo "[bench] python3-torch could not be installed: the PyTorch comparison is skipped" >&2
  fi
fi
# pybullet: Debian has no package; the PyPI wheel goes into the git-ignored workspace, not into the system.
BENCH_PY="$REPO/.catkin_ws/bench_py"
if ! PYTHONPATH="$BENCH_PY" "$PY" -c "import pybullet" 2>/dev/null; then
  echo "[bench] installing pybullet (PyPI wheel) into $BENCH_PY"
  mkdir -p "$BENCH_PY"
  "$PY" -m pip install -q --disable-pip-version-check --no-deps --target "$BENCH_PY" pybullet ||
    echo "[bench] pybullet could not be installed: the pybullet comparison is skipped" >&2
fi

# --- build --------------------------------------------------------------------------------------------------
if [[ -z "${SNAKE_DDQN_BENCH_BIN:-}" ]]; then
  "$REPO/scripts/setup.sh"
fi
BIN="${SNAKE_DDQN_BENCH_BIN:-$REPO/.catkin_ws/devel/lib/snake_ddqn}"
for b in bench_bare_bullet bench_physics bench_ddqn bench_protocol; do
  [[ -x "$BIN/$b" ]] || { echo "bench.sh: $BIN/$b is missing (build failed?)" >&2; exit 1; }
done
CFG="$REPO/config"
UNCORRECTED="$REPO/bench/model_uncorrected.yaml"  # what the bare Bullet loop builds
OUT_DIR="$(mktemp -d /tmp/snake_ddqn_bench.XXXXXX)"
LOG="$OUT_DIR/results.log"
trap 'rm -rf "$OUT_DIR"' EXIT

meta() { echo "META $1 $2" >>"$LOG"; }
# run PREFIX CMD...: appends the RESULT lines of CMD, keys prefixed with PREFIX (may be empty).
run() {
  local prefix="$1"
  shift
  "$@" 2>>"$OUT_DIR/stderr.log" | sed -n "s/^RESULT /RESULT ${prefix}/p" >>"$LOG" ||
    echo "[bench] failed: $* (see stderr below)" >&2
}
section() { echo "[bench] $1 (load $(cut -d' ' -f1-3 /proc/loadavg))"; meta "load_$2" "$(cut -d' ' -f1 /proc/loadavg)"; }

meta mode "$MODE"
meta reps "$REPS"
meta commit "$(git -C "$REPO" rev-parse --short HEAD 2>/dev/null || echo unknown)"
meta cpu "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
meta cpu_detail "$(awk -F': ' '/^cpu family/{f=$2} /^model\t/{m=$2} /^flags/{print "family " f ", model " m ", " (index($2, "avx512f") ? "AVX-512" : (index($2, "avx2") ? "AVX2" : "SSE")); exit}' /proc/cpuinfo)"
meta cores "$(nproc)"
meta date "$(date -u +%Y-%m-%dT%H:%MZ)"
meta loadavg_start "$(cut -d' ' -f1-3 /proc/loadavg | tr ' ' '/')"

# 1. Physics: bare Bullet, SnakeWorld (same targets), SnakeSimulator, pybullet; interleaved repetitions.
section "physics: $REPS x $ACTIONS actions each of bare Bullet, SnakeWorld, SnakeSimulator, pybullet" physics
for ((r = 0; r < REPS; ++r)); do
  run "" "$BIN/bench_bare_bullet" --config "$CFG" --actions "$ACTIONS" --reps 1
  run "" "$BIN/bench_physics" --config "$CFG" --mode world --actions "$ACTIONS" --reps 1
  run "uncorrected_" "$BIN/bench_physics" --config "$CFG" --model "$UNCORRECTED" --mode world --actions "$ACTIONS" --reps 1
  run "" "$BIN/bench_physics" --config "$CFG" --mode simulator --actions "$ACTIONS" --reps 1
  run "" env PYTHONPATH="$BENCH_PY" "$PY" "$REPO/scripts/bench_pybullet.py" --config "$CFG" --actions "$ACTIONS" --reps 1
done
# Same physics? 10 actions of each single gait: head position of each implementation.
for g in 0 1 2; do
  run "fid_g${g}_" "$BIN/bench_bare_bullet" --config "$CFG" --actions 10 --reps 1 --gait "$g"
  run "fid_g${g}_" "$BIN/bench_physics" --config "$CFG" --mode world --actions 10 --reps 1 --gait "$g"
  run "fid_g${g}_uncorrected_" "$BIN/bench_physics" --config "$CFG" --model "$UNCORRECTED" --mode world --actions 10 \
    --reps 1 --gait "$g"
  run "fid_g${g}_" "$BIN/bench_physics" --config "$CFG" --mode simulator --actions 10 --reps 1 --gait "$g"
  run "fid_g${g}_" env PYTHONPATH="$BENCH_PY" "$PY" "$REPO/scripts/bench_pybullet.py" --config "$CFG" --actions 10 \
    --reps 1 --gait "$g"
done

# 2. Environment steps of SnakeTask (random actions) on the default terrain and on mud (training's terrain), with
# the default physics model and the previous one (config/models/box_240hz.yaml) in the same rounds.
section "environment: $REPS x $ENV_ACTIONS SnakeTask steps on default and mud, both physics models" env
for ((r = 0; r < REPS; ++r)); do
  for t in default mud; do
    run "${t}_" "$BIN/bench_physics" --config "$CFG" --mode task --terrain "$t" --actions "$ENV_ACTIONS" --reps 1
    run "previous_${t}_" "$BIN/bench_physics" --config "$CFG" --model box_240hz --mode task --terrain "$t" \
      --actions "$ENV_ACTIONS" --reps 1
  done
done
"$PY" "$REPO/scripts/bench_report.py" --model-ratios "$LOG" | tee -a "$LOG"

# 2b. The obstacle task (6 random static obstacles, the range sensor's state) against the obstacle-free one on
# mud, in the same rounds; and the share of a step its range scan costs.
section "obstacles: $REPS x $ENV_ACTIONS SnakeTask steps on mud with and without 6 obstacles" obstacles
for ((r = 0; r < REPS; ++r)); do
  run "free_" "$BIN/bench_physics" --config "$CFG" --mode task --terrain mud --actions "$ENV_ACTIONS" --reps 1
  run "obstacles_" "$BIN/bench_physics" --config "$CFG" --mode task --terrain mud --actions "$ENV_ACTIONS" --reps 1 \
    --overrides "$CFG/tasks/obstacles.yaml"
done
"$PY" "$REPO/scripts/bench_report.py" --obstacle-ratio "$LOG" | tee -a "$LOG"

# 2c. The camera (160 x 120, one frame per action): its frame's share of a mud step without it, on the paper's task and
# among the obstacle task's obstacles.
section "camera: $REPS x $ENV_ACTIONS SnakeTask steps on mud with the camera, without and with obstacles" camera
for ((r = 0; r < REPS; ++r)); do
  run "camera_" "$BIN/bench_physics" --config "$CFG" --mode task --terrain mud --actions "$ENV_ACTIONS" --reps 1 \
    --overrides "$CFG/camera_on.yaml" --detector-weights "$REPO/models/goal_detector.pt"
  run "camera_obstacles_" "$BIN/bench_physics" --config "$CFG" --mode task --terrain mud --actions "$ENV_ACTIONS" \
    --reps 1 --overrides "$CFG/tasks/obstacles.yaml" --overrides "$CFG/camera_on.yaml"
done

# 3. Double-DQN updates: the agent, the textbook libtorch update, PyTorch; 1 and 2 threads.
section "DDQN updates: $REPS x $UPDATES updates per configuration" ddqn
for ((r = 0; r < REPS; ++r)); do
  run "" "$BIN/bench_ddqn" --impl agent --threads 1 --updates "$UPDATES" --reps 1
  run "" "$BIN/bench_ddqn" --impl agent --threads 2 --blas-threads 1 --updates "$UPDATES" --reps 1
  run "" "$BIN/bench_ddqn" --impl agent --threads 1 --blas-threads 2 --updates "$UPDATES" --reps 1
  run "" "$BIN/bench_ddqn" --impl plain --threads 1 --updates "$UPDATES" --reps 1
  run "" "$PY" "$REPO/scripts/bench_ddqn_torch.py" --threads 1 --updates "$UPDATES" --reps 1
done
# Both pools at 2 threads (what training.threads: 2 sets) and PyTorch at 2 threads oversubscribe the two
# cores (see the report): few updates, or this section takes minutes.
for ((r = 0; r < SLOW_REPS; ++r)); do
  run "" "$BIN/bench_ddqn" --impl agent --threads 2 --updates 30 --reps 1
  run "" "$PY" "$REPO/scripts/bench_ddqn_torch.py" --threads 2 --updates 30 --reps 1
done

# 4. The paper's protocol: short run always, full run with --full; each with the Trainer's overlapped loop
# (the default) and with the sequential loop (which gives the split into physics, learning and acting).
section "protocol: short run ($SHORT_EPISODES training episodes on mud, 5 x $SHORT_EVAL evaluation episodes)" \
  protocol_short
for loop in 1 0; do
  prefix="short_"; [[ $loop == 0 ]] && prefix="short_seq_"
  run "$prefix" "$BIN/bench_protocol" --config "$CFG" --mode protocol --episodes "$SHORT_EPISODES" \
    --eval-episodes "$SHORT_EVAL" --eval-threads 2 --overlap "$loop" --out "$OUT_DIR"
done
if [[ "$MODE" == full ]]; then
  section "protocol: full (662 training episodes on mud, 5 x 50 evaluation episodes on 2 threads)" protocol_full
  for loop in 1 0; do
    prefix="full_"; [[ $loop == 0 ]] && prefix="full_seq_"
    run "$prefix" "$BIN/bench_protocol" --config "$CFG" --mode protocol --episodes 662 --eval-episodes 50 \
      --eval-threads 2 --overlap "$loop" --out "$OUT_DIR"
  done
fi

# 5. Resident memory over a long run (real task, one physics step per action).
section "memory: training soak to $SOAK_STEPS environment steps" soak
run "" "$BIN/bench_protocol" --config "$CFG" --mode soak --steps "$SOAK_STEPS" --out "$OUT_DIR"

# 6. The robot controller's loop over ROS: snake_controller driving the stand-in in real time.
ROBOT_EPISODES=3; [[ "$MODE" == quick ]] && ROBOT_EPISODES=1
section "robot controller: $ROBOT_EPISODES real-time episodes of robot_sim.launch" robot
run "" bash -c "source '$REPO/.catkin_ws/devel/setup.bash' && '$PY' '$REPO/scripts/bench_robot_controller.py' \
  --episodes $ROBOT_EPISODES"

meta loadavg_end "$(cut -d' ' -f1-3 /proc/loadavg | tr ' ' '/')"
if [[ -s "$OUT_DIR/stderr.log" ]] && grep -qv "pybullet build time" "$OUT_DIR/stderr.log"; then
  echo "[bench] messages from the benchmark programs:" >&2
  grep -v "pybullet build time" "$OUT_DIR/stderr.log" >&2 || true
fi
REPORT="${SNAKE_DDQN_BENCH_OUT:-$REPO/bench/results.md}"
mkdir -p "$(dirname "$REPORT")"
"$PY" "$REPO/scripts/bench_report.py" "$LOG" "$REPORT"
cp "$LOG" "${REPORT%.md}.log"
echo "[bench] report written to $REPORT (raw figures: ${REPORT%.md}.log)"
