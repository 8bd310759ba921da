#!/usr/bin/env python3
"""Summarises ctest JUnit reports: per report the tests that were skipped, each
with the reason its script gave (its "SKIP: ..." line), then one closing line
"suite: N passed, N failed, N skipped" over all reports.
Usage: skipped-tests.py NAME=REPORT.xml [NAME=REPORT.xml ...]"""
import sys
import xml.etree.ElementTree as ET


def reason(case):
    for line in (case.findtext("system-out") or "").splitlines():
        if line.startswith("SKIP: "):
            return line[len("SKIP: "):]
    skipped = case.find("skipped")
    return (skipped.get("message") if skipped is not None else None) or "no reason given"


def is_skipped(case):
    return case.find("skipped") is not None or case.get("status") in ("notrun", "skipped")


def is_failed(case):
    return case.find("failure") is not None or case.find("error") is not None or case.get("status") == "fail"


def main(arguments):
    totals = {"passed": 0, "failed": 0, "skipped": 0}
    for argument in arguments:
        name, _, path = argument.partition("=")
        try:
            cases = list(ET.parse(path).getroot().iter("testcase"))
        except (OSError, ET.ParseError) as error:
            print(f"=== {name} build: cannot read {path}: {error}")
            totals["failed"] += 1
            continue
        skipped = [c for c in cases if is_skipped(c)]
        failed = [c for c in cases if not is_skipped(c) and is_failed(c)]
        totals["skipped"] += len(skipped)
        totals["failed"] += len(failed)
        totals["passed"] += len(cases) - len(skipped) - len(failed)
        print(f"=== {name} build: {len(cases)} tests, skipped: {len(skipped) or 'none'}")
        for case in skipped:
            print(f"  {case.get('name')}: {reason(case)}")
    print(f"suite: {totals['passed']} passed, {totals['failed']} failed, {totals['skipped']} skipped")
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        print(__doc__.strip())
        sys.exit(2)
    sys.exit(main(sys.argv[1:]))
