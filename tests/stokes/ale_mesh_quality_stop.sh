#!/bin/bash
# Mesh-quality stops of a moving mesh against the exact deformations of
# ale_simple_shear.prm (distortion) and ale_uniaxial_compression.prm (det J):
# each run must exit non-zero at the predicted time with a message naming the
# limit's entry, and its statistics.csv must end at the last valid state, whose
# distortion or Jacobian ratio is the exact one.
# Usage: ale_mesh_quality_stop.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY
topofem=$1
rm -rf "$2" && mkdir -p "$2" && cd "$2" || exit 1
cp "$3"/common.prm "$3"/ale_simple_shear.prm "$3"/ale_uniaxial_compression.prm .
failures=0
stops() { # SCENE OUTPUT TEXT LAST_TIME COLUMN EXACT
  if "$topofem" "$1" > "$1.log" 2>&1; then
    echo "FAIL $1: ran to the end"; cat "$1.log"; failures=$((failures + 1)); return
  fi
  grep -qF -- "$3" "$1.log" || { echo "FAIL $1: the message lacks '$3'"; cat "$1.log"; failures=$((failures + 1)); return; }
  /usr/bin/python3 - "$2/statistics.csv" "$4" "$5" "$6" <<'PY' || failures=$((failures + 1))
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
last, column, exact = rows[-1], sys.argv[3], float(sys.argv[4])
assert abs(float(last["Time"]) - float(sys.argv[2])) < 1e-12, f"last state at t = {last['Time']}, {sys.argv[2]} expected"
error = abs(float(last[column]) - exact) / exact
assert error < 1e-8, f"{column} {last[column]} against the exact {exact} (relative {error:.3g})"
print(f"ok   last state t = {last['Time']}: {column} {float(last[column]):.10g}, exact {exact:.10g}")
PY
  echo "ok   $1 stopped: $(grep -m1 "degraded" "$1.log" | head -c 300)"
}
stops ale_simple_shear.prm out_shear "t = 3: a cell's distortion" 2.75 "Max distortion" \
  "$(/usr/bin/python3 -c 'import math; print(((math.sqrt(2.75**2 + 4) + 2.75) / 2)**2)')"
grep -qF "Stokes/Moving mesh/Maximum distortion = 10" ale_simple_shear.prm.log || { echo "FAIL: the entry is not named"; failures=$((failures + 1)); }
stops ale_uniaxial_compression.prm out_compression "t = 2.25: det J fell to 0.4375" 2 "Min Jacobian ratio" 0.5
grep -qF "Stokes/Moving mesh/Minimum Jacobian ratio = 0.45" ale_uniaxial_compression.prm.log || { echo "FAIL: the entry is not named"; failures=$((failures + 1)); }
echo "$failures failure(s)"
[ $failures -eq 0 ]
