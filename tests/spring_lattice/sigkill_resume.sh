#!/bin/bash
# The spring lattice killed with SIGKILL at arbitrary moments (inside the relaxation, during
# frame and checkpoint writes) and resumed with Resume = auto until it finishes gives the
# uninterrupted run bit for bit: the statistics (all columns but the relaxer's seconds), the
# convergence history (all but the seconds), the relaxed nodes and every frame of
# relaxation.pvd byte for byte (the relaxers are deterministic and the checkpoint holds the
# iterate, its gradient and the relaxer's memory exactly). Then a resumed run with another
# stiffness, and Resume = true without a checkpoint, are refused naming the entry.
# Usage: sigkill_resume.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY
source "$(dirname "$0")/../sigkill_resume_common.sh"
source "$(dirname "$0")/../restart_runs.sh"
here=$3
sigkill_setup "$1" "$2"
run=("$topofem")
failures=0
scene() { # NAME OUTPUT [RESUME] [lines inside 'subsection Spring lattice']
  printf 'include %s/sigkill_resume.prm\nset Output directory = %s\nsubsection Spring lattice\n  subsection Checkpoint\n    set Resume = %s\n  end\n%b\nend\n' \
    "$here" "$2" "${3:-auto}" "${4:-}" > "$1.prm"
}
scene full out_full
scene killed out_killed
"$topofem" full.prm > full.log 2>&1 || { echo "FAIL: uninterrupted run"; cat full.log; exit 1; }
# Each attempt is killed once it has published checkpoints 2000 iterations beyond the last attempt's.
sigkill_attempts killed.prm out_killed 2000 0 0.03 0.07 0.01 0.05 0.09 0.02 0.12 0.04 0.15 0 0 0 0 0 0 0 0 0 0
sigkill_compare out_full out_killed --table statistics --rows 3 --pvd relaxation.pvd --ignore "relaxer seconds" ||
  failures=$((failures + 1))
sigkill_compare out_full out_killed --table convergence.csv --pvd relaxation.pvd --ignore seconds ||
  failures=$((failures + 1))
for f in nodes_relaxed.csv lattice_relaxed.vtp mid_surface.vtp $(grep -o 'relaxation/frame_[0-9]*.vtp' out_full/relaxation.pvd); do
  cmp -s "out_full/$f" "out_killed/$f" || { echo "FAIL: $f differs"; failures=$((failures + 1)); }
done
echo "ok   nodes_relaxed.csv, the relaxed lattice, the mid-surface and $(grep -c 'DataSet' out_full/relaxation.pvd) frames identical byte for byte"
scene changed out_killed true '  subsection Springs\n    set In-plane stiffness = 2\n  end'
restart_refused changed "entry 'Spring lattice/Checkpoint/Resume'" "Spring lattice/Springs/In-plane stiffness: checkpoint '1', scene '2'"
scene missing out_missing true
restart_refused missing "entry 'Spring lattice/Checkpoint/Resume'" "holds no complete checkpoint"
restart_finish
