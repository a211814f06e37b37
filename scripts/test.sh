#!/usr/bin/env bash
# Sets up (installs + builds), then runs every test of snake_ddqn (gtest and rostest) and prints
# 'N passed, N failed' counted from the JUnit results. Exits non-zero on any failure.
#   scripts/test.sh               all tests
#   scripts/test.sh --sanitize    every gtest (core, agent with libtorch, ROS layer without a master, the
#                                 kill -9 loop) under AddressSanitizer + UBSan, in .catkin_ws_asan/; any
#                                 report fails its test. The rostests are not run there (python checkers
#                                 starting nodes; the nodes' code is what the gtests run), two binaries at
#                                 a time (SNAKE_DDQN_TEST_JOBS). CI (.ci/run) runs it after the normal tests.
#   scripts/test.sh [--sanitize] --build-only   set up and build the tests, run none (CI builds the
#                                 sanitizer workspace on one core while the normal tests run)
#   scripts/test.sh [--sanitize] --prebuilt     run the tests of a workspace --build-only built, without
#                                 set-up or build (CI, right after that build)
set -uo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WS="$REPO/.catkin_ws"
SANITIZE=0
BUILD_ONLY=0
PREBUILT=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) export SNAKE_DDQN_SANITIZE=1; SANITIZE=1; WS="$REPO/.catkin_ws_asan" ;;
    --build-only) BUILD_ONLY=1 ;;
    --prebuilt) PREBUILT=1 ;;
    *) echo "usage: scripts/test.sh [--sanitize] [--build-only | --prebuilt]" >&2; exit 2 ;;
  esac
done
JOBS="${SNAKE_DDQN_JOBS:-$(nproc)}"

# The sanitizer workspace runs gtests only: it builds what they need (the tests target), not the tools.
# --prebuilt (CI, after --build-only): the tests of the workspace as built, without set-up or build again.
if ((PREBUILT)); then
  [[ -f "$WS/devel/setup.bash" ]] || { echo "0 passed, 1 failed"; echo "[test] --prebuilt: $WS is not built"; exit 1; }
elif ((SANITIZE)); then
  SNAKE_DDQN_TARGETS="${SNAKE_DDQN_TARGETS:-tests}" "$REPO/scripts/setup.sh" ||
    { echo "0 passed, 1 failed"; echo "[test] set-up or build failed"; exit 1; }
else
  "$REPO/scripts/setup.sh" || { echo "0 passed, 1 failed"; echo "[test] set-up or build failed"; exit 1; }
fi

export PATH="/usr/bin:$PATH"
# ROS setup files read unset variables: source them without -u.
set +u
# shellcheck disable=SC1091
source "$WS/devel/setup.bash"
set -u
RESULTS="$WS/build/test_results"
rm -rf "$RESULTS"
cd "$WS"
# ROS_HOME and logs inside the workspace, so tests leave nothing behind elsewhere.
export ROS_HOME="$WS/ros_home"
# A rostest master on a port of its own (SNAKE_DDQN_TEST_PORT, default 11411), on this machine only.
export ROS_MASTER_URI="http://localhost:${SNAKE_DDQN_TEST_PORT:-11411}"
export ROS_HOSTNAME=localhost

# The gtest binaries run directly, two at a time (SNAKE_DDQN_TEST_JOBS; most use one core, and each writes
# only under its own temporary directory), the longest first so that the two cores end together: these took
# 35-115 s of the 330 s all gtests take (the rest under 15 s each). test_run_machines runs separately.
LONGEST_FIRST="test_gait_stalls test_trainer test_reference_run test_crash_resume test_snake_world test_checkpoint
  test_trainer_overlap test_policy_file"
