#!/usr/bin/env python3
"""scripts/count_test_results.py, the tests' summary that CI keeps: its counts, its exit status, and each failure's
message under the failed case's name (a rostest checker's result file as rosunit's own XMLTestRunner writes it,
a node's failure as rosunit's junitxml writes it, a gtest's in gtest's format). Run by
test/test_count_test_results_script.cpp with Debian's /usr/bin/python3 (rosunit)."""
import contextlib
import io
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

from rosunit import junitxml, xmlrunner

REPO = Path(__file__).resolve().parent.parent
SCRIPT = REPO / "scripts" / "count_test_results.py"

GTEST_XML = """<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="2" failures="1" disabled="0" errors="0" time="0.1" name="AllTests">
  <testsuite name="Suite" tests="2" failures="1" disabled="0" skipped="0" errors="0" time="0.1">
    <testcase name="Passes" status="run" result="completed" time="0" classname="Suite" />
    <testcase name="Fails" status="run" result="completed" time="0" classname="Suite">
      <failure message="test/x.cpp:12&#x0A;Expected equality of these values:&#x0A;  1&#x0A;  2" type=""><![CDATA[test/x.cpp:12
Expected equality of these values:
  1
  2]]></failure>
    </testcase>
  </testsuite>
</testsuites>
"""


class Checker(unittest.TestCase):
    """A rostest checker: one case passes, one fails with a long message (a launch's output)."""

    def test_passes(self):
        pass

    def test_fails(self):
        output = "".join("launch output line %d\n" % i for i in range(40))
        self.assertGreaterEqual(7, 8, output)


def run(results, *extra):
    r = subprocess.run([sys.executable, str(SCRIPT), str(results), *extra], capture_output=True, text=True)
    return r.returncode, r.stdout


class CountTestResults(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def write_checker(self, *names):
        stream = io.StringIO()
        with contextlib.redirect_stdout(io.StringIO()):  # its text report
            xmlrunner.XMLTestRunner(stream).run(unittest.TestSuite(Checker(name) for name in names))
        (self.dir / "rosunit-camera.xml").write_text(stream.getvalue())

    def test_all_passing(self):
        self.write_checker("test_passes")
        self.assertEqual(run(self.dir), (0, "1 passed, 0 failed\n"))

    def test_a_rostest_failure_is_named_with_its_assertion_and_where(self):
        self.write_checker("test_passes", "test_fails")
        code, out = run(self.dir)
        self.assertEqual(code, 1)
        lines = out.splitlines()
        self.assertEqual(lines[0], "FAILED: rosunit-camera.xml: __main__.Checker.test_fails")
        # The assertion and the first lines of its message, the middle left out, the traceback's last frame.
        self.assertEqual(lines[1], "    7 not greater than or equal to 8 : launch output line 0")
        self.assertEqual(lines[10], "    launch output line 9")
        self.assertRegex(lines[11], r"^    \.\.\. \(\d+ lines left out\)$")
        self.assertRegex(lines[12], r'^      File ".*test_count_test_results\.py", line \d+, in test_fails$')
        self.assertEqual(lines[13], "        self.assertGreaterEqual(7, 8, output)")
        self.assertEqual(lines[14], "1 passed, 1 failed")

    def test_a_node_that_failed_to_run_is_named_with_the_reason(self):
        result = junitxml.TestCaseResult("camera/test_ran")
        result.add_error(junitxml.TestError("error", "test [camera] did not generate test results"))
        (self.dir / "rostest-camera.xml").write_bytes(
            b'<testsuite tests="1" errors="1" failures="0">' + result.xml() + b"</testsuite>")
        code, out = run(self.dir)
        self.assertEqual(code, 1)
        self.assertEqual(out, "FAILED: rostest-camera.xml: .camera/test_ran\n"
                              "    test [camera] did not generate test results\n"
                              "0 passed, 1 failed\n")

    def test_a_gtest_failure_is_named_with_its_message_once(self):
        (self.dir / "gtest-test_x.xml").write_text(GTEST_XML)
        code, out = run(self.dir, "--extra-failure", "test_y exited 134")
        self.assertEqual(code, 1)
        self.assertEqual(out, "FAILED: gtest-test_x.xml: Suite.Fails\n"
                              "    test/x.cpp:12\n    Expected equality of these values:\n      1\n      2\n"
                              "FAILED: test_y exited 134\n"
                              "1 passed, 2 failed\n")

    def test_no_test_at_all_fails(self):
        self.assertEqual(run(self.dir), (1, "0 passed, 0 failed\n"))


if __name__ == "__main__":
    unittest.main(defaultTest="CountTestResults")
