"""A plain scipy solver of Fig. 10's rods, as a lab would write one for the benchmark:
each leg an extensible, unshearable Kirchhoff rod (fact/rod.h's equations) integrated by
scipy's solve_ivp, shot from its clamped base, the three legs and the stage's pose solved
together by scipy.optimize.root (finite-difference Jacobian). The robot and the load are
read from the model description (`factstudio export`): leg 1's three chambers alike at
9.3 psi, the blocked force the scene's calibration gives on the large model.

It prints its pose beside FACT Studio's and the time of a solve from rest by each, in one
run: scipy here, FACT Studio's from bench/large_deflection_bench (BM_Fig10_LargeFromRest/24,
the same load).
    PYTHONPATH=build/python python3 bench/scipy_peer.py
"""
import json
import os
import subprocess
import tempfile
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import root
from scipy.spatial.transform import Rotation

import factstudio

root_dir = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
scene = os.path.join(root_dir, "scenes", "fig10-tca-robot.yaml")
with tempfile.TemporaryDirectory() as tmp:
    subprocess.run([os.path.join(root_dir, "build", "app", "factstudio"), "export", scene, "-o", os.path.join(tmp, "m.json"), "-q"], check=True)
    model = json.load(open(os.path.join(tmp, "m.json")))
legs = model["constraints"]
large = factstudio.load(scene).analyze(model="large").motion("leg1 at 9.3 psi").large
LBF = 4.4482216152605
F = sum(large.report["load"]["chamber_forces"]) * LBF  # N, leg 1's chambers together, along its axis
assert all(abs(np.dot(np.array(l["to"]) - l["from"], [1, 0, 0])) < 1e-15 for l in legs)  # vertical legs: material frame = world


def shoot(leg, n, m0, axial, tol):
    """Integrates one leg from its base with base force n (constant: no distributed load) and
    moment m0; returns the tip position, frame, force and moment."""
    s = leg["section"]
    K = np.array([s["EI1"], s["EI2"], s["GJ"]])
    L = np.linalg.norm(np.array(leg["to"]) - leg["from"])

    def rate(_, y):
        R = y[3:12].reshape(3, 3)
        m = y[12:15]
        d3 = R[:, 2]
        eps = (d3 @ n + axial) / s["EA"]
        u = (R.T @ m) / K
        dp = (1 + eps) * d3
        dR = R @ np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
        return np.concatenate([dp, dR.ravel(), -np.cross(dp, n)])

    y0 = np.concatenate([leg["from"], np.eye(3).ravel(), m0])
    y = solve_ivp(rate, (0, L), y0, method="RK45", rtol=tol, atol=tol * 1e-3).y[:, -1]
    return y[:3], y[3:12].reshape(3, 3), y[12:15]


def residual(x, tol):
    w, t = x[18:21], x[21:24]
    Rs = Rotation.from_rotvec(w).as_matrix()
    r, force, moment = [], np.zeros(3), np.zeros(3)
    for i, leg in enumerate(legs):
        n, m0 = x[6 * i : 6 * i + 3], x[6 * i + 3 : 6 * i + 6]
        p, R, m = shoot(leg, n, m0, F if i == 0 else 0.0, tol)
        E = R.T @ Rs
        r += list(p - (Rs @ leg["to"] + t)) + [0.5 * (E[2, 1] - E[1, 2]), 0.5 * (E[0, 2] - E[2, 0]), 0.5 * (E[1, 0] - E[0, 1])]
        force -= n
        moment -= m + np.cross(p, n)
    return np.array(r + list(force) + list(moment * 10))


def solve(tol=1e-9):
    return root(residual, np.zeros(24), args=(tol,), method="hybr", options={"xtol": 1e-12})


t0 = time.perf_counter()
sol = solve()
scipy_s = time.perf_counter() - t0
w, t = sol.x[18:21], sol.x[21:24] / 0.0254
bench = json.loads(subprocess.run([os.path.join(root_dir, "build", "bench", "large_deflection_bench"), "--benchmark_filter=BM_Fig10_LargeFromRest/24$",
                                   "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout)
ours_s = bench["benchmarks"][0]["real_time"] * {"ms": 1e-3, "us": 1e-6, "ns": 1e-9}[bench["benchmarks"][0]["time_unit"]]
print(f"scipy: converged {sol.success} in {sol.nfev} residuals, rotation {np.linalg.norm(w):.6f} rad, stage moved {np.round(t, 6)} in")
print(f"FACT Studio: rotation {np.linalg.norm(np.array(large.report['pose']['rotation_vector'])):.6f} rad, stage moved {np.round(large.pose[:3, 3], 6)} in")
print(f"they differ by {abs(np.linalg.norm(w) - np.linalg.norm(large.report['pose']['rotation_vector'])):.1e} rad and {np.abs(t - large.pose[:3, 3]).max():.1e} in"
      " (RK4 on 24 segments against RK45 at 1e-9)")
print(f"a solve from rest: scipy {scipy_s * 1e3:.1f} ms, FACT Studio {ours_s * 1e3:.3f} ms: {scipy_s / ours_s:.0f}x")
