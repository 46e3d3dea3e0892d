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
source "$(dirname "$0")/../sigkill_resume_common.sh"
here=$3
sigkill_setup "$1" "$2"
scene() { # NAME OUTPUT
  printf 'include %s/restart.prm\nset Output directory = %s\nsubsection Active fluid\n  subsection Time stepping\n    set Maximum steps = 16\n  end\n  subsection Checkpoint\n    set Every steps = 1\n    set Resume = auto\n  end\nend\n' \
    "$here" "$2" > "$1.prm"
}
scene full out_full
scene killed out_killed
"$topofem" full.prm > full.log 2>&1 || { echo "FAIL: uninterrupted run"; cat full.log; exit 1; }
# Each attempt is killed once the run has published two more checkpoints than
# the last one, after a short offset that walks through the phases of a step
# (assembly, solves, output frames, the next checkpoint write).
sigkill_attempts killed.prm out_killed 2 0 0.03 0.07 0.01 0.05 0.09 0.02 0.12 0.04 0.15 0 0 0 0 0 0
sigkill_compare out_full out_killed --rows 17 --pvd solution.pvd --exact "Step,Rejected steps,Cells,Core nodes" \
  --ignore "Wall time,Stokes iterations" --rtol 1e-6
