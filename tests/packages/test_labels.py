#!/usr/bin/env python3
"""Every CTest test of a build has exactly one label, the name of the folder under tests/ whose
CMakeLists.txt registered it (tests/gui's tests are `ctest -L gui`, and so on).

The registering folder comes from `ctest --show-only=json-v1`: for add_test, the first
tests/<folder>/.../CMakeLists.txt on the test's backtrace; for tests that doctest_discover_tests adds
at ctest time (no backtrace), the test's working directory, which doctest_discover_tests sets to the
binary directory of the CMakeLists.txt that called it.

Usage: test_labels.py --ctest CTEST --build-dir BUILD --source-dir SOURCE --self NAME
(NAME: this test's own name, which must be in the list: an empty or foreign list fails.)
"""
import argparse
import json
import pathlib
import subprocess
import sys


def folder_under(directory, root):
    """The first component of directory below root, "" for root itself, None if outside."""
    try:
        parts = pathlib.PurePosixPath(directory).relative_to(root).parts
    except ValueError:
        return None
    return parts[0] if parts else ""


def registering_folder(test, graph, tests_source, tests_binary):
    """(folder, how it was found) for one test of the json-v1 list; folder None if unknown."""
    node = graph["nodes"][test["backtrace"]] if "backtrace" in test else None
    while node is not None:
        path = graph["files"][node["file"]]
        if pathlib.PurePosixPath(path).name == "CMakeLists.txt":
            return folder_under(pathlib.PurePosixPath(path).parent, tests_source), path
        node = graph["nodes"][node["parent"]] if "parent" in node else None
    workdir = next((p["value"] for p in test.get("properties", []) if p["name"] == "WORKING_DIRECTORY"), None)
    if workdir is None:
        return None, "no backtrace and no working directory"
    return folder_under(workdir, tests_binary), "working directory " + workdir


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ctest", required=True)
    parser.add_argument("--build-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--self", required=True)
    args = parser.parse_args()
    tests_source = pathlib.PurePosixPath(args.source_dir) / "tests"
    tests_binary = pathlib.PurePosixPath(args.build_dir) / "tests"

    listed = subprocess.run([args.ctest, "--show-only=json-v1"], cwd=args.build_dir, capture_output=True, text=True)
    if listed.returncode != 0:
        print(f"ctest --show-only=json-v1 failed ({listed.returncode}):\n{listed.stderr}")
        return 1
    data = json.loads(listed.stdout)
    tests = data["tests"]
    if not any(t["name"] == args.self for t in tests):
        print(f"'{args.self}' is not among the {len(tests)} tests of {args.build_dir}: not this build's list")
        return 1

    wrong = []
    placeholders = 0
    for test in tests:
        name = test["name"]
        labels = next((p["value"] for p in test.get("properties", []) if p["name"] == "LABELS"), [])
        if "_NOT_BUILT-" in name and not labels:
            placeholders += 1  # doctest's stand-in for an executable not built; it fails by itself
            continue
        folder, found_by = registering_folder(test, data["backtraceGraph"], tests_source, tests_binary)
        if folder is None:
            wrong.append(f"{name}: registered outside tests/ ({found_by}), labels {labels}")
        elif folder == "":
            wrong.append(f"{name}: registered by tests/CMakeLists.txt itself, not a folder's ({found_by})")
        elif labels != [folder]:
            wrong.append(f"{name}: labels {labels}, but registered by tests/{folder} ({found_by})")
    for line in wrong[:40]:
        print(line)
    if len(wrong) > 40:
        print(f"... and {len(wrong) - 40} more")
    if placeholders:
        print(f"({placeholders} placeholder(s) of unbuilt doctest executables not checked)")
    print(f"{len(tests) - placeholders - len(wrong)} of {len(tests) - placeholders} tests labelled with their folder")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
