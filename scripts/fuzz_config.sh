#!/usr/bin/env bash
# Fuzzes the config loader (src/tools/fuzz_config.cpp: YAML text through every loader of the core) with
# libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer, for a bounded time.
#   scripts/fuzz_config.sh            60 s
#   scripts/fuzz_config.sh 600        10 min
#   SNAKE_DDQN_SKIP_APT=1 ...         clang known to be installed
# Seeds: test/fuzz_corpus/ (also replayed by the gtest test_fuzz_corpus). New interesting inputs go to
# build_fuzz/corpus/. A crash, a leak, a timeout (> 5 s per input) or an out-of-memory leaves its input in
# build_fuzz/ (crash-*, leak-*, timeout-*, oom-*) and exits non-zero: copy it into test/fuzz_corpus/ with a
# name saying what it found, fix the bug, and the gtest keeps it fixed.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SECONDS_TO_RUN="${1:-60}"
OUT="$REPO/build_fuzz"
CLANG_VERSION=14

if [[ "${SNAKE_DDQN_SKIP_APT:-0}" != "1" ]]; then
  missing=()
  for pkg in "clang-$CLANG_VERSION" "libclang-rt-$CLANG_VERSION-dev" libyaml-cpp-dev libbullet-dev libeigen3-dev pkg-config; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  if ((${#missing[@]})); then
    echo "[fuzz] installing ${missing[*]}"
    SUDO=""
    [[ $(id -u) -ne 0 ]] && SUDO="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -q
    $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
fi
CXX="$(command -v "clang++-$CLANG_VERSION" || command -v clang++)"

mkdir -p "$OUT/obj" "$OUT/corpus"
FLAGS=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined
  -I"$REPO/include" $(pkg-config --cflags bullet eigen3))
# The core's config code, instrumented for coverage; the harness links libFuzzer's main.
SOURCES=(common/config_reader common/cli sim/snake_config sim/terrain sim/gait_generator rl/agent_config rl/task_config rl/run_config rl/snake_task
  sim/snake_simulator sim/snake_world rl/state_encoding common/random_utils)
objects=()
for name in "${SOURCES[@]}"; do
  src="$REPO/src/$name.cpp"
  obj="$OUT/obj/${name//\//_}.o"
  if [[ ! -f "$obj" || "$src" -nt "$obj" || -n "$(find "$REPO/include" -newer "$obj" -name '*.h' -print -quit)" ]]; then
    echo "[fuzz] compiling $name.cpp"
    "$CXX" "${FLAGS[@]}" -fsanitize=fuzzer-no-link -c "$src" -o "$obj"
  fi
  objects+=("$obj")
done
echo "[fuzz] linking $OUT/fuzz_config"
"$CXX" "${FLAGS[@]}" -fsanitize=fuzzer "$REPO/src/tools/fuzz_config.cpp" "${objects[@]}" -o "$OUT/fuzz_config" \
  $(pkg-config --libs bullet) -lyaml-cpp

echo "[fuzz] fuzzing for $SECONDS_TO_RUN s (corpus $OUT/corpus, seeds test/fuzz_corpus)"
cd "$OUT"
set +e
ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1" UBSAN_OPTIONS="print_stacktrace=1" \
  ./fuzz_config -max_total_time="$SECONDS_TO_RUN" -max_len=8192 -timeout=5 -rss_limit_mb=2048 \
  -dict="$REPO/test/fuzz_config.dict" -print_final_stats=1 -artifact_prefix="$OUT/" \
  "$OUT/corpus" "$REPO/test/fuzz_corpus" 2>&1 | tee "$OUT/fuzz.log" | grep -vE "^#[0-9]+\s+(NEW|REDUCE|pulse)"
rc=${PIPESTATUS[0]}
set -e
grep -E "^stat::(number_of_executed_units|peak_rss_mb|new_units_added)|^Done" "$OUT/fuzz.log" || true
if [[ $rc -ne 0 ]]; then
  echo "[fuzz] FOUND A PROBLEM (exit $rc): see $OUT/fuzz.log and $OUT/crash-* / leak-* / timeout-* / oom-*"
  exit 1
fi
echo "[fuzz] no crash, leak, timeout or sanitizer report in $SECONDS_TO_RUN s"
