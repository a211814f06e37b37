#!/usr/bin/env bash
# Soak run: at least 100k environment steps of the whole training loop (the paper's agent and network, replay
# memory, SnakeTask physics, CSV logs, best.pt/latest.pt checkpoints) with snake_train, ROS-free. Resident
# memory and open file descriptors are sampled every 10 episodes; prints the figures and fails if, once the
# replay memory is full, memory grows by more than 8 MB or the descriptors grow at all.
#   scripts/soak.sh                  100000 steps, snake_train of .catkin_ws
#   scripts/soak.sh 200000           more steps
#   SNAKE_TRAIN=/path/to/snake_train scripts/soak.sh
# Cheap on purpose: 20 ms actions (5 physics steps) instead of 1 s, so the learning side dominates.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
STEPS="${1:-100000}"
BIN="${SNAKE_TRAIN:-$REPO/.catkin_ws/devel/lib/snake_ddqn/snake_train}"
[[ -x "$BIN" ]] || { echo "[soak] no snake_train at $BIN (scripts/setup.sh builds it, or set SNAKE_TRAIN)"; exit 2; }

WORK="$(mktemp -d /tmp/snake_ddqn_soak.XXXXXX)"
trap 'rm -rf "$WORK"' EXIT
# The paper's agent (config/ddqn.yaml) and 100-step episodes; latest.pt every 25 episodes as in the paper.
cat > "$WORK/soak.yaml" <<EOF
gaits: {action_duration: 0.02, transition_time: 0.01}
training:
  episodes: 100000000
  max_total_steps: $STEPS
  max_episode_steps: 100
  checkpoint_every: 25
EOF
echo "[soak] $STEPS environment steps with $BIN (output in $WORK/run)"
start=$(date +%s)
"$BIN" --output-dir "$WORK/run" --overrides "$WORK/soak.yaml" --terrain mud --report-every 10 > "$WORK/log.txt" 2>&1 || {
  echo "[soak] snake_train failed:"; tail -20 "$WORK/log.txt"; exit 1; }
end=$(date +%s)
du -sh "$WORK/run" | sed 's/^/[soak] run directory: /'

/usr/bin/python3 - "$WORK/log.txt" "$STEPS" "$((end - start))" <<'EOF'
import re
import sys

log, steps, seconds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
samples = []  # (steps, rss_kb, fds)
for line in open(log):
    m = re.match(r'resources (?:episode \d+|end) steps (\d+) rss_kb (\d+) fds (\d+)', line)
    if m:
        samples.append(tuple(int(v) for v in m.groups()))
if not samples:
    sys.exit('[soak] no resource samples in ' + log)
replay_full = 30000  # config/ddqn.yaml replay_capacity: memory may grow until then
settled = [s for s in samples if s[0] >= replay_full] or samples[-1:]
first, last = settled[0], settled[-1]
rss = [s[1] for s in settled]
fds = [s[2] for s in samples]
print('[soak] %d steps in %d s (%.0f steps/s), %d samples' % (samples[-1][0], seconds, samples[-1][0] / max(seconds, 1),
                                                           len(samples)))
print('[soak] resident memory: %.1f MB at step %d (start), %.1f MB at step %d (replay full), %.1f MB at the end, '
      'max %.1f MB after the replay filled' % (samples[0][1] / 1024, samples[0][0], first[1] / 1024, first[0],
                                               last[1] / 1024, max(rss) / 1024))
print('[soak] growth after the replay filled: %+.1f MB over %d steps' % ((last[1] - first[1]) / 1024,
                                                                        last[0] - first[0]))
print('[soak] open file descriptors: min %d, max %d, first %d, last %d' % (min(fds), max(fds), fds[0], fds[-1]))
quarter = len(settled) // 4 or 1
for s in settled[::quarter]:
    print('[soak]   step %7d  rss %7.1f MB  fds %d' % (s[0], s[1] / 1024, s[2]))
ok = samples[-1][0] >= steps and last[1] - first[1] <= 8 * 1024 and max(fds) == fds[0]
print('[soak] ' + ('PASS: flat memory, no growing file handles' if ok else 'FAIL'))
sys.exit(0 if ok else 1)
EOF
