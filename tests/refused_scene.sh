# Sourced by the bad-input tests. refused NAME PATTERN...: runs "$topofem" on
# NAME.prm, which must exit non-zero, print every pattern and leave out_NAME
# unwritten; counts failures in $failures.
refused() {
  local name=$1
  shift
  "$topofem" "$name.prm" > "$name.out" 2>&1
  local rc=$?
  local ok=1
  [ $rc -ne 0 ] || { echo "FAIL $name: exit code 0"; ok=0; }
  for pattern in "$@"; do
    grep -qF -- "$pattern" "$name.out" || { echo "FAIL $name: message lacks '$pattern'"; ok=0; }
  done
  [ ! -e "out_$name" ] || { echo "FAIL $name: wrote into its output directory"; ok=0; }
  if [ $ok = 1 ]; then echo "ok   $name: $(head -c 400 "$name.out")"; else cat "$name.out"; failures=$((failures + 1)); fi
}

# fresh_work_directory DIR: the cases run in a new, empty DIR; no failures yet.
fresh_work_directory() {
  rm -rf "$1" && mkdir -p "$1" && cd "$1" || exit 1
  failures=0
}
