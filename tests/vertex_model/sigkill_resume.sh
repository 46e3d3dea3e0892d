#!/bin/bash
# The vertex model killed with SIGKILL at arbitrary moments (during steps, T1 transitions, frame
# writes and checkpoint writes) and resumed with Resume = auto until it finishes gives the
# uninterrupted run's statistics.csv bit for bit (every column but the three wall-time columns
# equal as text: the model is deterministic and the checkpoint holds the exact mesh
# connectivity, the noise generator's state and the loop's counters) and the same tissue.pvd, every
# frame it names complete. Then a resumed run with another traction, and Resume = true without a
# checkpoint, are refused naming the entry.
# Scene: sigkill_resume.prm (400 cells, explicit Euler: 1500 steps to t = 150, a row and frame every
# 2.5, a checkpoint every 10 steps); optionally another integrator, end time, the steps between
# two kills and more lines inside 'subsection Vertex model' (e.g. the tolerance). With Rosenbrock,
# at least one resumed run must have rebuilt the factorisation in use at its checkpoint (else the
# test would not exercise it).
# Usage: sigkill_resume.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY [INTEGRATOR END_TIME KILL_STEPS [LINES]]
source "$(dirname "$0")/../sigkill_resume_common.sh"
source "$(dirname "$0")/../restart_runs.sh"
here=$3
integrator=${4:-explicit Euler}
end_time=${5:-150}
kill_steps=${6:-150}
lines=${7:-}
sigkill_setup "$1" "$2"
run=("$topofem")
failures=0
scene() { # NAME OUTPUT [RESUME] [lines inside 'subsection Vertex model']
  printf 'include %s/sigkill_resume.prm\nset Output directory = %s\nsubsection Vertex model\n  subsection Time stepping\n    set Integrator = %s\n    set End time = %s\n  end\n  subsection Checkpoint\n    set Resume = %s\n  end\n%b\n%b\nend\n' \
    "$here" "$2" "$integrator" "$end_time" "${3:-auto}" "$lines" "${4:-}" > "$1.prm"
}
scene full out_full
scene killed out_killed
"$topofem" full.prm > full.log 2>&1 || { echo "FAIL: uninterrupted run"; cat full.log; exit 1; }
# Each attempt is killed once it has published checkpoints KILL_STEPS beyond the last attempt's.
sigkill_attempts killed.prm out_killed $kill_steps 0 0.03 0.07 0.01 0.05 0.09 0.02 0.12 0.04 0.15 0 0 0 0 0 0 0 0 0 0
sigkill_compare out_full out_killed --rows $(( (end_time * 2) / 5 + 1 )) --pvd tissue.pvd \
  --ignore "wall seconds,integration seconds,integration CPU seconds" || failures=$((failures + 1))
if [ "$integrator" = Rosenbrock ] && ! grep -q "the first step after the resume continued with the rebuilt factorisation" killed.log; then
  echo "FAIL: no resumed run continued with a factorisation kept from before its checkpoint"; failures=$((failures + 1))
fi
t1=$(tail -1 out_killed/statistics.csv | cut -d, -f17)
[ "${t1%.*}" -gt 0 ] 2>/dev/null || { echo "FAIL: no T1 transitions ($t1): the test would not exercise them"; failures=$((failures + 1)); }
scene changed out_killed true '  subsection Activity\n    set Traction = 0.1\n  end'
restart_refused changed "entry 'Vertex model/Checkpoint/Resume'" "Vertex model/Activity/Traction: checkpoint '0.05', scene '0.1'"
scene missing out_missing true
restart_refused missing "entry 'Vertex model/Checkpoint/Resume'" "holds no complete checkpoint"
echo "T1 transitions in the run: $t1"
restart_finish
