#!/usr/bin/python3
"""Compares two convergence tables.

  compare_tables.py same A.csv B.csv COLUMN... --rtol R
      the columns agree row by row to relative tolerance R (e.g. 1 vs 2 MPI processes);
  compare_tables.py dof-savings UNIFORM.csv ADAPTIVE.csv COLUMN --factor F
      adaptive refinement reaches the finest uniform error with at least F times fewer DoFs.
"""
import csv
import sys


def read(name):
    with open(name) as f:
        return list(csv.DictReader(f))


mode, a, b = sys.argv[1:4]
rest = sys.argv[4:]
A, B = read(a), read(b)
if mode == "same":
    rtol = float(rest[rest.index("--rtol") + 1])
    columns = rest[: rest.index("--rtol")]
    worst = 0.0
    assert len(A) == len(B), f"{len(A)} vs {len(B)} rows"
    for ra, rb in zip(A, B):
        for c in columns:
            x, y = float(ra[c]), float(rb[c])
            worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1e-300))
    print(f"largest relative difference of {columns}: {worst:.3e} (allowed {rtol})")
    sys.exit(0 if worst <= rtol else 1)
elif mode == "dof-savings":
    column, factor = rest[0], float(rest[rest.index("--factor") + 1])
    target = float(A[-1][column])
    uniform_dofs = float(A[-1]["DoFs"])
    reached = [float(r["DoFs"]) for r in B if float(r[column]) <= target]
    if not reached:
        sys.exit(f"adaptive refinement never reached {column} = {target:.3e}; "
                 f"its best was {min(float(r[column]) for r in B):.3e}")
    ratio = uniform_dofs / reached[0]
    print(f"{column} {target:.3e}: uniform {uniform_dofs:.0f} DoFs, adaptive {reached[0]:.0f} DoFs, "
          f"ratio {ratio:.2f} (required >= {factor})")
    sys.exit(0 if ratio >= factor else 1)
sys.exit(f"unknown mode {mode}")
