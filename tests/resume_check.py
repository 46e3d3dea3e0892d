#!/usr/bin/python3
"""Compares a run that was interrupted and resumed with the uninterrupted run (the SIGKILL tests,
tests/sigkill_resume_common.sh).

  resume_check.py FULL KILLED [--rows N] [--table statistics.csv] [--pvd solution.pvd] [--exact COL,COL] [--ignore COL,COL]
                  [--rtol R] [--kills K]

statistics.csv of both output directories: N rows each; the --exact columns equal as text, the
--ignore columns (wall times) skipped, every other column within R relative (R = 0: equal as
text, i.e. bit for bit at the 10 printed digits). The .pvd of both names the same frames at the
same times (within R), and every frame the resumed run's index names is a complete XML file (a .pvtu and
every piece it names, or a .vtp/.vtu); --pvd '' for runs without frames. Prints the numbers compared; exits non-zero on a difference.
"""
import argparse
import csv
import pathlib
import sys
import xml.etree.ElementTree as ET


def columns(text):
    return [c for c in text.split(",") if c] if text else []


def read_table(path):
    """Rows as dicts of text: CSV with a header line, or TopoFEM's statistics table."""
    lines = open(path).read().splitlines()
    if lines and lines[0].startswith("# 1:"):
        names = [l.split(":", 1)[1].strip() for l in lines if l.startswith("#")]
        return [dict(zip(names, l.split())) for l in lines if l.strip() and not l.startswith("#")]
    return list(csv.DictReader(lines))


def frames(pvd):
    return [(d.get("timestep"), d.get("file")) for d in ET.parse(pvd).getroot().iter("DataSet")]


def check_complete(record):
    """Parses the frame and, for a parallel record, every piece it names."""
    files = [record]
    try:
        for piece in ET.parse(record).getroot().iter("Piece"):
            if piece.get("Source"):
                files.append(record.parent / piece.get("Source"))
                ET.parse(files[-1])
    except (ET.ParseError, OSError) as e:
        raise AssertionError(f"the indexed frame {files[-1]} is incomplete: {e}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("full", type=pathlib.Path)
    parser.add_argument("killed", type=pathlib.Path)
    parser.add_argument("--rows", type=int, help="the number of rows expected (default: as many as the full run's)")
    parser.add_argument("--table", default="statistics.csv",
                        help="the table compared: a CSV file, or a statistics table ('# N: name' header lines)")
    parser.add_argument("--pvd", default="solution.pvd")
    parser.add_argument("--exact", type=columns, default=[])
    parser.add_argument("--ignore", type=columns, default=[])
    parser.add_argument("--rtol", type=float, default=0)
    parser.add_argument("--kills", help="the number of SIGKILLs, for the message")
    args = parser.parse_args()

    a, b = (read_table(d / args.table) for d in (args.full, args.killed))
    rows = args.rows if args.rows is not None else len(a)
    assert len(a) == len(b) == rows, f"{len(a)} and {len(b)} rows in {args.table}, {rows} expected"
    assert list(a[0]) == list(b[0]), f"other columns: {list(a[0])} and {list(b[0])}"
    missing = [c for c in args.exact + args.ignore if c not in a[0]]
    assert not missing, f"no columns {missing}"
    close = [c for c in a[0] if c not in args.exact + args.ignore]
    exact = args.exact + (close if args.rtol == 0 else [])
    close = close if args.rtol > 0 else []
    differ = [(i, c, r[c], s[c]) for i, (r, s) in enumerate(zip(a, b)) for c in exact if r[c] != s[c]]

    def relative(x, y):
        x, y = float(x), float(y)
        return 0.0 if x == y else abs(x - y) / max(abs(x), abs(y))

    # Values within 1e-12 absolute count as equal (quantities that vanish up to round-off).
    significant = [(i, c, r[c], s[c]) for i, (r, s) in enumerate(zip(a, b)) for c in close
                   if abs(float(r[c]) - float(s[c])) > 1e-12]
    largest = max([relative(x, y) for _, _, x, y in significant] + [0.0])
    differ += [d for d in significant if relative(d[2], d[3]) > args.rtol]
    assert not differ, f"{len(differ)} differences (row, column, uninterrupted, resumed): {differ[:5]}"

    indexed = []
    if args.pvd:
        indexed, uninterrupted = frames(args.killed / args.pvd), frames(args.full / args.pvd)
        assert [f for _, f in indexed] == [f for _, f in uninterrupted], "the two runs index other frames"
        assert all(t == u if args.rtol == 0 else relative(t, u) <= args.rtol for (t, _), (u, _) in zip(indexed, uninterrupted)), \
            f"the frames' times differ: {[t for t, _ in indexed]} and {[u for u, _ in uninterrupted]}"
        assert indexed, "no frames"
        for _, name in indexed:
            check_complete((args.killed / args.pvd).parent / name)
    tolerance = "" if not close else (f", {len(close)} within {args.rtol:g} relative (largest relative "
                                      f"difference {largest:.2g} where above 1e-12)")
    what = f"{args.kills} SIGKILLs, resumed each time" if args.kills else "resumed run"
    print(f"ok   {what}: {len(a)} rows x {len(exact) + len(close)} columns "
          f"({len(exact)} equal as text{tolerance}; ignored: {', '.join(args.ignore) or 'none'})"
          + (f", {len(indexed)} frames indexed alike and complete" if args.pvd else ", no frames"))


if __name__ == "__main__":
    try:
        main()
    except AssertionError as e:
        print(f"FAIL: {e}")
        sys.exit(1)
