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
# refused naming the entry, and Resume = true without a checkpoint is refused
# (gels: gel_restart.sh).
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
/usr/bin/python3 "$here/same_run.py" out_full out_restart 17 --varies Cells dt || failures=$((failures + 1))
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
restart_finish
