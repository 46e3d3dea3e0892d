#!/usr/bin/python3
"""Asserts bounds on columns of a CSV table written by topofem.

  check_table.py FILE COLUMN [--min X] [--max Y] [--rows N | --skip N] [--integer]

checks the last N rows (default: all), or all rows after the first N, of COLUMN
(--integer: every value a whole number). Exits 1 with a message on failure.
"""
import argparse
import csv
import math
import sys

parser = argparse.ArgumentParser()
parser.add_argument("file")
parser.add_argument("column")
parser.add_argument("--min", type=float)
parser.add_argument("--max", type=float)
parser.add_argument("--rows", type=int, default=0)
parser.add_argument("--skip", type=int, default=0)
parser.add_argument("--integer", action="store_true")
a = parser.parse_args()
with open(a.file) as f:
    rows = list(csv.DictReader(f))
if a.column not in rows[0]:
    sys.exit(f"{a.file}: no column '{a.column}' (columns: {', '.join(rows[0])})")
values = [float(r[a.column]) for r in rows][-a.rows if a.rows else a.skip:]
if not values:
    sys.exit(f"{a.file}: no rows of '{a.column}' left to check")
bad = [v for v in values if math.isnan(v) or (a.min is not None and v < a.min) or (a.max is not None and v > a.max)
       or (a.integer and v != round(v))]
print(f"{a.file}: {a.column} = {values} (required: min {a.min}, max {a.max}{', integers' if a.integer else ''})")
sys.exit(1 if bad else 0)
