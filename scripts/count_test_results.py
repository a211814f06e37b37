#!/usr/bin/env python3
"""Counts test cases in the JUnit XML files that catkin's run_tests writes; prints 'N passed, N failed'.

Exit status 1 when any test failed, errored, or no test ran at all.
"""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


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
            if case.find("failure") is not None or case.find("error") is not None:
                failed += 1
                failures.append(f"{xml_file.name}: {name}")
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
