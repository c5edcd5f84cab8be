#!/usr/bin/env python3
"""Runs every command-line example FACT Studio documents, as a user would type it.

The examples are the `factstudio ...` lines in the sh code blocks of README.md and docs/*.md,
and each command's examples in `factstudio help COMMAND`. They run in a fresh folder that
holds what an installation ships as examples (scenes/ with its measured points, assets/),
with `factstudio` on PATH. Each must exit 0, or the code its line documents with a trailing
`# exit N`. A command documented in several places (the README and a command's help, say)
runs once.

usage: run_examples.py SOURCE_DIR BIN_DIR WORK_DIR [EXAMPLES_DIR]
  BIN_DIR       the folder holding the factstudio to run (build/app, or PREFIX/bin)
  EXAMPLES_DIR  the folder to copy scenes/ and assets/ from (default: SOURCE_DIR)
"""
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path


def documented(source: Path):
    """(file:line, command line, expected exit code) of each example in the Markdown files."""
    found = []
    for md in [source / "README.md"] + sorted((source / "docs").glob("*.md")):
        in_sh, pending, start = False, "", 0
        for number, line in enumerate(md.read_text().splitlines(), 1):
            if line.startswith("```"):
                in_sh = line.strip() in ("```sh", "```bash") and not in_sh
                continue
            if not in_sh:
                continue
            if pending:
                pending += " " + line.strip()
            elif line.startswith("factstudio "):
                pending, start = line.strip(), number
            else:
                continue
            if pending.endswith("\\"):
                pending = pending[:-1].rstrip()
                continue
            found.append((f"{md.relative_to(source)}:{start}",) + split_comment(pending))
            pending = ""
    return found


def split_comment(line: str):
    """The command without its trailing comment, and the exit code the comment gives."""
    m = re.search(r"\s+#\s(.*)$", line)
    if not m:
        return line, 0
    code = re.match(r"exit (\d)", m.group(1))
    return line[: m.start()], int(code.group(1)) if code else 0


def from_help(binary: str):
    listing = subprocess.run([binary, "help"], capture_output=True, text=True, check=True).stdout
    names = re.findall(r"^  ([a-z-]+)\s{2,}", listing.split("Commands:")[1].split("\n\n")[0], re.M)
    found = []
    for name in names:
        text = subprocess.run([binary, "help", name], capture_output=True, text=True, check=True).stdout
        examples = text.split("Examples:\n")[1].split("\nExit codes:")[0]
        for line in examples.splitlines():
            if line.startswith("  factstudio "):
                found.append((f"factstudio help {name}",) + split_comment(line.strip()))
    return found


def main():
    source, bin_dir, work = Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve(), Path(sys.argv[3]).resolve()
    examples = Path(sys.argv[4]).resolve() if len(sys.argv) > 4 else source
    binary = str(bin_dir / "factstudio")
    if work.exists():
        shutil.rmtree(work)
    shutil.copytree(examples / "scenes", work / "scenes")
    shutil.copytree(examples / "assets", work / "assets", ignore=shutil.ignore_patterns("*.scad", "build.sh"))
    # The watch example edits the user's own scene: a copy of Fig. 3's stands in for it.
    (work / "my-robot.yaml").write_text((work / "scenes/fig3-three-wires.yaml").read_text().replace("../assets/", "assets/"))
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}")
    env.pop("FACTSTUDIO_MODULE_DIR", None)
    env.pop("FACTSTUDIO_SHARE_DIR", None)
    failures, ran, seen = [], 0, set()
    for where, line, expected in documented(source) + from_help(binary):
        if (line, expected) in seen:
            continue
        seen.add((line, expected))
        command = line
        if line.startswith("factstudio watch "):
            # The studio loop runs until it is stopped; stopped by SIGTERM it exits 0.
            command = "timeout --preserve-status -s TERM 10 " + line
        started = time.monotonic()
        r = subprocess.run(["bash", "-c", command + " --quiet" if "watch" in line else command], cwd=work, env=env,
                           capture_output=True, text=True)
        ran += 1
        status = "ok" if r.returncode == expected else f"FAILED: exit {r.returncode}, expected {expected}"
        print(f"{where}: {line}: {status} ({time.monotonic() - started:.1f} s)")
        if r.returncode != expected:
            failures.append(where)
            sys.stdout.write(r.stderr[-2000:])
    print(f"{ran} examples, {len(failures)} failed")
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
