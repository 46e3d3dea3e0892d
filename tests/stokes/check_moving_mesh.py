#!/usr/bin/python3
"""Checks of the Stokes moving-mesh (ALE) runs, from their statistics.csv.

  check_moving_mesh.py mode-rate RUN --mode N [--sigma S --eta E --radius R] [--from T] --tolerance X
      the decay rate of the free surface's mode N (a log-linear fit of |a_N(t)| for t >= T)
      against the small-amplitude Stokes theory of a drop in vacuum: in 2D
      lambda_N = N sigma / (2 eta R) (drop_modes.py), in 3D (--dimension 3, axisymmetric
      P_N mode) lambda_N = sigma N (N + 2)(2N + 1) / (2 eta R (2N^2 + 4N + 3)) (drop_modes_3d.py).
  check_moving_mesh.py rates COLUMN --min P RUN_COARSE RUN_MEDIUM RUN_FINE
      observed orders log2(e_coarse / e_medium), log2(e_medium / e_fine) of |COLUMN| at the
      last row (runs on meshes refined once each); the finer pair must reach P.
  check_moving_mesh.py approach RUN --target A --rate L --tolerance X
      the free surface's mode a(t) (column 'Surface mode cos') at the last row against
      A (1 - exp(-L t)), a mode driven from a circle towards A at the relaxation rate L.
  check_moving_mesh.py frame-order COLUMN --min P --max D RUN FIXED RUN_FINE FIXED_FINE
      the relative difference of COLUMN (last row) between a moving-frame run and its fixed
      twin, at dt and dt/2: the finer one at most D, and falling at order >= P in dt.
  check_moving_mesh.py same RUN OTHER COLUMN [COLUMN ...] --rtol X
      the last rows agree to X relative (RUN, OTHER: run directories or CSV files).
"""
import argparse
import csv
import math
import sys

import numpy as np


def table(run):
    with open(run if run.endswith(".csv") else f"{run}/statistics.csv") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


p = argparse.ArgumentParser()
p.add_argument("check", choices=["mode-rate", "rates", "approach", "frame-order", "same"])
p.add_argument("args", nargs="+")
p.add_argument("--mode", type=int)
p.add_argument("--dimension", type=int, default=2)
p.add_argument("--sigma", type=float, default=1)
p.add_argument("--eta", type=float, default=1)
p.add_argument("--radius", type=float, default=1)
p.add_argument("--from", dest="start", type=float, default=0.2)
p.add_argument("--tolerance", type=float)
p.add_argument("--min", type=float)
p.add_argument("--max", type=float)
p.add_argument("--rtol", type=float)
p.add_argument("--target", type=float)
p.add_argument("--rate", type=float)
a = p.parse_intermixed_args()

if a.check == "mode-rate":
    s = table(a.args[0])
    t, amp = s["Time"], np.abs(s["Surface mode cos"])
    use = t >= a.start
    rate = -np.polyfit(t[use], np.log(amp[use]), 1)[0]
    n = a.mode
    theory = (n * a.sigma / (2 * a.eta * a.radius) if a.dimension == 2 else
              a.sigma * n * (n + 2) * (2 * n + 1) / (2 * a.eta * a.radius * (2 * n * n + 4 * n + 3)))
    error = abs(rate / theory - 1)
    print(f"mode {a.mode}: decay rate {rate:.6g} (fit over t >= {a.start}, amplitude {amp[0]:.3g} -> {amp[-1]:.3g}), "
          f"{a.dimension}D theory {theory:.6g}: relative error {error:.3g} (allowed {a.tolerance})")
    ok = np.all(np.isfinite(amp)) and error <= a.tolerance
elif a.check == "approach":
    s = table(a.args[0])
    t, amp = s["Time"][-1], s["Surface mode cos"][-1]
    theory = a.target * (1 - math.exp(-a.rate * t))
    error = abs(amp / theory - 1)
    print(f"mode at t = {t:g}: {amp:.6g}, theory {a.target:g} (1 - exp(-{a.rate:g} t)) = {theory:.6g}: "
          f"relative error {error:.3g} (allowed {a.tolerance})")
    ok = math.isfinite(amp) and error <= a.tolerance
elif a.check == "frame-order":
    column, runs = a.args[0], a.args[1:5]
    x = [table(r)[column][-1] for r in runs]
    coarse, fine = abs(x[0] - x[1]) / abs(x[1]), abs(x[2] - x[3]) / abs(x[3])
    order = math.log2(coarse / fine)
    print(f"{column}: moving against fixed frame {coarse:.3g} at dt, {fine:.3g} at dt/2: order {order:.2f} "
          f"(required >= {a.min}, finer <= {a.max})")
    ok = order >= a.min and fine <= a.max
elif a.check == "rates":
    column, runs = a.args[0], a.args[1:]
    e = [abs(table(r)[column][-1]) for r in runs]
    orders = [math.log2(e[i] / e[i + 1]) for i in range(len(e) - 1)]
    print(f"{column} at the end: {', '.join(f'{x:.4g}' for x in e)}; orders {', '.join(f'{o:.3f}' for o in orders)} "
          f"(required >= {a.min} on the finest pair)")
    ok = orders[-1] >= a.min
else:
    s, o = table(a.args[0]), table(a.args[1])
    ok = True
    for c in a.args[2:]:
        x, y = s[c][-1], o[c][-1]
        d = abs(x - y) / max(abs(y), 1e-300)
        print(f"{c}: {x:.12g} against {y:.12g}, relative difference {d:.3g} (allowed {a.rtol})")
        ok = ok and d <= a.rtol
sys.exit(0 if ok else 1)
