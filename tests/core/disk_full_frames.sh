#!/bin/bash
# A disk that fills up while a surface model writes its frames. Once the first frame is
# published, the run's file-size limit is lowered below a frame's size (prlimit; SIGXFSZ
# ignored, so writes fail with EFBIG). The next frame write fails: the run must stop with exit
# code 2 and a message naming that frame and the cause; every frame the index (.pvd) names must
# be complete, and no temporary file may be left.
# - vertex model: tests/vertex_model/sigkill_resume.prm, a frame every 1000 steps (146 kB), no
#   checkpoints, limit 100 kB: frames/tissue_00001.vtp fails.
# - spring lattice: tests/spring_lattice/sigkill_resume.prm, a frame every 6000 iterations
#   (645 kB), no checkpoints, limit 300 kB: relaxation/frame_0001.vtp fails.
# Usage: disk_full_frames.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY MODEL
source "$(dirname "$0")/disk_full_common.sh"
topofem=$1
work=$2
top=$3
model=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
case "$model" in
  "vertex model")
    scene='include %s/tests/vertex_model/sigkill_resume.prm\nset Output directory = out\nsubsection Vertex model\n  subsection Output\n    set Frame interval = 100\n  end\n  subsection Checkpoint\n    set Every steps = 0\n  end\nend\n'
    first=out/frames/tissue_00000.vtp next=frames/tissue_00001.vtp index=out/tissue.pvd limit=100000 ;;
  "spring lattice")
    scene='include %s/tests/spring_lattice/sigkill_resume.prm\nset Output directory = out\nsubsection Spring lattice\n  subsection Output\n    set Frame interval = 6000\n  end\n  subsection Checkpoint\n    set Every steps = 0\n  end\nend\n'
    first=out/relaxation/frame_0000.vtp next=relaxation/frame_0001.vtp index=out/relaxation.pvd limit=300000 ;;
  *) echo "unknown model '$model'"; exit 1 ;;
esac
printf "$scene" "$top" > filling.prm
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
fill_disk_after "$first" $limit
[ $status -eq 2 ] || fail "exit code $status, expected 2 (failure while running)"
grep -qF "$next" filling.log && grep -qF "the disk is full" filling.log ||
  fail "the message does not name the frame $next and the cause: $(tail -3 filling.log)"
temporary=$(find out -name '.*.tmp*' -o -name '*.tmp')
[ -z "$temporary" ] || fail "temporary files left: $temporary"
indexed_frames_complete "$index"
[ $failures -eq 0 ] && echo "ok   stopped with exit 2: $(grep -m1 "$next" filling.log | cut -c1-300)"
[ $failures -eq 0 ]
