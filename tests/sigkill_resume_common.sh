# Sourced by the SIGKILL tests (tests/active_fluid/sigkill_resume.sh, tests/stokes/sigkill_resume_moving.sh,
# tests/vertex_model/sigkill_resume.sh): a run killed at arbitrary moments and resumed with
# Resume = auto until it finishes must give the uninterrupted run's statistics and frames.
#
# sigkill_setup TOPOFEM WORK: sets topofem and enters a fresh WORK.
# sigkill_attempts SCENE OUTPUT STEPS OFFSET...: runs SCENE (writing OUTPUT, checkpoints with
#   Resume = auto) once per OFFSET; each attempt is killed with SIGKILL OFFSET seconds after it
#   has published STEPS more checkpoint steps than the previous attempt left (the offsets walk
#   through the phases of a step: solves, frame writes, checkpoint writes), until an attempt
#   finishes on its own. Sets kills; exits with a failure if a resumed run fails, if fewer than
#   two attempts were killed, or if none resumed.
# sigkill_compare FULL KILLED ARGS...: tests/resume_check.py on the two output directories.
sigkill_setup() {
  topofem=$1
  rm -rf "$2" && mkdir -p "$2" && cd "$2" || exit 1
}
sigkill_checkpoint_step() { # OUTPUT: the step of its published checkpoint (0: none)
  local c
  c=$(readlink "$1/checkpoint" 2>/dev/null) || { echo 0; return; }
  c=${c#checkpoint-}
  echo "${c%-b}"
}
sigkill_attempts() {
  local scene=$1 output=$2 steps=$3 offset target pid finished=0
  shift 3
  kills=0
  for offset in "$@"; do
    target=$(( $(sigkill_checkpoint_step "$output") + steps ))
    "$topofem" "$scene" >> killed.log 2>&1 &
    pid=$!
    while kill -0 $pid 2>/dev/null && [ "$(sigkill_checkpoint_step "$output")" -lt $target ]; do sleep 0.01; done
    sleep "$offset"
    if kill -9 $pid 2>/dev/null; then
      wait $pid 2>/dev/null
      kills=$((kills + 1))
      echo "killed $offset s after checkpoint $target: last complete checkpoint $(sigkill_checkpoint_step "$output")"
    else
      wait $pid || { echo "FAIL: the resumed run failed"; tail -20 killed.log; exit 1; }
      finished=1
      break
    fi
  done
  [ $finished -eq 1 ] || { echo "FAIL: the run did not finish within $# attempts"; exit 1; }
  [ $kills -ge 2 ] || { echo "FAIL: only $kills kills: the test did not interrupt the run"; exit 1; }
  grep -q "resumed from the checkpoint" killed.log || { echo "FAIL: no run resumed"; exit 1; }
}
sigkill_compare() {
  /usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/resume_check.py" "$@" --kills $kills
}
