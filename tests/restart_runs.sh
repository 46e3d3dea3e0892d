# Sourced by the checkpoint/restart tests (tests/active_fluid/restart.sh, tests/active_nematic/restart.sh,
# tests/stokes/restart_moving.sh). restart_setup TOPOFEM WORK SOURCE [MPIRUN...] sets topofem,
# work, here, run (the command, with MPIRUN), failures = 0 and enters a fresh WORK.
# run_full_half_resume runs full.prm, half.prm, resume.prm (written by the caller) in this
# order, stops on a failed run, and counts a failure if the resumed run did not resume.
restart_setup() {
  topofem=$1
  work=$2
  here=$3
  shift 3
  run=("$@" "$topofem")
  failures=0
  rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
}
run_full_half_resume() {
  for s in full half resume; do
    "${run[@]}" $s.prm > $s.log 2>&1 || { echo "FAIL: $s run"; cat $s.log; exit 1; }
  done
  grep -q "resumed from the checkpoint" resume.log || { echo "FAIL: the resumed run did not resume"; failures=$((failures + 1)); }
}
# restart_refused NAME TEXT...: NAME.prm must be refused (non-zero exit) with every TEXT in
# its message; a failure is counted otherwise.
restart_refused() {
  local name=$1
  shift
  if "${run[@]}" "$name.prm" > "$name.log" 2>&1; then
    echo "FAIL: $name.prm ran"; failures=$((failures + 1)); return
  fi
  for text in "$@"; do
    grep -qF -- "$text" "$name.log" || { echo "FAIL: $name.log lacks '$text'"; cat "$name.log"; failures=$((failures + 1)); return; }
  done
  echo "ok   $name.prm refused: $(head -c 300 "$name.log")"
}
# restart_no_checkpoint NAME OUTPUT: NAME.prm (Resume = true, OUTPUT absent) must be refused
# because OUTPUT holds no checkpoint, and write nothing; a failure is counted otherwise.
restart_no_checkpoint() {
  if ! "${run[@]}" "$1.prm" > "$1.log" 2>&1 && grep -qF "holds no complete checkpoint" "$1.log" && [ ! -e "$2" ]; then
    echo "ok   no checkpoint refused: $(head -c 300 "$1.log")"
  else
    echo "FAIL: Resume = true without a checkpoint"; cat "$1.log"; failures=$((failures + 1))
  fi
}
# restart_same_scalars FULL RESTARTED FIELD: the final checkpoints' state.txt of both output
# directories must be equal as text but field FIELD of line 1 (the wall time); a failure is
# counted otherwise.
restart_same_scalars() {
  local a b
  a=$(awk -v f="$3" 'NR == 1 { $f = "" } { print }' "$1/checkpoint/state.txt")
  b=$(awk -v f="$3" 'NR == 1 { $f = "" } { print }' "$2/checkpoint/state.txt")
  if [ -n "$a" ] && [ "$a" = "$b" ]; then
    echo "ok   final checkpoint scalars identical: $(echo "$a" | tr "\n" " " | head -c 200)"
  else
    echo "FAIL: final checkpoint scalars differ"; echo "$a"; echo "$b"; failures=$((failures + 1))
  fi
}
# Prints the failure count and exits with it (0: success).
restart_finish() {
  echo "$failures failure(s)"
  [ "$failures" -eq 0 ]
  exit
}
