"""The Python package's speed against the C++ it binds, in one run:
- slider steps of Fig. 10 (leg 1's chambers alike, 1 % of the range a step, up and back, 1,000
  solves) from a Python loop over Scene.solve, against bench/live_bench.cpp on the same steps;
- a 2,000-sample tolerance study (the legs' diameters within 0.01 in) from Python, against
  `factstudio tolerance` on the same study, both on every core.
Ratios above 1 mean Python is as fast.
    PYTHONPATH=build/python python3 bench/python_bench.py
"""
import json
import os
import subprocess
import tempfile
import time

import factstudio

root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
bin_ = os.path.join(root, "build", "app", "factstudio")
scene = os.path.join(root, "scenes", "fig10-tca-robot.yaml")

# The steps: 2 psi up by 0.093 psi to 6.65 psi and back, ten times over.
one = [2.0 + 0.093 * k for k in list(range(50)) + list(range(50, 0, -1))]
pressures = one * 10
robot = factstudio.load(scene)
robot.solve(pressures={"leg1": 2.0})
t0 = time.perf_counter()
for p in pressures:
    robot.solve(pressures={"leg1": p})
py_ms = (time.perf_counter() - t0) * 1e3 / len(pressures)

with tempfile.TemporaryDirectory() as tmp:
    model = os.path.join(tmp, "fig10.json")
    subprocess.run([bin_, "export", scene, "-o", model, "-q"], check=True)
    steps = os.path.join(tmp, "steps.json")
    json.dump({"model": "large", "values": [[2.0] * 3 + [0.0] * 6] + [[p] * 3 + [0.0] * 6 for p in pressures]}, open(steps, "w"))
    native = json.loads(subprocess.run([os.path.join(root, "build", "bench", "live_bench"), model, steps], check=True, capture_output=True, text=True).stdout)

tol = ["constraints[*].diameter=±0.01 in"]
t0 = time.perf_counter()
subprocess.run([bin_, "tolerance", scene, "--tolerance", tol[0], "--samples", "2000", "--json", "-q"], check=True, capture_output=True)
cli_s = time.perf_counter() - t0
t0 = time.perf_counter()
factstudio.tolerance(scene, tol, samples=2000)
py_s = time.perf_counter() - t0

print(f"# {os.cpu_count()} CPUs")
print(f"Fig. 10 slider steps ({len(pressures)}):  C++ {native['ms_per_step']:.3f} ms   Python {py_ms:.3f} ms   Python/C++ rate {native['ms_per_step'] / py_ms:.2f}")
print(f"tolerance, 2,000 samples:      CLI {cli_s:.2f} s   Python {py_s:.2f} s   Python/CLI rate {cli_s / py_s:.2f}")
