"""Fig. 10's leg 1 pressurised from 0 to 9.3 psi: the linear FACT model against the large-
deflection rods, as a lab script. Writes fig10_pressure_sweep.png beside the working
directory's files and prints the table.

    python3 examples/fig10_pressure_sweep.py [SCENE]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import factstudio

here = os.path.dirname(os.path.abspath(__file__))
scene = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "scenes", "fig10-tca-robot.yaml")
robot = factstudio.load(scene)
L = robot.units["length"]

pressures = np.linspace(0.0, 9.3, 13)
rows = []
for p in pressures:
    linear = robot.solve(pressures={"leg1": p}, model="linear")
    large = robot.solve(pressures={"leg1": p}, model="large")  # warm from the last pressure
    rows.append((p, linear.dtheta, large.dtheta, linear.translation[0], large.translation[0]))
rows = np.array(rows)

print(f"{'psi':>6} {'dtheta lin':>11} {'dtheta large':>13} {'X lin (' + L + ')':>12} {'X large (' + L + ')':>14}")
for r in rows:
    print(f"{r[0]:6.2f} {r[1]:11.5f} {r[2]:13.5f} {r[3]:12.5f} {r[4]:14.5f}")

fig, ax = plt.subplots(1, 2, figsize=(8, 3.2), constrained_layout=True)
ax[0].plot(rows[:, 0], rows[:, 1], "o-", label="linear (FACT)")
ax[0].plot(rows[:, 0], rows[:, 2], "s-", label="large deflection")
ax[0].set_xlabel("leg 1 pressure (psi)")
ax[0].set_ylabel("rotation (rad)")
ax[0].legend()
ax[1].plot(rows[:, 0], rows[:, 3], "o-", rows[:, 0], rows[:, 4], "s-")
ax[1].set_xlabel("leg 1 pressure (psi)")
ax[1].set_ylabel(f"X' translation ({L})")
fig.savefig("fig10_pressure_sweep.png", dpi=120)
print("wrote fig10_pressure_sweep.png")
