#!/bin/bash
# Checkpoint/restart of the Stokes model on a moving mesh: a run to t = 0.2 against a run to
# t = 0.1 (checkpoints every 5 steps) and a restart from its checkpoint (Resume = true) to 0.2.
# The statistics must be identical row by row in every column but the wall time, and the frame
# index (solution.pvd) the same frames: the restart reproduces the run bit for bit. Then a
# restart with another surface tension is refused naming the entry, and checkpoints on a steady
# run are refused.
# Usage: restart_moving.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY [MPIRUN...]
source "$(dirname "$0")/../restart_runs.sh"
restart_setup "$@"
shift 3
scene() { # NAME OUTPUT END_TIME [extra lines inside 'subsection Stokes']
  printf 'include %s/restart_moving.prm\nset Output directory = %s\nsubsection Stokes\n  subsection Moving mesh\n    set End time = %s\n  end\n%b\nend\n' \
    "$here" "$2" "$3" "${4:-}" > "$1.prm"
}
scene full out_full 0.2
scene half out_restart 0.1
scene resume out_restart 0.2 '  subsection Checkpoint\n    set Resume = true\n  end'
run_full_half_resume
/usr/bin/python3 - out_full out_restart <<'PY' || failures=$((failures + 1))
import csv, re, sys
a, b = (list(csv.DictReader(open(f"{d}/statistics.csv"))) for d in sys.argv[1:3])
assert len(a) == len(b) == 21, f"{len(a)} and {len(b)} rows, 21 expected"
cells = [c for c in a[0] if c != "Wall time"]
differ = [(r["Step"], c, r[c], s[c]) for r, s in zip(a, b) for c in cells if r[c] != s[c]]
assert not differ, f"differences: {differ[:5]}"
frames = [re.findall(r'timestep="([^"]+)"', open(f"{d}/solution.pvd").read()) for d in sys.argv[1:3]]
assert frames[0] == frames[1] and len(frames[0]) == 5, f"frames {frames}"
print(f"ok   restart: {len(a)} rows x {len(cells)} columns identical; frames at t = {', '.join(frames[0])}")
PY
[ $# -gt 0 ] && restart_finish # the refusals are the same on any number of processes: checked serially only
scene changed out_restart 0.3 '  subsection Moving mesh\n    set Surface tension = 2\n  end\n  subsection Checkpoint\n    set Resume = true\n  end'
restart_refused changed "entry 'Stokes/Checkpoint/Resume'" "Stokes/Moving mesh/Surface tension: checkpoint '1', scene '2'"
printf 'include %s/../stokes/common.prm\nset Output directory = steady\nsubsection Stokes\n  subsection Checkpoint\n    set Every steps = 1\n  end\nend\n' "$here" > steady.prm
restart_refused steady "Stokes/Checkpoint/Every steps" "only Stokes runs with a time loop"
[ ! -e steady ] || { echo "FAIL: the refused steady run wrote its output directory"; failures=$((failures + 1)); }
restart_finish
