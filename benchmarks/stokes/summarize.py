#!/usr/bin/python3
"""Prints DoFs, errors, iterations, DoFs/s of assembly and solve, and memory from a convergence.csv."""
import csv, sys

rows = list(csv.DictReader(open(sys.argv[1])))
print(f"{'DoFs':>10} {'u L2':>10} {'p L2':>10} {'iters':>5} {'setup s':>8} {'asm s':>8} {'solve s':>8} "
      f"{'asm DoF/s':>10} {'solve DoF/s':>11} {'MB':>7}")
for r in rows:
    n = float(r["DoFs"])
    print(f"{n:10.0f} {float(r['u L2 error']):10.3e} {float(r['p L2 error']):10.3e} {r['Outer iterations']:>5} "
          f"{float(r['Setup time']):8.3f} {float(r['Assembly time']):8.3f} {float(r['Solve time']):8.3f} "
          f"{n / float(r['Assembly time']):10.3e} {n / float(r['Solve time']):11.3e} "
          f"{float(r['Peak memory per process (MB)']):7.0f}")
