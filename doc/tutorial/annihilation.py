#!/usr/bin/env python3
"""Tutorial, part 2: when do the two defects annihilate, with and without activity?
Reads the per-step 'Defects' column (Postprocessors/Count defects) of each run's statistics.

  annihilation.py [--check] RUN [RUN ...]

--check: exit 1 unless the first run annihilates, and before every other run does.
"""
import csv
import os
import sys

check = sys.argv[1] == "--check"
times = []
for run in sys.argv[2 if check else 1:]:
    rows = list(csv.DictReader(open(os.path.join(run, "statistics.csv"))))
    gone = next((float(r["Time"]) for r in rows if int(float(r["Defects"])) == 0), None)
    name = os.path.basename(os.path.normpath(run))
    end = float(rows[-1]["Time"])
    if gone is None:
        print(f"{name}: the defects are still apart at t = {end:g} (F = {float(rows[-1]['Frank energy']):.4g})")
    else:
        print(f"{name}: the defects annihilate at t = {gone:.3g}")
    times.append(gone if gone is not None else float("inf"))
if check and not (times[0] < float("inf") and all(times[0] < t for t in times[1:])):
    sys.exit("FAIL: the first run does not annihilate before the others")
