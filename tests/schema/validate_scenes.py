#!/usr/bin/python3
"""Checks the JSON Schema of the scene format (docs/schema/scene.schema.json).

It must accept every shipped scene (scenes/, scenes/parametric/), every complete scene in
the docs and each fragment of one there, and each shipped scene must name the schema in
its first line for editors. It must reject each scene of a list of bad ones, every one of
which `factstudio` rejects too (exit 2), so the schema and the reader agree on them.

usage: validate_scenes.py SOURCE_DIR FACTSTUDIO
Uses Debian's python3-jsonschema (Draft 2020-12) and python3-yaml.
"""
import copy
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import jsonschema
import yaml

BASE = """name: bad
units: {length: mm, force: N}
materials: {steel: {E: 200 GPa, G: 80 GPa}}
"""
LEG = "  - {name: a, from: [0, 0, 0], to: [0, 0, 30], diameter: 0.5, material: steel}\n"

# Each bad scene: what is wrong with it, and its text.
BAD = [
    ("a misspelt top-level key", BASE + "constraint:\n" + LEG),
    ("no constraints", BASE),
    ("an unknown kind", BASE + "constraints:\n  - {name: a, kind: hose, from: [0, 0, 0], to: [0, 0, 30], diameter: 0.5, material: steel}\n"),
    ("an unknown length unit", BASE.replace("length: mm", "length: inch") + "constraints:\n" + LEG),
    ("a point of two numbers", BASE + "constraints:\n  - {name: a, from: [0, 0], to: [0, 0, 30], diameter: 0.5, material: steel}\n"),
    ("a constraint without a name", BASE + "constraints:\n  - {from: [0, 0, 0], to: [0, 0, 30], diameter: 0.5, material: steel}\n"),
    ("an unknown constraint field", BASE + "constraints:\n  - {name: a, from: [0, 0, 0], to: [0, 0, 30], diameter: 0.5, material: steel, colour: red}\n"),
    ("an unknown model", BASE + "model: big\nconstraints:\n" + LEG),
    ("a view named with a slash", BASE + "constraints:\n" + LEG + "views:\n  - {name: a/b}\n"),
    ("an unknown item to show", BASE + "constraints:\n" + LEG + "views:\n  - {name: v, show: [mesh]}\n"),
    ("an animation format", BASE + "constraints:\n" + LEG + "animations:\n  - {name: a, actuation: a, sweep: \"0:1\", format: avi}\n"),
    ("a material field", BASE.replace("G: 80 GPa", "Young: 80 GPa") + "constraints:\n" + LEG),
    ("a parameter's name", BASE + "parameters: {2R: 3}\nconstraints:\n" + LEG),
    ("a parameter that is a list", BASE + "parameters: {p: [1, 2, 3]}\nconstraints:\n" + LEG),
    ("a pattern both polar and linear", BASE + "constraints:\n  - {name: a, from: [0, 0, 0], to: [0, 0, 30], diameter: 0.5, material: steel,\n"
                                               "     pattern: {polar: {count: 2}, linear: {count: 2, step: [1, 0, 0]}}}\n"),
    ("a pattern of an unknown kind", BASE + "constraints:\n  - {name: a, from: [0, 0, 0], to: [0, 0, 30], diameter: 0.5, material: steel, pattern: {spiral: {count: 2}}}\n"),
    ("a polar pattern without a count", BASE + "constraints:\n  - {name: a, from: [0, 0, 0], to: [0, 0, 30], diameter: 0.5, material: steel, pattern: {polar: {axis: z}}}\n"),
    ("an override keyed by a name", BASE + "constraints:\n  - {name: a, from: [0, 0, 0], to: [0, 0, 30], diameter: 0.5, material: steel,\n"
                                           "     pattern: {polar: {count: 2}, overrides: {first: {diameter: 1}}}}\n"),
    ("a group of entries without a pattern", BASE + "constraints:\n  - {name: g, entries: [{name: a}]}\n"),
    ("defaults for an unknown kind", BASE + "defaults: {hose: {diameter: 1}}\nconstraints:\n" + LEG),
    ("a default for a constraint's end", BASE + "defaults: {wire: {from: [0, 0, 0]}}\nconstraints:\n" + LEG),
    ("an include that is not YAML", BASE + "include: parts/steel.json\nconstraints:\n" + LEG),
    ("a chamber field", BASE + "constraints:\n  - {name: a, kind: tca, from: [0, 0, 0], to: [0, 0, 30], diameter: 5, material: steel, chambers: {offset: 1, radius: 2}}\n"),
]


def main():
    source, binary = Path(sys.argv[1]), sys.argv[2]
    schemas = {p.name: json.loads(p.read_text()) for p in (source / "docs/schema").glob("*.schema.json")}
    schema = schemas["scene.schema.json"]
    jsonschema.Draft202012Validator.check_schema(schema)
    whole = jsonschema.Draft202012Validator(schema)
    fragment_schema = copy.deepcopy(schema)
    del fragment_schema["required"]
    fragment = jsonschema.Draft202012Validator(fragment_schema)
    failures = 0

    def check(validator, tree, what):
        nonlocal failures
        errors = sorted(validator.iter_errors(tree), key=lambda e: list(e.path))
        for e in errors[:3]:
            print(f"FAIL {what}: {'/'.join(map(str, e.path))}: {e.message}")
        failures += bool(errors)

    shipped = sorted((source / "scenes").glob("*.yaml")) + sorted((source / "scenes/parametric").glob("*.yaml"))
    for p in shipped:
        text = p.read_text()
        first = text.splitlines()[0]
        rel = Path("docs/schema/scene.schema.json")
        want = "# yaml-language-server: $schema=" + str(Path(*[".."] * len(p.parent.relative_to(source).parts)) / rel)
        if first != want:
            print(f"FAIL {p.relative_to(source)}: its first line is {first!r}, not {want!r}")
            failures += 1
        check(whole, yaml.safe_load(text), str(p.relative_to(source)))
    docs = 0
    for md in sorted((source / "docs").glob("*.md")):
        for block in re.findall(r"```yaml\n(.*?)```", md.read_text(), re.S):
            if "..." in block:
                continue  # a sketch with parts left out
            try:
                tree = yaml.safe_load(block)
            except yaml.YAMLError:
                continue
            if not isinstance(tree, dict) or md.name in ("synthesis.md", "regression.md"):
                continue  # not scene text (motions files; a baseline's tolerances and a CI job)
            complete = "name" in tree and "constraints" in tree
            check(whole if complete else fragment, tree, f"{md.name} block {block.splitlines()[0]!r}")
            docs += 1
    with tempfile.TemporaryDirectory() as tmp:
        for why, text in BAD:
            tree = yaml.safe_load(text)
            if whole.is_valid(tree):
                print(f"FAIL the schema accepts a scene with {why}")
                failures += 1
            path = Path(tmp) / "bad.yaml"
            path.write_text(text)
            r = subprocess.run([binary, "analyze", str(path), "-q"], capture_output=True, text=True)
            if r.returncode != 2:
                print(f"FAIL factstudio exits {r.returncode}, not 2, on a scene with {why}: {r.stderr.strip()[:200]}")
                failures += 1
    print(f"{len(shipped)} shipped scenes and {docs} documented ones accepted; {len(BAD)} bad ones rejected by the schema and by factstudio"
          if not failures else f"{failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
