#!/usr/bin/env python3
"""Fails on a Catch test name that CTest cannot run as itself.

catch_discover_tests registers every test case by its name in a CMake list, which a ';'
splits and a leading '--' turns into an option: such a test is registered under part of
its name, matches nothing, and passes without running. Usage: check_test_names.py SOURCE_DIR
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1]) / "tests"
bad = []
for path in sorted(root.rglob("*.cpp")):
    text = path.read_text(encoding="utf-8")
    for m in re.finditer(r'TEST_CASE\(\s*"((?:[^"\\]|\\.)*)"', text):
        name = m.group(1)
        if ";" in name or name.startswith("--"):
            line = text.count("\n", 0, m.start()) + 1
            bad.append(f"{path.relative_to(root.parent)}:{line}: {name}")
for b in bad:
    print(b)
if bad:
    print(f"{len(bad)} test names CTest would split or read as an option: use ',' for ';', and do not start with '--'")
sys.exit(1 if bad else 0)
