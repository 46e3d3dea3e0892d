#!/usr/bin/python3
"""A restarted nematic run against the uninterrupted one (restart.sh, gel_restart.sh).

  same_run.py FULL RESTARTED ROWS [--varies COL ...]

statistics.csv of both: ROWS rows each, every column but the wall time equal as text (10 digits);
each --varies column takes more than one value (else the test would not test what it is for);
defects.csv equal as text (12 digits), and disclination_lines.csv, disclination_segments.csv (3D)
likewise. Exits non-zero on a difference.
"""
import argparse
import csv
import os
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("full")
    parser.add_argument("restarted")
    parser.add_argument("rows", type=int)
    parser.add_argument("--varies", nargs="*", default=[])
    args = parser.parse_args()
    a, b = (list(csv.DictReader(open(f"{d}/statistics.csv"))) for d in (args.full, args.restarted))
    assert len(a) == len(b) == args.rows, f"{len(a)} and {len(b)} rows, {args.rows} expected"
    assert list(a[0]) == list(b[0]), f"other columns: {list(a[0])} and {list(b[0])}"
    cells = [c for c in a[0] if c != "Wall time"]
    differ = [(r["Step"], c, r[c], s[c]) for r, s in zip(a, b) for c in cells if r[c] != s[c]]
    assert not differ, f"{len(differ)} differences (step, column, uninterrupted, restarted): {differ[:5]}"
    for column in args.varies:
        assert len({r[column] for r in a[1:]}) > 1, f"'{column}' never changed: the test would not test it"
    print(f"ok   restart: {len(a)} rows x {len(cells)} columns identical (F {a[-1]['Free energy']}, "
          f"defects {a[-1].get('Defects')}" + "".join(f", {c} {a[1][c]} -> {a[-1][c]}" for c in args.varies) + ")")
    d = [open(f"{x}/defects.csv").read().splitlines() for x in (args.full, args.restarted)]
    assert d[0] == d[1], "defects.csv differs"
    assert len(d[0]) > args.rows, f"defects.csv has {len(d[0])} lines"
    print(f"ok   defects.csv: {len(d[0])} lines identical")
    for table in ("disclination_lines.csv", "disclination_segments.csv"):
        if os.path.exists(f"{args.full}/{table}"):
            lines = [open(f"{x}/{table}").read().splitlines() for x in (args.full, args.restarted)]
            assert lines[0] == lines[1], f"{table} differs"
            print(f"ok   {table}: {len(lines[0])} lines identical")


if __name__ == "__main__":
    try:
        main()
    except AssertionError as e:
        sys.exit(f"FAIL: {e}")  # on stderr, exit code 1
