#!/usr/bin/env python3
"""Which failed tests of a sanitizer run failed only because LeakSanitizer's own tracer crashed.

Usage: tracer_crashes.py JUNIT.xml   (ctest --output-junit)

LSan checks for leaks at exit by stopping every thread from a tracer thread; now and then the
tracer itself dies with SIGSEGV while it suspends a thread of the GL driver ("Tracer caught signal
11 ... LeakSanitizer has encountered a fatal error"), after the test has passed and printed
doctest's "Status: SUCCESS!". That is no finding about our code, and no leak report was made.

Prints the names of the failed tests whose output shows exactly that (one a line) and exits 0 if
every failed test is such a case, 1 if any failure is anything else (then nothing may be retried),
2 on bad input. scripts/test-sanitize.sh reruns the printed tests once.
"""
import sys
import xml.etree.ElementTree as ET

TRACER = "Tracer caught signal"
FATAL = "LeakSanitizer has encountered a fatal error"
PASSED = "[doctest] Status: SUCCESS!"
REPORTS = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer: detected", "runtime error:")


def tracer_only(output: str) -> bool:
    return (TRACER in output and FATAL in output and PASSED in output
            and not any(r in output for r in REPORTS))


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        root = ET.parse(sys.argv[1]).getroot()
    except (OSError, ET.ParseError) as e:
        print(f"tracer_crashes.py: {sys.argv[1]}: {e}", file=sys.stderr)
        return 2
    names, other = [], 0
    for case in root.iter("testcase"):
        if case.get("status") not in ("fail", "failed") and case.find("failure") is None:
            continue
        out = "".join(t.text or "" for t in case.iter("system-out"))
        if tracer_only(out):
            names.append(case.get("name", ""))
        else:
            other += 1
    for n in names:
        print(n)
    return 0 if names and other == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
