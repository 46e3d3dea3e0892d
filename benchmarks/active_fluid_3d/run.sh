#!/bin/sh
# Cost per time step of the 3D active fluid against DoFs (levels 2..5 of a periodic cube,
# 4 fixed IMEX steps each, one process), strong scaling 1 -> 2 processes at levels 4 and 5, and
# the 1M-DoF target size (27^3 cells, 1,020,202 DoFs) on 2 processes, all with one AMG V-cycle
# for the velocity block; levels 3-5 and the 1M-DoF cube again with the velocity block solved by
# inner CG (Solver/Velocity block = CG, the 3D default of the active fluid since 2026-12-17).
# Results in results/<run>/ and results/summary.csv (summarize.py); numbers in
# doc/performance.md. Needs a quiet machine. Usage: benchmarks/active_fluid_3d/run.sh [build dir] [max level]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
max_level=${2:-5}
out=$here/results
mkdir -p "$out"
run() { # name level nproc [subdivisions per direction] [velocity block: V-cycle|CG]
  dir=$out/$1
  mkdir -p "$dir"
  cat > "$dir/run.prm" <<PRM
include $here/scene.prm
set Output directory = $dir
subsection Mesh
  set Initial global refinement = $2
  subsection Box
    set Subdivisions = ${4:-1}, ${4:-1}, ${4:-1}
  end
end
subsection Active fluid
  subsection Solver
    set Velocity block = ${5:-V-cycle}
  end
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
[ $max_level -ge 5 ] && run L5_np2 5 2 && run S27_np2 0 2 27
# The velocity block solved by inner CG: flat outer iterations.
run L3_np1_cg 3 1 1 CG
run L4_np1_cg 4 1 1 CG
[ $max_level -ge 5 ] && run S27_np2_cg 0 2 27 CG
[ $max_level -ge 5 ] && run L5_np2_cg 5 2 1 CG
/usr/bin/python3 "$here/summarize.py" "$out"