# Under the sanitizers, the cases whose point is an outcome of long runs (what the learning reaches, how often
# a gait stalls over 150 probe runs, that the reference tolerance catches a change) and whose code shorter cases
# run under the sanitizers too (Trainer.ShortRunOnTheSnakeTask, SnakeWorldTest's ten minutes of random gaits,
# the other ReferenceRun cases) run in the normal build only: they took 187 of the sanitizer run's 597 CPU-s.
SANITIZER_SKIPS="Trainer.LearnsTheTinyEnvironmentsOptimalPolicy:GaitStallTest.SoftServoModelNeverStalls
GaitStallTest.DefaultModelStallsOnlyRectilinearOnConcreteFromSeed3:ReferenceRun.TheToleranceCatchesASmallChangeOfTheLearning"
# One binary: its JUnit file, its log and its verdict (a sanitizer report or a non-zero exit) in $WS.
run_gtest() {
  local test_binary="$1" name rc filter=()
  name="$(basename "$test_binary")"
  ((SANITIZE)) && filter=("--gtest_filter=-${SANITIZER_SKIPS//$'\n'/:}")
  "$test_binary" "${filter[@]}" --gtest_output="xml:$RESULTS/snake_ddqn/gtest-$name.xml" > "$WS/$name.log" 2>&1
  rc=$?
  if ((SANITIZE)) && grep -qE "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" "$WS/$name.log"; then
    echo "$name: sanitizer report (see $WS/$name.log)" > "$WS/$name.verdict"
  elif [[ $rc -ne 0 ]] && ! grep -qs "<failure" "$RESULTS/snake_ddqn/gtest-$name.xml"; then
    # A failed assertion is in the JUnit file already; this is a crash or an exit without one.
    echo "$name exited $rc (see $WS/$name.log)" > "$WS/$name.verdict"
  fi
  echo "[test] $name: exit $rc"
}
run_gtests() {
  local parallel="${SNAKE_DDQN_TEST_JOBS:-2}" bin="$WS/devel/lib/snake_ddqn" name test_binary ordered=()
  for name in $LONGEST_FIRST; do
    [[ -x "$bin/$name" ]] && ordered+=("$bin/$name")
  done
  for test_binary in "$bin"/test_*; do
    name="$(basename "$test_binary")"
    [[ " $LONGEST_FIRST test_run_machines " == *" $name "* ]] || ordered+=("$test_binary")
  done
  rm -f "$WS"/*.verdict
  mkdir -p "$RESULTS/snake_ddqn"
  for test_binary in "${ordered[@]}"; do
    while (($(jobs -rp | wc -l) >= parallel)); do wait -n; done
    run_gtest "$test_binary" &
  done
  wait
}
# A failure the JUnit files may not hold (a crash before writing one, a sanitizer report): --extra-failure.
verdicts() {
  local verdict
  for verdict in "$WS"/*.verdict; do
    [[ -e "$verdict" ]] && printf '%s\0' --extra-failure "$(cat "$verdict")"
  done
}

if [[ $SANITIZE -eq 1 ]]; then
  # libtorch, Bullet and yaml-cpp are not instrumented; they run clean under these options (leak checking
  # included), so any report is ours.
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  if ((!PREBUILT)); then
    catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"$JOBS" tests > "$WS/build_tests.log" 2>&1 ||
      { echo "0 passed, 1 failed"; echo "[test] building the tests failed (see $WS/build_tests.log)"; exit 1; }
  fi
  ((BUILD_ONLY)) && { echo "[test] built the tests in $WS (${SECONDS} s)"; exit 0; }
  run_gtests
  mapfile -d '' extra < <(verdicts)
  echo "[test] took ${SECONDS} s"
  /usr/bin/python3 "$REPO/scripts/count_test_results.py" "$RESULTS" "${extra[@]}"
  exit $?
fi

# The tests are built with every core first; then the gtests (run_gtests), then the rostests one at a time
# (each starts a master on the same port).
if ((!PREBUILT)); then
  catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"$JOBS" tests > "$WS/build_tests.log" 2>&1 ||
    { echo "0 passed, 1 failed"; echo "[test] building the tests failed (see $WS/build_tests.log)"; exit 1; }
fi
((BUILD_ONLY)) && { echo "[test] built the tests in $WS (${SECONDS} s)"; exit 0; }
run_gtests > "$WS/run_tests.log" 2>&1
# test_run_machines spends its minutes waiting on SSH, roslaunch and the watchdog, so it runs beside the
# rostests, which mostly wait too (its JUnit file outside the package's results directory). Beside two gtests
# its SSH checks missed their 6 s and it failed: it needs the machine to answer.
machines_test="$WS/devel/lib/snake_ddqn/test_run_machines"
machines_rc=0
if [[ -x "$machines_test" ]]; then
  mkdir -p "$RESULTS/beside_run_tests"
  "$machines_test" --gtest_output="xml:$RESULTS/beside_run_tests/gtest-test_run_machines.xml" > "$WS/test_run_machines.log" 2>&1 &
  machines_pid=$!
fi
# run_tests_snake_ddqn_rostest, unlike run_tests, does not clear the results (the gtests' are in them).
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 run_tests_snake_ddqn_rostest -j1 >> "$WS/run_tests.log" 2>&1
run_rc=$?
if [[ -n "${machines_pid:-}" ]]; then
  wait "$machines_pid"
  machines_rc=$?
fi
grep -hE "^\[ *(FAILED) *\]|Failure|error:" "$WS"/test_*.log "$WS/run_tests.log" | head -200
if [[ $run_rc -ne 0 ]]; then
  echo "[test] catkin_make run_tests_snake_ddqn_rostest exited $run_rc (see $WS/run_tests.log)"
fi
mapfile -d '' extra < <(verdicts)
# A non-zero make with every result passing means a rostest target failed to build or run at all.
[[ $run_rc -ne 0 ]] && extra+=(--extra-failure "catkin_make run_tests_snake_ddqn_rostest exited $run_rc")
[[ $machines_rc -ne 0 ]] && ! grep -qs "<failure" "$RESULTS/beside_run_tests/gtest-test_run_machines.xml" &&
  extra+=(--extra-failure "test_run_machines exited $machines_rc (see $WS/test_run_machines.log)")
[[ -x "$machines_test" ]] || extra+=(--extra-failure "test_run_machines was not built")
echo "[test] took ${SECONDS} s"
/usr/bin/python3 "$REPO/scripts/count_test_results.py" "$RESULTS" "${extra[@]}"
