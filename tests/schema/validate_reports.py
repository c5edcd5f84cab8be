#!/usr/bin/python3
"""Checks FACT Studio's JSON reports against the JSON Schemas in docs/schema/.

Every paper scene's `analyze --json`, by the linear and the large-deflection model; a
`loads` and a `loads --pressures` report; a `points-twist` report from Table 3's points; `tolerance` reports
by both models and `fit` reports with and without an unidentifiable parameter.
Then the check is shown to fail: a report with a required field removed, or with a
mistyped one, must not validate.

usage: validate_reports.py SOURCE_DIR FACTSTUDIO
Uses Debian's python3-jsonschema (Draft 2020-12).
"""
import copy
import json
import subprocess
import sys
from pathlib import Path

import jsonschema


def main():
    source, binary = Path(sys.argv[1]), sys.argv[2]
    schemas = {p.name: json.loads(p.read_text()) for p in (source / "docs/schema").glob("*.schema.json")}
    store = {s["$id"]: s for s in schemas.values()}
    for s in schemas.values():
        jsonschema.Draft202012Validator.check_schema(s)

    def validator(name):
        s = schemas[name]
        return jsonschema.Draft202012Validator(s, resolver=jsonschema.RefResolver.from_schema(s, store=store))

    def report(*args):
        r = subprocess.run([binary, *args, "--json"], cwd=source, capture_output=True, text=True)
        if r.returncode not in (0, 1):
            sys.exit(f"factstudio {' '.join(args)}: exit {r.returncode}: {r.stderr}")
        return json.loads(r.stdout)

    checked, failures = 0, 0

    def check(name, j, what):
        nonlocal checked, failures
        errors = sorted(validator(name).iter_errors(j), key=lambda e: list(e.path))
        checked += 1
        for e in errors[:5]:
            print(f"{what}: {'/'.join(map(str, e.path))}: {e.message[:300]}")
        failures += bool(errors)
        return not errors

    scenes = sorted((source / "scenes").glob("*.yaml"))
    analyses = []
    for scene in scenes:
        for model in ("linear", "large"):
            j = report("analyze", str(scene.relative_to(source)), "--model", model)
            analyses.append(j)
            check("analysis.schema.json", j, f"analyze {scene.name} --model {model}")
    check("loads.schema.json", report("loads", "scenes/fig3-three-wires.yaml", "--twist", "0 0 0 0 0 1"), "loads fig3")
    check("loads.schema.json", report("loads", "scenes/fig10-tca-robot.yaml", "--twist", "0 0 0 0 0 0.01", "--pressures"), "loads fig10 --pressures")
    check("points-twist.schema.json", report("points-twist", "--before", "scenes/measured/table3-0psi.csv", "--after",
                                             "scenes/measured/table3-9.3psi.csv", "--plane", "y=0", "--reference", "0,0,4.88"), "points-twist")
    tolerance = report("tolerance", "scenes/fig10-tca-robot.yaml", "--model", "linear", "--tolerance", "constraints[*].from=±0.02 in",
                       "--tolerance", "constraints[*].chambers.force_scale=±5%", "--samples", "50", "--quiet")
    check("tolerance.schema.json", tolerance, "tolerance fig10")
    check("tolerance.schema.json", report("tolerance", "scenes/fig10-tca-robot.yaml", "--model", "large", "--tolerance", "calibration=±10%",
                                          "--samples", "8", "--quiet"), "tolerance fig10 --model large")
    fit = report("fit", "scenes/fig10-tca-robot.yaml", "--model", "linear", "--measured", "FEA 5 psi (Table 3)", "--measured", "FEA 9.3 psi (Table 3)",
                 "--free", "constraints[0].from[0]", "--free", "materials.silicone.E")
    check("fit.schema.json", fit, "fit fig10")
    check("fit.schema.json", report("fit", "scenes/fig10-tca-robot.yaml", "--model", "linear", "--measured", "FEA 5 psi (Table 3)", "--free",
                                    "materials.silicone.E", "--free", "calibration", "--quiet"), "fit fig10, not identifiable")
    print(f"{checked} reports checked against docs/schema/, {failures} did not validate")

    # The schemas can fail: broken copies of a real report must be refused.
    broken = []
    for change in ("drop schema_version", "drop motions", "motion kind", "K_TW row", "unknown field", "pressure unit"):
        j = copy.deepcopy(analyses[0])
        if change == "drop schema_version":
            del j["schema_version"]
        elif change == "drop motions":
            del j["motions"]
        elif change == "motion kind":
            j["motions"][0]["kind"] = "wobble"
        elif change == "K_TW row":
            j["stiffness"]["K_TW"][2] = j["stiffness"]["K_TW"][2][:5]
        elif change == "unknown field":
            j["colour"] = "red"
        else:
            j["units"]["pressure"] = "N/mm^2"
        if not any(True for _ in validator("analysis.schema.json").iter_errors(j)):
            broken.append(change)
    # And the study reports' schemas refuse a number where the fit has none, and a missing statistic.
    j = copy.deepcopy(fit)
    j["parameters"][0]["identifiable"] = False
    if not any(True for _ in validator("fit.schema.json").iter_errors(j)):
        broken.append("fit: a value for an unidentifiable parameter")
    j = copy.deepcopy(tolerance)
    del j["motions"][0]["quantities"][0]["predicted_sd"]
    if not any(True for _ in validator("tolerance.schema.json").iter_errors(j)):
        broken.append("tolerance: no first-order sd")
    if broken:
        print("the schema accepts broken reports: " + ", ".join(broken))
    return 1 if failures or broken or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
