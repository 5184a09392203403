#!/usr/bin/env python3
"""No doctest TEST_CASE name under tests/ holds a ';'.

doctest_discover_tests hands CTest the names as a CMake list, so a ';' splits one test case into two
CTest tests whose --test-case filters match no case: both run nothing and pass. This check fails on
any such name, so a test can only pass by running.

Usage: test_names.py --source-dir SOURCE
"""
import argparse
import pathlib
import re
import sys


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source-dir", required=True)
    args = parser.parse_args()
    pattern = re.compile(r'TEST_CASE\(\s*"((?:[^"\\]|\\.)*)"')
    bad, seen = [], 0
    for source in sorted((pathlib.Path(args.source_dir) / "tests").rglob("*.cpp")):
        for match in pattern.finditer(source.read_text(encoding="utf-8", errors="replace")):
            seen += 1
            if ";" in match.group(1):
                bad.append(f"{source}: TEST_CASE(\"{match.group(1)}\") holds ';', which splits it into CTest tests that run nothing")
    for line in bad:
        print(line)
    if seen == 0:
        print(f"no TEST_CASE found under {args.source_dir}/tests: not this project's tree")
        return 1
    print(f"{seen} test case names, {len(bad)} with ';'")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
