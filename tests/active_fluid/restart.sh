#!/bin/bash
# Checkpoint/restart of the active fluid: 16 steps at once against 8 steps, a
# restart from the checkpoint (Resume = true) and 8 more. The statistics must
# be identical row by row in every column but the wall time (the table's 10
# digits), and the final checkpoints' scalars (time, dt history, energies; 17
# digits; all but the wall time) identical: the restart reproduces the run bit for bit. The 8-step
# run stops on a step where the mesh adaptation is due, so the restart must
# perform it first. Then: a restart with a changed physical parameter is
# refused naming the entry, and Resume = true without a checkpoint is refused.
# Then a resume at an ordinary step: the same steps and iteration counts.
# Usage: [RESTART_SCENE=scene.prm] restart.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY [MPIRUN...]
# (with MPIRUN: the runs on several processes, without the refusals; the scene,
# restart.prm by default, is one of this directory with checkpoints every 8 steps)
source "$(dirname "$0")/../restart_runs.sh"
restart_setup "$@"
shift 3
scene() { # NAME OUTPUT STEPS [extra lines]
  printf 'include %s/'"${RESTART_SCENE:-restart.prm}"'\nset Output directory = %s\nsubsection Active fluid\n  subsection Time stepping\n    set Maximum steps = %s\n  end\n%b\nend\n' \
    "$here" "$2" "$3" "${4:-}" > "$1.prm"
}
scene full out_full 16
scene half out_restart 8
scene resume out_restart 16 '  subsection Checkpoint\n    set Resume = true\n  end'
run_full_half_resume
/usr/bin/python3 - out_full/statistics.csv out_restart/statistics.csv <<'PY' || failures=$((failures + 1))
import csv, sys
a, b = (list(csv.DictReader(open(f))) for f in sys.argv[1:3])
assert len(a) == len(b) == 17, f"{len(a)} and {len(b)} rows, 17 expected"
cells = [c for c in a[0] if c != "Wall time"]
differ = [(r["Step"], c, r[c], s[c]) for r, s in zip(a, b) for c in cells if r[c] != s[c]]
assert not differ, f"differences: {differ[:5]}"
assert len({r["Cells"] for r in a}) > 1, "the mesh never changed: the test would not test the mesh transfer"
print(f"ok   restart: {len(a)} rows x {len(cells)} columns identical (cells {a[0]['Cells']} -> {a[-1]['Cells']})")
PY
# The scalars of the final checkpoints, but the wall time (11th on line 1).
restart_same_scalars out_full out_restart 11

# A resume at an ordinary step, 13 (the mesh adaptation is due at 12 and 16): the DoFs are
# numbered in mesh order (fem/dof_numbering.h), so the loaded mesh is numbered as in the
# uninterrupted run. The same steps, rejections, cells and Stokes iterations (before, 41
# against 39 from step 14 on); the values, step sizes included, to rounding, as the loaded
# mesh's cells are assembled in another order.
every13='  subsection Checkpoint\n    set Every steps = 13\n  end'
scene full out_full13 18 "$every13"
scene half out_restart13 13 "$every13"
scene resume out_restart13 18 '  subsection Checkpoint\n    set Every steps = 13\n    set Resume = true\n  end'
run_full_half_resume
/usr/bin/python3 - out_full13/statistics.csv out_restart13/statistics.csv <<'PY' || failures=$((failures + 1))
import csv, sys
a, b = (list(csv.DictReader(open(f))) for f in sys.argv[1:3])
assert len(a) == len(b) == 19, f"{len(a)} and {len(b)} rows, 19 expected"
exact = ["Step", "Rejected steps", "Cells", "Stokes iterations"]
differ = [(r["Step"], c, r[c], s[c]) for r, s in zip(a, b) for c in exact if r[c] != s[c]]
assert not differ, f"differences: {differ[:5]}"
values = [c for c in a[0] if c not in exact + ["Wall time"]]
# Relative, but quantities that vanish by symmetry (a surface mode of 1e-13) only to 1e-12.
worst, where = max((abs(float(r[c]) - float(s[c])) / max(abs(float(r[c])), abs(float(s[c])), 1e-6), (r["Step"], c))
                   for r, s in zip(a, b) for c in values)
assert worst <= 1e-6, f"largest relative difference {worst:.3g} at {where}"
print(f"ok   resume at step 13: {', '.join(exact)} identical; other values within {worst:.2g} relative ({where})")
PY

# The refusals are the same on any number of processes: checked serially only.
[ $# -gt 0 ] && restart_finish
# A changed physical parameter: refused, naming the entry and both values.
scene changed out_restart 24 '  subsection Physics\n    set eta = 2\n  end\n  subsection Checkpoint\n    set Resume = true\n  end'
restart_refused changed "changed.prm:" "entry 'Active fluid/Checkpoint/Resume'" "Active fluid/Physics/eta: checkpoint '1', scene '2'"
# Resume = true with no checkpoint: refused, nothing written.
scene none out_none 4 '  subsection Checkpoint\n    set Resume = true\n  end'
restart_no_checkpoint none out_none
# Resume = auto without a checkpoint starts from the initial state; a
# checkpoint after every step by wall time (1e-9 s), only the last one kept.
scene auto out_auto 2 '  subsection Checkpoint\n    set Resume = auto\n    set Every steps = 0\n    set Every wall seconds = 1e-9\n  end'
if "${run[@]}" auto.prm > auto.log 2>&1 && ! grep -q "resumed" auto.log && [ "$(grep -c 'checkpoint at' auto.log)" = 2 ] &&
   [ "$(readlink out_auto/checkpoint)" = checkpoint-2 ] && [ "$(ls -d out_auto/checkpoint-* | wc -l)" = 1 ] &&
   [ -e out_auto/checkpoint/complete ]; then
  echo "ok   Resume = auto without a checkpoint starts anew; wall-time checkpoints after steps 1 and 2, the last kept"
else
  echo "FAIL: Resume = auto / wall-time checkpoints"; cat auto.log; ls -la out_auto; failures=$((failures + 1))
fi
restart_finish
