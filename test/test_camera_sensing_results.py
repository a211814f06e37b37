#!/usr/bin/env python3
"""scripts/make_camera_table.py and scripts/camera_sensing_results.sh --faults: the camera-sensing table's figures
on hand-made evaluations (success per seed and their mean, steps, the out-of-view pairing with the heuristic), a
missing evaluation refused by name; and a fault override that reaches every evaluation: the heuristic with search
with its detections two actions late first sees the goal exactly two actions later than without (its search turns
are the same until then), its evaluations under the run's faults/<name>/. Run by test/test_python_checks.cpp with
Debian's /usr/bin/python3; the script runs SNAKE_DDQN_EVALUATE, the snake_evaluate of the test's build."""
import csv
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TABLE = REPO / "scripts" / "make_camera_table.py"
RESULTS = REPO / "scripts" / "camera_sensing_results.sh"

EPISODE_COLUMNS = ["terrain", "policy", "episode", "seed", "reached_goal", "failed", "steps", "reward"]
SENSING_COLUMNS = ["terrain", "policy", "episode", "seed", "seen_at_start", "first_seen_action", "actions_seen"]


def write_evaluation(directory, terrain, policy, episodes):
    """episodes: [(reached, steps, seen_at_start)], numbered from 1."""
    directory.mkdir(parents=True, exist_ok=True)
    with open(directory / f"{terrain}_episodes.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(EPISODE_COLUMNS)
        for i, (reached, steps, _) in enumerate(episodes, 1):
            w.writerow([terrain, policy, i, 100 + i, int(reached), 0, steps, 0.0])
    with open(directory / f"{terrain}_sensing.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(SENSING_COLUMNS)
        for i, (_, _, seen) in enumerate(episodes, 1):
            w.writerow([terrain, policy, i, 100 + i, int(seen), 0 if seen else 3, 5])


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


class CameraTable(unittest.TestCase):
    def setUp(self):
        self.run_dir = Path(tempfile.mkdtemp(prefix="snake_ddqn_camera_table_"))

    def tearDown(self):
        shutil.rmtree(self.run_dir, ignore_errors=True)

    def table(self):
        out_csv = self.run_dir / "camera_table.csv"
        r = subprocess.run([sys.executable, str(TABLE), "--run", str(self.run_dir), "--task", "paper", "--terrains",
                            "mud", "--out-csv", str(out_csv)], capture_output=True, text=True)
        return r, (read_csv(out_csv) if r.returncode == 0 else None)

    def test_the_figures_by_hand(self):
        # Four episodes; 2 and 4 start with the goal out of view.
        write_evaluation(self.run_dir / "seed_1/eval/checkpoint", "mud", "checkpoint",
                         [(True, 10, True), (True, 20, False), (False, 100, True), (True, 30, False)])
        write_evaluation(self.run_dir / "seed_2/eval/checkpoint", "mud", "checkpoint",
                         [(True, 12, True), (False, 100, False), (True, 14, True), (True, 40, False)])
        write_evaluation(self.run_dir / "baselines/eval/heuristic", "mud", "heuristic",
                         [(True, 11, True), (True, 25, False), (True, 13, True), (False, 100, False)])
        r, rows = self.table()
        self.assertEqual(r.returncode, 0, r.stderr)
        (row,) = rows
        # Seed 1 reached 3 of 4, seed 2 3 of 4; the steps of all six successes: (10 + 20 + 30 + 12 + 14 + 40) / 6.
        self.assertEqual(row["learned_success_per_seed"], "0.75 0.75")
        self.assertAlmostEqual(float(row["learned_success"]), 0.75)
        self.assertAlmostEqual(float(row["learned_steps"]), 126 / 6, places=4)
        self.assertAlmostEqual(float(row["heuristic_success"]), 0.75)
        self.assertAlmostEqual(float(row["heuristic_steps"]), (11 + 25 + 13) / 3, places=4)
        # Out of view at start: episodes 2 and 4; the heuristic reached only 2, and of the seeds only seed 1 did
        # there: one pair (20, 25).
        self.assertEqual((row["out_of_view_episodes"], row["out_of_view_pairs"]), ("2", "1"))
        self.assertAlmostEqual(float(row["out_of_view_ratio"]), 20 / 25, places=4)

    def test_a_missing_evaluation_is_named(self):
        write_evaluation(self.run_dir / "seed_1/eval/checkpoint", "mud", "checkpoint", [(True, 10, True)])
        (self.run_dir / "seed_2").mkdir()
        write_evaluation(self.run_dir / "baselines/eval/heuristic", "mud", "heuristic", [(True, 11, True)])
        r, _ = self.table()
        self.assertEqual(r.returncode, 1)
        self.assertIn("seed_2/eval/checkpoint/mud_episodes.csv", r.stderr)


class CameraFaults(unittest.TestCase):
    def setUp(self):
        self.run_dir = Path(tempfile.mkdtemp(prefix="snake_ddqn_camera_faults_"))
        (self.run_dir / "seed_1").mkdir()  # the heuristic needs no policy

    def tearDown(self):
        shutil.rmtree(self.run_dir, ignore_errors=True)

    def results(self, *extra):
        return subprocess.run(["bash", str(RESULTS), "--run", str(self.run_dir), "--policies", "heuristic",
                               "--terrains", "mud", "--episodes", "4", *extra], capture_output=True, text=True)

    def test_detections_two_actions_late_are_first_seen_two_actions_later(self):
        plain = self.results()
        self.assertEqual(plain.returncode, 0, plain.stdout + plain.stderr)
        self.assertIn("no table", plain.stdout)
        late = self.results("--faults", str(REPO / "config/camera_faults/latency_2.yaml"))
        self.assertEqual(late.returncode, 0, late.stdout + late.stderr)
        before = read_csv(self.run_dir / "baselines/eval/heuristic/mud_sensing.csv")
        after = read_csv(self.run_dir / "faults/latency_2/baselines/eval/heuristic/mud_sensing.csv")
        self.assertEqual(len(before), 4)
        self.assertEqual([a["seed"] for a in after], [b["seed"] for b in before])  # the same episodes
        for b, a in zip(before, after):
            self.assertEqual(int(a["first_seen_action"]), int(b["first_seen_action"]) + 2, (b, a))
            self.assertEqual(a["seen_at_start"], "0")  # a detection at reset arrives two actions later
        self.assertIn("1", [b["seen_at_start"] for b in before])  # the case of a goal in view at reset is met

    def test_a_missing_faults_file_is_refused(self):
        r = self.results("--faults", str(self.run_dir / "no_such.yaml"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("--faults", r.stderr)
        self.assertIn("expected a YAML file", r.stderr)
        self.assertFalse((self.run_dir / "faults").exists())


if __name__ == "__main__":
    unittest.main()
