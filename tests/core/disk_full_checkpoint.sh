#!/bin/bash
# A disk that fills up during a run, while a checkpoint is written. Once the run has published
# its first checkpoint, its file-size limit is lowered (prlimit; SIGXFSZ ignored, so writes fail
# with EFBIG; MPI needs more than a few MB at start-up, so the limit cannot be set before). The
# next checkpoint write fails: the run must stop with exit code 2 and a message naming the file,
# the cause and the checkpoint kept; the previously published checkpoint must stay complete and
# the only checkpoint directory (nothing incomplete published or left, no temporary file left),
# every indexed frame complete; a run with Resume = auto continues from it and finishes with the
# uninterrupted run's statistics.
# - active fluid (default): tests/active_fluid/restart.prm on 16^2 cells, a checkpoint after
#   every step (its triangulation data, mesh_fixed.data, is 415 kB), frames of 36 kB, limit
#   200 kB; statistics to 1e-6 (the solver tolerance, as in active_fluid_sigkill_resume).
# - vertex model: tests/vertex_model/sigkill_resume.prm to t = 30 (300 steps, a checkpoint every
#   10), its state.txt 140 kB, limit 100 kB. Its frames (tissue_NNNNN.vtp, 146 kB) are larger
#   than its checkpoint, so no limit fails the checkpoint before a frame: frame output is off.
#   Statistics equal as text (bit for bit).
# - spring lattice: tests/spring_lattice/sigkill_resume.prm, a checkpoint every 2000 iterations
#   (its lattice.bin is 1.03 MB, frames 645 kB), limit 800 kB; statistics and frames bit for bit.
# Usage: disk_full_checkpoint.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY [vertex model|spring lattice]
source "$(dirname "$0")/disk_full_common.sh"
topofem=$1
work=$2
top=$3
model=${4:-active fluid}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
if [ "$model" = "spring lattice" ]; then
  limit=800000
  every=2000
  scene_text='include %s/tests/spring_lattice/sigkill_resume.prm\nset Output directory = %s\nsubsection Spring lattice\n  subsection Checkpoint\n    set Every steps = 2000\n    set Resume = auto\n  end\nend\n'
  cause() { echo "writing 'out/checkpoint-$1/"; } # lattice.bin or relaxation.bin: both grow
  cause_text="failed: File too large (the disk is full"
  compare=(--table statistics --rows 3 --pvd relaxation.pvd --ignore "relaxer seconds")
  index=relaxation.pvd
elif [ "$model" = "vertex model" ]; then
  limit=100000
  every=10
  scene_text='include %s/tests/vertex_model/sigkill_resume.prm\nset Output directory = %s\nsubsection Vertex model\n  subsection Time stepping\n    set End time = 30\n  end\n  subsection Output\n    set Write frames = false\n  end\n  subsection Checkpoint\n    set Resume = auto\n  end\nend\n'
  cause() { echo "writing 'out/checkpoint-$1/state.txt' failed: File too large (the disk is full"; }
  cause_text="(the disk is full"
  compare=(--rows 13 --pvd '' --ignore "wall seconds,integration seconds,integration CPU seconds")
  index=
else
  limit=200000
  every=1
  scene_text='include %s/tests/active_fluid/restart.prm\nset Output directory = %s\nsubsection Mesh\n  set Initial global refinement = 4\nend\nsubsection Active fluid\n  subsection Time stepping\n    set Maximum steps = 16\n  end\n  subsection Checkpoint\n    set Every steps = 1\n    set Resume = auto\n  end\nend\n'
  cause() { echo "'out/checkpoint-$1/mesh_fixed.data' holds "; }
  cause_text="expected for 256 cells: it is truncated (the disk is full"
  compare=(--rows 17 --pvd solution.pvd --exact "Step,Rejected steps,Cells,Core nodes" --ignore "Wall time,Stokes iterations"
           --rtol 1e-6)
  index=solution.pvd
fi
scene() { printf "$scene_text" "$top" "$2" > "$1.prm"; } # NAME OUTPUT
scene full out_full
scene filling out
"$topofem" full.prm > full.log 2>&1 || { echo "FAIL: uninterrupted run"; tail -5 full.log; exit 1; }
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

fill_disk_after out/checkpoint $limit
[ $status -eq 2 ] || fail "exit code $status, expected 2 (failure while running)"
message=$(grep -m1 "writing the checkpoint of step" filling.log)
failed_step=$(echo "$message" | sed -n 's/.*writing the checkpoint of step \([0-9]*\).*/\1/p')
published=$(readlink out/checkpoint)
echo "$message" | grep -qF "$(cause "$failed_step")" && echo "$message" | grep -qF "$cause_text" ||
  fail "the message does not name the file and the cause: $(tail -2 filling.log)"
echo "$message" | grep -qF "the last complete checkpoint 'out/$published' stays" ||
  fail "the message does not name the checkpoint kept ($published)"
[ -n "$failed_step" ] && [ "$published" = "checkpoint-$((failed_step - every))" ] ||
  fail "published '$published' after the failed checkpoint of step '$failed_step'"
[ -f "out/$published/complete" ] || fail "the published checkpoint $published is not complete"
left=$(cd out && ls -d checkpoint-* | grep -vx "$published")
[ -z "$left" ] || fail "checkpoint directories left beside the published one: $left"
temporary=$(find out -name '.*.tmp*')
[ -z "$temporary" ] || fail "temporary files left: $temporary"
[ -z "$index" ] || indexed_frames_complete "out/$index"

"$topofem" filling.prm > resumed.log 2>&1 || fail "the run resumed from $published failed: $(tail -3 resumed.log)"
grep -qF "resumed from the checkpoint out/$published" resumed.log || fail "the run did not resume from $published"
/usr/bin/python3 "$top/tests/resume_check.py" out_full out "${compare[@]}" ||
  fail "the resumed run differs from the uninterrupted one"
[ $failures -eq 0 ] && echo "ok   stopped with exit 2: ${message:0:400}" && echo "ok   resumed from $published and finished"
[ $failures -eq 0 ]
