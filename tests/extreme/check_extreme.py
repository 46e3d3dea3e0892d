#!/usr/bin/env python3
"""Checks of the stress suite tests/extreme (verification.md §E6), run in a run's output directory.

  check_extreme.py energy-descent [--converged]
      spring lattice: convergence.csv's energy never increases (beyond 1e-14 relative) and is
      finite; --converged: the last stage converged (statistics)
  check_extreme.py vertex-valid --min-t1 N
      vertex model: every statistic finite, at least N T1 transitions, the torque identity at
      every step (max torque residual <= 1e-12)
  check_extreme.py finite-data
      no NaN or infinity in any data file of the directory (statistics, CSV, VTP/VTU frames)
"""
import csv
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402


def fail(message):
    print("FAIL", message)
    sys.exit(1)


def energy_descent(converged):
    rows = list(csv.DictReader(open("convergence.csv")))
    energy = [float(r["energy"]) for r in rows]
    if not all(math.isfinite(e) for e in energy):
        fail("a non-finite energy in convergence.csv")
    rises = [(i, energy[i - 1], energy[i]) for i in range(1, len(energy))
             if energy[i] > energy[i - 1] + 1e-14 * abs(energy[i - 1])]
    if rises:
        fail(f"the energy rose {len(rises)} times, first at iteration {rises[0][0]}: {rises[0][1]} -> {rises[0][2]}")
    print(f"ok   energy non-increasing over {len(energy) - 1} iterations: {energy[0]:.6g} -> {energy[-1]:.6g}")
    if converged:
        s = read_statistics("statistics")
        if s["converged"][-1] != 1:
            fail("the last stage did not converge")
        print(f"ok   converged, max force {s['max force'][-1]:.3g}")


def vertex_valid(min_t1):
    s = read_statistics("statistics")
    bad = [k for k, v in s.items() if not all(math.isfinite(x) for x in v)]
    if bad:
        fail(f"non-finite statistics: {', '.join(bad)}")
    t1, torque = s["T1 total"][-1], s["max torque residual"].max()
    if t1 < min_t1:
        fail(f"only {t1:g} T1 transitions (at least {min_t1} expected)")
    if torque > 1e-12:
        fail(f"torque identity off by {torque:.3g}")
    print(f"ok   {len(s['time'])} frames finite, {t1:g} T1 transitions, torque residual <= {torque:.3g}")


def finite_data():
    token = re.compile(r"(?<![A-Za-z])(nan|[-+]?inf(inity)?)(?![A-Za-z])", re.IGNORECASE)
    files = [f for pattern in ("statistics", "*.csv", "**/*.vtp", "**/*.vtu", "**/*.pvd")
             for f in glob.glob(pattern, recursive=True)]
    for f in files:
        with open(f, errors="replace") as handle:
            for n, line in enumerate(handle, 1):
                if token.search(line):
                    fail(f"{f}:{n}: {line.strip()[:120]}")
    print(f"ok   no NaN or infinity in {len(files)} data files")


def main():
    kind = sys.argv[1]
    if kind == "energy-descent":
        energy_descent("--converged" in sys.argv[2:])
    elif kind == "vertex-valid":
        vertex_valid(float(sys.argv[sys.argv.index("--min-t1") + 1]))
    elif kind == "finite-data":
        finite_data()
    else:
        fail(f"unknown check {kind}")


if __name__ == "__main__":
    main()
