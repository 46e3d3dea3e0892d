#!/bin/sh
# Cost per time step of the 3D active fluid against DoFs (levels 2..5 of a periodic cube,
# 4 fixed IMEX steps each, one process), and strong scaling 1 -> 2 processes at levels 4 and 5.
# Results in results/<run>/ and results/summary.csv (summarize.py); numbers in
# doc/performance.md. Needs a quiet machine. Usage: benchmarks/active_fluid_3d/run.sh [build dir] [max level]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
max_level=${2:-5}
out=$here/results
mkdir -p "$out"
run() { # name level nproc
  dir=$out/$1
  mkdir -p "$dir"
  cat > "$dir/run.prm" <<PRM
include $here/scene.prm
set Output directory = $dir
subsection Mesh
  set Initial global refinement = $2
end
PRM
  # GNU time (Debian package 'time', scripts/setup --benchmarks) reports the peak memory.
  timer=""
  [ -x /usr/bin/time ] && timer="/usr/bin/time -v -o $dir/time.txt"
  if [ "$3" = 1 ]; then
    $timer "$build/topofem" "$dir/run.prm" > "$dir/stdout.txt" 2>&1
  else
    $timer mpirun --allow-run-as-root --oversubscribe -np "$3" "$build/topofem" "$dir/run.prm" > "$dir/stdout.txt" 2>&1
  fi
}
level=2
while [ $level -le $max_level ]; do
  run L${level}_np1 $level 1
  level=$((level + 1))
done
run L4_np2 4 2
[ $max_level -ge 5 ] && run L5_np2 5 2
/usr/bin/python3 "$here/summarize.py" "$out"
