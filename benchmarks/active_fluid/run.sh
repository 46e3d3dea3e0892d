#!/bin/sh
# Error against run time for TopoSPAM's periodic cases M1/M2 (t = 0.5) and the
# Ramaswamy dish (prm/ramaswamy2015_dish.prm, here to t = 2): mesh levels x
# element degree (Q2/Q1 flow with Q2 polarity, Q3/Q2 with Q3) x integrator x
# tolerance, each run's p and v at the final time compared at the mesh
# vertices it shares with a reference (level 6, Q3, IMEX BDF3, tolerance
# 1e-9). Results in results/, summary and plot by summarize.py (M1 and M2:
# about 40 min). The dish is opt-in: its level-6 reference takes hours, and
# levels 2-4 do not resolve it (v errors 0.4-2.4 at t = 0.5 against level 5).
# Usage: benchmarks/active_fluid/run.sh [build dir] [case ...]   (cases: M1 M2 dish; default M1 M2)
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
[ $# -gt 0 ] && shift
cases=${*:-M1 M2}
out=$here/results
mkdir -p "$out"
run() { # case level degree integrator tolerance [step control]
  name=$1_L$2_Q$3_$(echo $4 | tr -d ' ')_$5
  dir=$out/$name
  [ -f "$dir/statistics.csv" ] && return 0 # already run (delete the directory to rerun)
  mkdir -p "$dir"
  case $1 in
    M1) scene="include $here/../../prm/periodic_topospam.prm"; physics="set dmu = 0"; end=0.5 ;;
    M2) scene="include $here/../../prm/periodic_topospam.prm"; physics="set dmu = 2"; end=0.5 ;;
    dish) scene="include $here/../../prm/ramaswamy2015_dish.prm"; physics=""; end=2 ;;
  esac
  cat > "$dir/run.prm" <<PRM
$scene
set Output directory = $dir
subsection Mesh
  set Initial global refinement = $2
end
subsection Active fluid
  set Polarity degree = $3
  set Velocity degree = $3
  subsection Physics
    $physics
  end
  subsection Postprocessors
    set Count defects = false
  end
  subsection Time stepping
    set Integrator = $4
    set Tolerance = $5
    set End time = $end
    set Step control = ${6:-I}
  end
  subsection Output
    set Fields = polarity, velocity
    set Interval = 100
  end
end
PRM
  "$build/topofem" "$dir/run.prm" > "$dir/stdout.txt" 2>&1 || echo "run $name failed (see $dir/stdout.txt)"
}
for case in $cases; do
  run $case 6 3 "IMEX BDF3" 1e-9
  for degree in 2 3; do
    levels="2 3 4 5"
    [ $degree = 3 ] && levels="2 3 4"
    for level in $levels; do
      for tol in 1e-4 1e-6 1e-8; do
        run $case $level $degree "IMEX BDF2" $tol
        run $case $level $degree "IMEX BDF3" $tol
      done
      run $case $level $degree "explicit ABM2" 1e-5 PI
    done
  done
done
/usr/bin/python3 "$here/summarize.py" "$out"
