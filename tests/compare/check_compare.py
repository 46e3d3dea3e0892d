#!/usr/bin/python3
"""Checks of a comparison run (set Model = compare), run in its output directory.

  check_compare.py max FIELD VALUE            relative L2 difference of FIELD <= VALUE
  check_compare.py near FIELD VALUE TOL       |relative L2 difference - VALUE| <= TOL
  check_compare.py within OTHER FIELD...      each FIELD's difference <= the same field's in run OTHER
  check_compare.py same-as OTHER TOL          every field's difference equal to OTHER's within TOL (relative)
  check_compare.py particles N                every field compared at N particles
  check_compare.py converging E54 DELTA FACTOR FIELD...
      run here: a meshfree frame at Gd = 36 against FEM; E54: the Gd = 54 frame against the same
      FEM; DELTA: Gd 36 against Gd 54. For each FIELD: the Gd = 54 difference is smaller (the
      meshfree result converges towards the FEM one) and at most FACTOR x DELTA. The Gd = 54 error
      of a method of order q is DELTA / (1.5^q - 1): at most DELTA for q >= 1.71, 2 DELTA for
      q >= 1. Prints the observed order q = log(e36/e54)/log(1.5).
  check_compare.py files NAME...              the files exist and are not empty
Several checks may be chained with '--'."""
import csv
import math
import os
import sys


def read(directory="."):
    with open(os.path.join(directory, "statistics.csv")) as f:
        return {row["Field"]: row for row in csv.DictReader(f)}


def l2(rows, field):
    if field not in rows:
        sys.exit(f"FAIL: no field '{field}' in statistics.csv (fields: {', '.join(rows)})")
    return float(rows[field]["Relative L2 difference"])


def run(args):
    rows, ok = read(), True
    kind = args[0]
    if kind == "max":
        value = l2(rows, args[1])
        ok = value <= float(args[2])
        print(f"{'ok' if ok else 'FAIL'}: {args[1]} relative L2 difference {value:.6g} <= {args[2]}")
    elif kind == "near":
        value = l2(rows, args[1])
        ok = abs(value - float(args[2])) <= float(args[3])
        print(f"{'ok' if ok else 'FAIL'}: {args[1]} relative L2 difference {value:.6g} = {args[2]} +- {args[3]}")
    elif kind == "within":
        other = read(args[1])
        for field in args[2:]:
            here, there = l2(rows, field), l2(other, field)
            good = here <= there
            ok = ok and good
            print(f"{'ok' if good else 'FAIL'}: {field} relative L2 difference {here:.6g} <= {there:.6g} "
                  f"(the other run's; ratio {here / there:.3f})")
    elif kind == "same-as":
        other, tol = read(args[1]), float(args[2])
        for field in rows:
            here, there = l2(rows, field), l2(other, field)
            good = abs(here - there) <= tol * max(abs(there), 1e-300)
            ok = ok and good
            print(f"{'ok' if good else 'FAIL'}: {field} {here:.10g} vs {there:.10g} (relative tolerance {tol})")
    elif kind == "converging":
        e54, delta, factor = read(args[1]), read(args[2]), float(args[3])
        for field in args[4:]:
            a, b, d = l2(rows, field), l2(e54, field), l2(delta, field)
            q = math.log(a / b) / math.log(1.5) if b < a else float("nan")
            good = b < a and b <= factor * d
            ok = ok and good
            print(f"{'ok' if good else 'FAIL'}: {field}: Gd 36 {a:.4g}, Gd 54 {b:.4g} against FEM (observed order "
                  f"{q:.2f}); Gd 54 / (Gd 36 -> 54 change {d:.4g}) = {b / d:.3f} <= {factor:g}")
    elif kind == "particles":
        for field, row in rows.items():
            good = int(float(row["Particles"])) == int(args[1])
            ok = ok and good
            print(f"{'ok' if good else 'FAIL'}: {field} compared at {row['Particles']} particles (expected {args[1]})")
    elif kind == "files":
        for name in args[1:]:
            good = os.path.isfile(name) and os.path.getsize(name) > 0
            ok = ok and good
            print(f"{'ok' if good else 'FAIL'}: {name} written")
    else:
        sys.exit(f"unknown check '{kind}'")
    return ok


checks, current = [], []
for a in sys.argv[1:]:
    if a == "--":
        checks.append(current)
        current = []
    else:
        current.append(a)
checks.append(current)
results = [run(c) for c in checks if c]
sys.exit(0 if all(results) else 1)
