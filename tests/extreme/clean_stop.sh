#!/bin/bash
# A run that must stop cleanly: exit code 2 (failure while running), a message holding every
# PATTERN, and no NaN or infinity in anything it wrote (check_extreme.py finite-data).
# Usage: clean_stop.sh TOPOFEM SCENE WORK_DIRECTORY PATTERN...
topofem=$1
scene=$2
work=$3
shift 3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
printf 'include %s\nset Output directory = out\n' "$scene" > run.prm
"$topofem" run.prm > run.log 2>&1
status=$?
failures=0
[ "$status" = 2 ] || { echo "FAIL: exit code $status, expected 2"; failures=$((failures + 1)); }
for pattern in "$@"; do
  grep -qF -- "$pattern" run.log || { echo "FAIL: the message lacks '$pattern'"; failures=$((failures + 1)); }
done
[ $failures -eq 0 ] || tail -5 run.log
(cd out && /usr/bin/python3 "$(dirname "$0")/check_extreme.py" finite-data) || failures=$((failures + 1))
[ $failures -eq 0 ] && echo "ok   clean stop: $(grep -m1 'error' run.log | cut -c1-300)"
[ $failures -eq 0 ]
