#!/usr/bin/env python3
"""Counts test cases in the JUnit XML files that catkin's run_tests writes; prints 'N passed, N failed'.

Each failed case is named with the first lines of its message (the assertion and what it printed), so that a
log that keeps only this summary, such as CI's, still says why.
Exit status 1 when any test failed, errored, or no test ran at all.
"""
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path


FIRST_LINES, LAST_LINES = 10, 2  # of a long failure's text: the assertion first, a traceback's last frame last
MESSAGE_LINE_CHARS = 300


def failure_text(element) -> str:
    """A <failure> or <error>'s text, indented, its middle left out when long: its text (rosunit's junitxml
    wraps it in a CDATA marker that ElementTree escaped, so the marker is text here), else its message
    attribute (gtest writes both)."""
    text = (element.text or "").strip()
    if text.startswith("<![CDATA[") and text.endswith("]]>"):
        text = text[len("<![CDATA["):-len("]]>")]
    if not text.strip():
        text = element.get("message", "")
    # Without the empty lines and Python's ^^^ markers under a traceback's code.
    lines = [line[:MESSAGE_LINE_CHARS] for line in text.splitlines() if line.strip(" ^~")]
    if len(lines) > FIRST_LINES + LAST_LINES + 1:
        left_out = len(lines) - FIRST_LINES - LAST_LINES
        lines = lines[:FIRST_LINES] + [f"... ({left_out} lines left out)"] + lines[-LAST_LINES:]
    return textwrap.indent("\n".join(lines), "    ")


def count(results_dir: Path):
    passed, failed, skipped, failures = 0, 0, 0, []
    for xml_file in sorted(results_dir.rglob("*.xml")):
        try:
            root = ET.parse(xml_file).getroot()
        except ET.ParseError as error:
            failed += 1
            failures.append(f"{xml_file.name}: unreadable result file ({error})")
            continue
        for case in root.iter("testcase"):
            name = f"{case.get('classname', '')}.{case.get('name', '')}"
            problem = case.find("failure")
            if problem is None:
                problem = case.find("error")
            if problem is not None:
                failed += 1
                detail = failure_text(problem)
                failures.append(f"{xml_file.name}: {name}" + ("\n" + detail if detail else ""))
            elif case.find("skipped") is not None or case.get("status") == "notrun":
                skipped += 1
            else:
                passed += 1
    return passed, failed, skipped, failures


def main() -> int:
    args = sys.argv[1:]
    extra = []
    while "--extra-failure" in args:
        i = args.index("--extra-failure")
        extra.append(args[i + 1])
        del args[i:i + 2]
    passed, failed, skipped, failures = count(Path(args[0]))
    failed += len(extra)
    failures += extra
    for failure in failures:
        print(f"FAILED: {failure}")
    line = f"{passed} passed, {failed} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(line)
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
