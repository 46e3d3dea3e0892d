#!/bin/bash
# The active nematic killed with SIGKILL at arbitrary moments (during steps,
# output frames or checkpoint writes) and resumed with Resume = auto until it
# finishes gives the statistics of the uninterrupted run, row by row: the same
# steps, meshes, rejections and defect counts, every value to 1e-6 relative
# (the Stokes tolerance, 1e-10: a resumed run solves the flows of q^(n-1) and
# q^n again, from the checkpoint's flow, where the uninterrupted run started
# them from the flows of q^(n-2) and q^(n-1); bit for bit only from a checkpoint
# where the mesh was just adapted, as in restart.sh), and every frame its .pvd
# names is a complete, well-formed file. Scene: restart.prm (16^2 Q2 cells,
# flow, adaptive mesh and steps), 12 steps with a checkpoint after every step.
# Usage: sigkill_resume.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY
source "$(dirname "$0")/../sigkill_resume_common.sh"
here=$3
sigkill_setup "$1" "$2"
scene() { # NAME OUTPUT
  printf 'include %s/restart.prm\nset Output directory = %s\nsubsection Active nematic\n  subsection Time stepping\n    set Maximum steps = 12\n  end\n  subsection Checkpoint\n    set Every steps = 1\n    set Resume = auto\n  end\nend\n' \
    "$here" "$2" > "$1.prm"
}
scene full out_full
scene killed out_killed
"$topofem" full.prm > full.log 2>&1 || { echo "FAIL: uninterrupted run"; cat full.log; exit 1; }
# Each attempt is killed once the run has published two more checkpoints than
# the last one, after a short offset that walks through the phases of a step.
# The power identity residual (a few 1e-12: round-off of the discrete identity)
# differs by round-off; it is checked below 1e-9 instead.
sigkill_attempts killed.prm out_killed 3 0 0.05 0.02 0.09 0.01 0.12 0 0 0 0 0 0
sigkill_compare out_full out_killed --rows 13 --pvd solution.pvd \
  --exact "Step,Rejected steps,Cells,Defects,Positive defects,Negative defects,Min level at defects" \
  --ignore "Wall time,Stokes iterations,Power identity residual" --rtol 1e-6 || exit 1
# defects.csv: the same defects at every step (positions to 1e-6); the power identity.
/usr/bin/python3 - out_full/defects.csv out_killed/defects.csv out_killed/statistics.csv <<'PY'
import csv, sys
a, b = (list(csv.reader(open(f))) for f in sys.argv[1:3])
assert len(a) == len(b) > 13, f"{len(a)} and {len(b)} lines"
power = max(float(r["Power identity residual"]) for r in csv.DictReader(open(sys.argv[3])))
assert power < 1e-9, f"power identity residual {power}"
worst = 0.0
for r, s in zip(a[1:], b[1:]):
    assert r[0] == s[0] and r[4] == s[4], f"other defects: {r} and {s}"
    worst = max([worst] + [abs(float(x) - float(y)) for x, y in zip(r[1:4], s[1:4])])
assert worst < 1e-6, f"defect positions differ by {worst}"
print(f"ok   defects.csv: {len(a) - 1} defects at the same steps, positions within {worst:.2g}; "
      f"power identity residual of the resumed run at most {power:.2g}")
PY
