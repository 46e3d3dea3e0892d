#!/bin/bash
# Checkpoint/restart of the active nematic (restart.prm: an extensile defect
# pair with flow on an adaptive 16^2 periodic mesh, adaptive steps): 16 steps
# at once against 8 steps, a restart from the final checkpoint (Resume = true)
# and 8 more. The 8-step run stops on a step where the mesh adaptation is due,
# so the restart performs it first, with the evaluations that follow it (the
# Stokes solves from zero, as in the uninterrupted run): the statistics must be
# identical row by row in every column but the wall time (10 digits), and so
# must defects.csv (12 digits) and the final checkpoints' scalars (17 digits;
# all but the wall time). Then: a restart with a changed physical parameter is
# refused naming the entry, Resume = true without a checkpoint is refused, and
# gels refuse checkpoints.
# Usage: restart.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY [MPIRUN...]
source "$(dirname "$0")/../restart_runs.sh"
restart_setup "$@"
shift 3
scene() { # NAME OUTPUT STEPS [extra lines]
  printf 'include %s/restart.prm\nset Output directory = %s\nsubsection Active nematic\n  subsection Time stepping\n    set Maximum steps = %s\n  end\n%b\nend\n' \
    "$here" "$2" "$3" "${4:-}" > "$1.prm"
}
scene full out_full 16
scene half out_restart 8
scene resume out_restart 16 '  subsection Checkpoint\n    set Resume = true\n  end'
run_full_half_resume
/usr/bin/python3 - out_full out_restart <<'PY' || failures=$((failures + 1))
import csv, sys
a, b = (list(csv.DictReader(open(f"{d}/statistics.csv"))) for d in sys.argv[1:3])
assert len(a) == len(b) == 17, f"{len(a)} and {len(b)} rows, 17 expected"
assert list(a[0]) == list(b[0]), f"other columns: {list(a[0])} and {list(b[0])}"
cells = [c for c in a[0] if c != "Wall time"]
differ = [(r["Step"], c, r[c], s[c]) for r, s in zip(a, b) for c in cells if r[c] != s[c]]
assert not differ, f"{len(differ)} differences: {differ[:5]}"
assert len({r["Cells"] for r in a}) > 1, "the mesh never changed: the test would not test the mesh transfer"
assert len({r["dt"] for r in a[1:]}) > 1, "dt never changed: the test would not test the step control"
print(f"ok   restart: {len(a)} rows x {len(cells)} columns identical (cells {a[0]['Cells']} -> {a[-1]['Cells']}, "
      f"F {a[-1]['Free energy']}, defects {a[-1]['Defects']})")
d = [open(f"{x}/defects.csv").read().splitlines() for x in sys.argv[1:3]]
assert d[0] == d[1], "defects.csv differs"
assert len(d[0]) > 17, f"defects.csv has {len(d[0])} lines"
print(f"ok   defects.csv: {len(d[0])} lines identical")
PY
# The scalars of the final checkpoints, but the wall time (11th on line 1).
restart_same_scalars out_full out_restart 11
# The frames of both (the index continues across the restart).
if cmp -s out_full/solution.pvd out_restart/solution.pvd; then
  echo "ok   solution.pvd identical ($(grep -c DataSet out_full/solution.pvd) frames)"
else
  echo "FAIL: solution.pvd differs"; diff out_full/solution.pvd out_restart/solution.pvd | head; failures=$((failures + 1))
fi

[ $# -gt 0 ] && restart_finish
# A changed physical parameter: refused, naming the entry and both values.
scene changed out_restart 24 '  subsection Physics\n    set zeta = 0.6\n  end\n  subsection Checkpoint\n    set Resume = true\n  end'
restart_refused changed "changed.prm:" "entry 'Active nematic/Checkpoint/Resume'" "Active nematic/Physics/zeta: checkpoint '0.5', scene '0.6'"
# Resume = true with no checkpoint: refused, nothing written.
scene none out_none 4 '  subsection Checkpoint\n    set Resume = true\n  end'
restart_no_checkpoint none out_none
# A gel (Maxwell stress) with checkpoints: refused, naming the entry.
printf 'include %s/maxwell_relaxation.prm\nset Output directory = out_gel\nsubsection Active nematic\n  subsection Checkpoint\n    set Every steps = 2\n  end\nend\n' "$here" > gel.prm
restart_refused gel "gel.prm:" "Active nematic/Checkpoint/Every steps" "not supported with a Maxwell stress"
restart_finish
