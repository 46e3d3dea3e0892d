#!/bin/bash
# Checkpoint/restart of the 3D disclination tracking (disclination_ring.prm, the shrinking loop):
# 40 steps at once against 20 steps and a restart from the final checkpoint (Resume = true) for
# 20 more. The checkpoint keeps defects.csv, disclination_lines.csv, disclination_segments.csv
# and the last lines and segments (from which the next detection's velocities, radius rates and
# local normal velocities come): the statistics, the three tables and the final checkpoint's
# scalars must repeat the uninterrupted run.
# Usage: ring_restart.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY
source "$(dirname "$0")/../restart_runs.sh"
restart_setup "$@"
scene() { # NAME OUTPUT STEPS [extra lines]
  printf 'include %s/disclination_ring.prm\nset Output directory = %s\nsubsection Active nematic\n  subsection Time stepping\n    set Maximum steps = %s\n  end\n  subsection Checkpoint\n    set Every steps = 20\n%b  end\nend\n' \
    "$here" "$2" "$3" "${4:-}" > "$1.prm"
}
scene full out_full 40
scene half out_restart 20
scene resume out_restart 40 '    set Resume = true\n'
run_full_half_resume
/usr/bin/python3 "$here/same_run.py" out_full out_restart 41 --varies "Disclination piercings" || failures=$((failures + 1))
restart_same_scalars out_full out_restart 11
restart_finish
