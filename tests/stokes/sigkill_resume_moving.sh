#!/bin/bash
# The Stokes model on a moving mesh (ALE), killed with SIGKILL at arbitrary moments (during the
# mesh motion, the solves, frame writes and checkpoint writes) and resumed with Resume = auto
# until it finishes, gives the uninterrupted run's statistics bit for bit (every column but the
# wall time equal as text: the checkpoint restores the mesh, the displacement and the flow that is
# the next solve's initial guess, as restart_moving.sh checks for one planned restart) and the
# same frames, each complete. Scene: restart_moving.prm (the mode-3 drop, iterative solver,
# frames every 0.05) to t = 0.4 with a checkpoint after every step, on a fixed mesh: with the
# scene's adaptation every 4 steps, chained resumes differ in the last digit from step 16 on
# (relative volume change 1e-16 of the volume; doc/ale.md), which is not yet understood.
# Usage: sigkill_resume_moving.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY
source "$(dirname "$0")/../sigkill_resume_common.sh"
here=$3
sigkill_setup "$1" "$2"
scene() { # NAME OUTPUT
  printf 'include %s/restart_moving.prm\nset Output directory = %s\nsubsection Stokes\n  subsection Mesh refinement\n    set Refine every = 0\n  end\n  subsection Moving mesh\n    set End time = 0.4\n  end\n  subsection Checkpoint\n    set Every steps = 1\n    set Resume = auto\n  end\nend\n' \
    "$here" "$2" > "$1.prm"
}
scene full out_full
scene killed out_killed
"$topofem" full.prm > full.log 2>&1 || { echo "FAIL: uninterrupted run"; cat full.log; exit 1; }
sigkill_attempts killed.prm out_killed 3 0 0.02 0.05 0.01 0.04 0.08 0.03 0.11 0.06 0.14 0 0 0 0 0 0 0 0 0 0
sigkill_compare out_full out_killed --rows 41 --pvd solution.pvd --ignore "Wall time"
