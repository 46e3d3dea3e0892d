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
  check_compare.py all-max VALUE              every row's relative L2 difference and max difference <= VALUE
  check_compare.py value FIELD COLUMN EXPR TOL
      |column COLUMN of row FIELD - EXPR| <= TOL; EXPR is a Python expression with pi, sqrt and
      row(FIELD, COLUMN) (another cell of statistics.csv), e.g. '4*pi*row("radius","FEM mean")**2/200'
  check_compare.py run-statistics STATISTICS TIME TOL FIELD:COLUMN=RUN_COLUMN...
      the comparison's number equals the run's own statistics column (its `statistics` file) at
      TIME, within TOL relative: the compare code's definitions are the model's
  check_compare.py slice FIELD N              maps/slice.csv: the map of FIELD shows N particles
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
    elif kind == "all-max":
        for field, row in rows.items():
            values = (float(row["Relative L2 difference"]), float(row["Max difference"]))
            good = max(values) <= float(args[1])
            ok = ok and good
            print(f"{'ok' if good else 'FAIL'}: {field}: relative {values[0]:.3g}, max {values[1]:.3g} <= {args[1]}")
    elif kind == "value":
        field, column, expression, tol = args[1], args[2], args[3], float(args[4])
        cell = lambda f, c: float(rows[f][c])  # noqa: E731
        expected = eval(expression, {"pi": math.pi, "sqrt": math.sqrt, "row": cell})
        value = cell(field, column)
        ok = abs(value - expected) <= tol
        print(f"{'ok' if ok else 'FAIL'}: {field} / {column} = {value:.15g}, expected {expression} = "
              f"{expected:.15g} +- {tol:g}")
    elif kind == "run-statistics":
        sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
        from topofem_statistics import read_statistics
        run_rows, t, tol = read_statistics(args[1]), float(args[2]), float(args[3])
        i = min(range(len(run_rows["time"])), key=lambda k: abs(run_rows["time"][k] - t))
        for pair in args[4:]:
            ours, theirs = pair.split("=")
            field, column = ours.split(":")
            here, there = float(rows[field][column]), float(run_rows[theirs][i])
            good = abs(here - there) <= tol * abs(there)
            ok = ok and good
            print(f"{'ok' if good else 'FAIL'}: {field} / {column} = {here:.12g}, the run's '{theirs}' at t = "
                  f"{run_rows['time'][i]:g}: {there:.12g} (relative tolerance {tol:g})")
    elif kind == "slice":
        with open(os.path.join("maps", "slice.csv")) as f:
            counts = {row["field"]: int(row["particles"]) for row in csv.DictReader(f)}
        ok = counts.get(args[1]) == int(args[2])
        print(f"{'ok' if ok else 'FAIL'}: the map of {args[1]} shows {counts.get(args[1])} particles "
              f"(expected {args[2]})")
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
