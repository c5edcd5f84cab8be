#!/usr/bin/env python3
"""Checks that #include lines point one way: between the modules (fact <- geometry <-
render <- app) and between the folders of app/ (scene <- model <- output <- studies, watch
<- commands <- main.cpp; model <- web, the browser's solver). Each layer's allowed includes are read from its main header's
opening comment, the line that starts "// May include:", so the rule and its
documentation cannot drift apart.

    check_includes.py SOURCE_DIR            exit 1 and name each back-edge
    check_includes.py --planted SOURCE_DIR  plant a back-edge in a copy; exit 0 if it is caught
"""
import pathlib
import re
import shutil
import sys
import tempfile

# Each layer: (folder, its main header). A file belongs to the longest folder that holds it.
LAYERS = [
    ("fact", "fact/analysis.h"),
    ("geometry", "geometry/figure.h"),
    ("render", "render/ray_tracer.h"),
    ("app/scene", "app/scene/scene.h"),
    ("app/model", "app/model/motions.h"),
    ("app/output", "app/output/report.h"),
    ("app/studies", "app/studies/study.h"),
    ("app/watch", "app/watch/watch.h"),
    ("app/web", "app/web/live_robot.h"),
    ("app/commands", "app/commands/command.h"),
    ("app", "app/main.cpp"),
]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def layer_of(path):
    best = None
    for folder, _ in LAYERS:
        if path == folder or path.startswith(folder + "/"):
            if best is None or len(folder) > len(best):
                best = folder
    return best


def allowed_includes(root):
    """Layer -> the folders its files may include (its own always)."""
    allowed = {}
    for folder, header in LAYERS:
        text = (root / header).read_text(encoding="utf-8", errors="replace")
        found = re.search(r"^// May include: (.*)$", text, re.M)
        if not found:
            sys.exit(f"{header}: no '// May include:' line in its opening comment")
        names = [n.strip().rstrip("/.") for n in found.group(1).split(",") if n.strip()]
        allowed[folder] = {folder} | {n for n in names if n != "nothing else"}
    return allowed


def back_edges(root):
    allowed = allowed_includes(root)
    problems = []
    for folder, _ in LAYERS:
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in (".h", ".cpp", ".in") or not path.is_file():
                continue
            rel = path.relative_to(root).as_posix()
            if layer_of(rel) != folder:
                continue
            for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = layer_of(m.group(1))
                if target is not None and target not in allowed[folder]:
                    problems.append(f"{rel}:{number}: {folder}/ may not include {m.group(1)} ({target}/ is not among what {folder}/ may include)")
    return problems


def main(argv):
    planted = argv[1:2] == ["--planted"]
    root = pathlib.Path(argv[-1]).resolve()
    if not planted:
        problems = back_edges(root)
        for p in problems:
            print(p, file=sys.stderr)
        return 1 if problems else 0
    # The check must fail on a back-edge: plant one (the scene reader including a report)
    # in a copy of the tree and expect exactly that line to be named.
    with tempfile.TemporaryDirectory() as tmp:
        copy = pathlib.Path(tmp)
        for folder in ("fact", "geometry", "render", "app"):
            shutil.copytree(root / folder, copy / folder)
        if back_edges(copy):
            print("the unplanted copy already has back-edges", file=sys.stderr)
            return 1
        units = copy / "app/scene/units.h"
        units.write_text('#include "app/output/report.h"\n' + units.read_text())
        problems = back_edges(copy)
        expected = "app/scene/units.h:1: app/scene/ may not include app/output/report.h"
        if len(problems) != 1 or not problems[0].startswith(expected):
            print("planted back-edge not reported as expected:", problems, file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
