#!/bin/bash
# Same seed, same result: same_seed.prm run twice in separate processes gives the same
# statistics.csv in every column but the wall times (the generated tissue's cells and junctions
# are numbered canonically, not in the order of CGAL's containers, which differed between runs).
# Usage: same_seed.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY
topofem=$1
rm -rf "$2" && mkdir -p "$2" && cd "$2" || exit 1
for run in 1 2; do
  printf 'include %s/same_seed.prm\nset Output directory = out%s\n' "$3" "$run" > run$run.prm
  "$topofem" run$run.prm > run$run.log 2>&1 || { echo "FAIL: run $run"; tail -5 run$run.log; exit 1; }
done
/usr/bin/python3 - <<'PY'
import csv
a, b = (list(csv.DictReader(open(f"out{r}/statistics.csv"))) for r in (1, 2))
ignored = {"wall seconds", "integration seconds", "integration CPU seconds"}
columns = [c for c in a[0] if c not in ignored]
differ = [(i, c, r[c], s[c]) for i, (r, s) in enumerate(zip(a, b)) for c in columns if r[c] != s[c]]
assert len(a) == len(b) and len(a) > 5, f"{len(a)} and {len(b)} rows"
assert not differ, f"FAIL: {len(differ)} differences (row, column, run 1, run 2): {differ[:4]}"
t1 = a[-1].get("T1 total", "?")
print(f"ok   two runs of the same seed: {len(a)} rows x {len(columns)} columns identical ({t1} T1 transitions)")
PY
