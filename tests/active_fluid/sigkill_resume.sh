#!/bin/bash
# A run killed with SIGKILL at arbitrary moments (during steps, output frames or
# checkpoint writes) and resumed with Resume = auto until it finishes gives
# the statistics of the uninterrupted run, row by row: the same steps, meshes
# and rejections, every value to 1e-6 relative (solver tolerance: a resumed
# run starts its Stokes solve from zero and builds fresh preconditioners, so
# it is bit for bit only from a checkpoint where the mesh was just adapted, as
# in restart.sh), and every frame its .pvd names is a complete, well-formed
# file. Scene: restart.prm (M2 on 8^2 Q2 cells, adaptive mesh and steps) with a
# checkpoint after every step.
# Usage: sigkill_resume.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY
topofem=$1
work=$2
here=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
scene() { # NAME OUTPUT
  printf 'include %s/restart.prm\nset Output directory = %s\nsubsection Active fluid\n  subsection Time stepping\n    set Maximum steps = 16\n  end\n  subsection Checkpoint\n    set Every steps = 1\n    set Resume = auto\n  end\nend\n' \
    "$here" "$2" > "$1.prm"
}
scene full out_full
scene killed out_killed
"$topofem" full.prm > full.log 2>&1 || { echo "FAIL: uninterrupted run"; cat full.log; exit 1; }
# Each attempt is killed once the run has published two more checkpoints than
# the last one, after a short offset that walks through the phases of a step
# (assembly, solves, output frames, the next checkpoint write), until a run
# finishes on its own.
checkpoint_step() { local c; c=$(readlink out_killed/checkpoint 2>/dev/null) && echo "${c#checkpoint-}" || echo 0; }
kills=0
for offset in 0 0.03 0.07 0.01 0.05 0.09 0.02 0.12 0.04 0.15 0 0 0 0 0 0; do
  target=$(( $(checkpoint_step) + 2 ))
  "$topofem" killed.prm >> killed.log 2>&1 &
  pid=$!
  while kill -0 $pid 2>/dev/null && [ "$(checkpoint_step)" -lt $target ]; do sleep 0.01; done
  sleep $offset
  if kill -9 $pid 2>/dev/null; then
    wait $pid 2>/dev/null
    kills=$((kills + 1))
    echo "killed $offset s after checkpoint $target: last complete checkpoint $(checkpoint_step)"
  else
    wait $pid || { echo "FAIL: the resumed run failed"; tail -20 killed.log; exit 1; }
    break
  fi
done
[ $kills -ge 2 ] || { echo "FAIL: only $kills kills: the test did not interrupt the run"; exit 1; }
grep -q "resumed from the checkpoint" killed.log || { echo "FAIL: no run resumed"; exit 1; }
/usr/bin/python3 - out_full out_killed $kills <<'PY'
import csv, pathlib, sys, xml.etree.ElementTree as ET
full, killed, kills = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3]
a, b = (list(csv.DictReader(open(d / "statistics.csv"))) for d in (full, killed))
assert len(a) == len(b) == 17, f"{len(a)} and {len(b)} rows, 17 expected"
exact = ["Step", "Rejected steps", "Cells", "Core nodes"]
close = [c for c in a[0] if c not in exact + ["Wall time", "Stokes iterations"]]
differ = [(r["Step"], c, r[c], s[c]) for r, s in zip(a, b) for c in exact if r[c] != s[c]]
differ += [(r["Step"], c, r[c], s[c]) for r, s in zip(a, b) for c in close
           if abs(float(r[c]) - float(s[c])) > 1e-6 * max(abs(float(r[c])), abs(float(s[c]))) + 1e-12]
assert not differ, f"differences: {differ[:5]}"
largest = max(abs(float(r[c]) - float(s[c])) / max(abs(float(r[c])), 1e-300) for r, s in zip(a, b) for c in close)
cells = exact + close
frames = [d.get("file") for d in ET.parse(killed / "solution.pvd").getroot().iter("DataSet")]
assert frames == [d.get("file") for d in ET.parse(full / "solution.pvd").getroot().iter("DataSet")], "other frames"
for frame in frames:  # the .pvtu and every piece it names parse as complete XML
    record = killed / frame
    for piece in ET.parse(record).getroot().iter("Piece"):
        ET.parse(record.parent / piece.get("Source"))
print(f"ok   {kills} SIGKILLs, resumed each time: {len(a)} rows x {len(cells)} columns agree (largest "
      f"relative difference {largest:.2g}), {len(frames)} frames complete")
PY
