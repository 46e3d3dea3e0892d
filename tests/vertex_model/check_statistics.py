#!/usr/bin/python3
"""Checks on a vertex-model statistics file (run in the output directory).

  check_statistics.py decay-rate COLUMN EXPECTED RELTOL [T_MIN T_MAX]
      least-squares slope of ln(COLUMN) over time equals -EXPECTED
  check_statistics.py max COLUMN BOUND
      every value of COLUMN is <= BOUND
  check_statistics.py rotation-rate RELTOL
      Omega_z = (3/2)(Nc/Nv) F Phi / (xi R) at every row (torque identity with
      |X| = R and sum_m (R^2 I - X X^T) ~ (2/3) Nv R^2 I; Phi = rotational order),
      with Nc, Nv, F, xi, R passed as NC NV F XI R after RELTOL
Several checks can be chained with "--": check_statistics.py max A 1 -- max B 2
"""
import os
import sys
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402


def main(argv):
    s = read_statistics()
    kind = argv[1]
    if kind == "decay-rate":
        col, expected, tol = argv[2], float(argv[3]), float(argv[4])
        t, y = s["time"], s[col]
        lo, hi = (float(argv[5]), float(argv[6])) if len(argv) > 6 else (t.min(), t.max())
        m = (t >= lo) & (t <= hi) & (y > 0)
        slope = np.polyfit(t[m], np.log(y[m]), 1)[0]
        ok = abs(-slope / expected - 1) <= tol
        print(f"decay rate of '{col}': measured {-slope:.6g}, theory {expected:.6g} (tolerance {tol:.2%})")
    elif kind == "max":
        col, bound = argv[2], float(argv[3])
        worst = np.nanmax(s[col])
        ok = worst <= bound
        print(f"max of '{col}': {worst:.3g} (bound {bound:.3g})")
    elif kind == "rotation-rate":
        tol, nc, nv, F, xi, R = map(float, argv[2:8])
        expected = 1.5 * nc / nv * F * s["rotational order"] / (xi * R)
        err = np.max(np.abs(s["Omega_z"] / expected - 1))
        ok = err <= tol
        print(f"Omega_z vs (3/2)(Nc/Nv) F Phi/(xi R): max relative deviation {err:.3%} (tolerance {tol:.0%});"
              f" Omega_z from {s['Omega_z'].min():.5g} to {s['Omega_z'].max():.5g}")
    else:
        raise SystemExit("unknown check " + kind)
    print("ok" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    checks, current = [], [sys.argv[0]]
    for arg in sys.argv[1:]:
        if arg == "--":
            checks.append(current)
            current = [sys.argv[0]]
        else:
            current.append(arg)
    checks.append(current)
    sys.exit(max(main(c) for c in checks))
