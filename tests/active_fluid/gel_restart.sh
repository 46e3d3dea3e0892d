#!/bin/bash
# Checkpoint/restart of the viscoelastic polar gel (gel_restart.prm): 40 steps at once against
# 20 steps and a restart from the final checkpoint (Resume = true) for 20 more. The checkpoint
# holds p and the integrator's history, Sigma^n, Sigma^(n-1), Sigma^(n-2), the flows v^n,
# v^(n-1) (from which the resumed run rebuilds the Maxwell loads of both states) and the factor
# the implicit solves' AMG hierarchy was built for (it is rebuilt only when dt moves by 2x, so
# the uninterrupted run still iterates with the first step's: a resumed run built for its own
# step had differed by 1e-16 of the state). So the resumed run repeats the uninterrupted one bit
# for bit: every column but the wall time equal as text, and the final checkpoint's scalars. A
# restart with a changed relaxation time is refused naming the entry.
# Usage: gel_restart.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY [MPIRUN...]
source "$(dirname "$0")/../restart_runs.sh"
restart_setup "$@"
shift 3
scene() { # NAME OUTPUT STEPS [extra lines]
  printf 'include %s/gel_restart.prm\nset Output directory = %s\nsubsection Active fluid\n  subsection Time stepping\n    set Maximum steps = %s\n  end\n%b\nend\n' \
    "$here" "$2" "$3" "${4:-}" > "$1.prm"
}
resume='  subsection Checkpoint\n    set Resume = true\n  end'
scene full out_full 40
scene half out_restart 20
scene resume out_restart 40 "$resume"
run_full_half_resume
/usr/bin/python3 "$here/../resume_check.py" out_full out_restart --rows 41 --pvd '' --ignore "Wall time" --rtol 0 \
  || failures=$((failures + 1))
restart_same_scalars out_full out_restart 11
grep -q "Polymer elastic energy" out_restart/statistics.csv || { echo "FAIL: no polymer energy"; failures=$((failures + 1)); }
if [ $# -eq 0 ]; then
  scene changed out_restart 60 '  subsection Physics\n    set Relaxation time = 0.3\n  end\n  subsection Checkpoint\n    set Resume = true\n  end'
  restart_refused changed "Relaxation time"
fi
restart_finish
