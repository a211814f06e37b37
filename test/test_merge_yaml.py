#!/usr/bin/env python3
"""scripts/merge_yaml.py, the merge of run.sh's --overrides files: key by key in order, a later value replacing an
earlier one, an empty value keeping it (as the C++ loaders' mergeYaml does), lists replaced whole, and a file that
is not a mapping refused by name with a non-zero exit. Run by test/test_python_checks.cpp."""
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

import yaml

MERGE = Path(__file__).resolve().parent.parent / "scripts" / "merge_yaml.py"


class MergeYaml(unittest.TestCase):
    def setUp(self):
        self.dir = Path(tempfile.mkdtemp(prefix="snake_ddqn_merge_yaml_"))

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def merge(self, *texts):
        paths = []
        for i, text in enumerate(texts):
            paths.append(self.dir / f"{i}.yaml")
            paths[-1].write_text(text)
        return subprocess.run(["/usr/bin/python3", str(MERGE)] + [str(p) for p in paths], capture_output=True,
                              text=True)

    def test_later_files_replace_key_by_key(self):
        r = self.merge("camera:\n  enabled: true\n  mount:\n    pitch: -20.0\ntask:\n  goal_sensing: camera\n",
                       "camera:\n  mount:\n    pitch: -10.0\n    height: 0.05\ntraining:\n  episodes: 3\n",
                       "task:\n  goal_sensing: simulator\n")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(yaml.safe_load(r.stdout), {
            "camera": {"enabled": True, "mount": {"pitch": -10.0, "height": 0.05}},
            "task": {"goal_sensing": "simulator"},
            "training": {"episodes": 3}})
        # The first file's order of keys, then the new ones.
        self.assertEqual(list(yaml.safe_load(r.stdout)), ["camera", "task", "training"])

    def test_an_empty_value_keeps_the_earlier_one_and_lists_are_replaced_whole(self):
        r = self.merge("task:\n  obstacles:\n    layout: random_static\n  seeds: [1, 2, 3]\n",
                       "task:\n  obstacles:\n  seeds: [4]\n", "")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(yaml.safe_load(r.stdout), {"task": {"obstacles": {"layout": "random_static"}, "seeds": [4]}})

    def test_a_file_that_is_not_a_mapping_is_refused_by_name(self):
        r = self.merge("task:\n  goal_sensing: camera\n", "- a list\n")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("1.yaml: expected a mapping of run sections at the top level", r.stderr)


if __name__ == "__main__":
    unittest.main()
