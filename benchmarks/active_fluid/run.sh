#!/bin/sh
# Error against run time for TopoSPAM's periodic cases M1/M2 (t = 0.5):
# mesh levels 2..5 (Q2) x integrators, each compared at the nodes of the coarse
# mesh with a reference (level 6, IMEX, tolerance 1e-8). Results in results/,
# summary and plot by summarize.py. Usage: benchmarks/active_fluid/run.sh [build dir]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
out=$here/results
mkdir -p "$out"
run() { # case dmu level integrator tolerance
  dir=$out/$1_L$3_$4_$5
  mkdir -p "$dir"
  cat > "$dir/run.prm" <<PRM
include $here/../../prm/periodic_topospam.prm
set Output directory = $dir
subsection Mesh
  set Initial global refinement = $3
end
subsection Active fluid
  subsection Physics
    set dmu = $2
  end
  subsection Time stepping
    set Integrator = $(echo $4 | sed 's/_/ /')
    set Tolerance = $5
  end
  subsection Output
    set Fields = polarity, velocity
    set Interval = 10
  end
end
PRM
  "$build/topofem" "$dir/run.prm" > "$dir/stdout.txt" 2>&1
}
for case in M1:0 M2:2; do
  name=${case%%:*}; dmu=${case##*:}
  run $name $dmu 6 IMEX_BDF2 1e-8
  for level in 2 3 4 5; do
    run $name $dmu $level IMEX_BDF2 1e-5
    run $name $dmu $level explicit_ABM2 1e-5
  done
done
/usr/bin/python3 "$here/summarize.py" "$out"
