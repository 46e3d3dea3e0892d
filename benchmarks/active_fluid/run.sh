#!/bin/sh
# Error against run time for TopoSPAM's periodic cases M1/M2 and the Ramaswamy
# dish (prm/ramaswamy2015_dish.prm), all at t = 0.5: mesh levels x element
# degree (Q2/Q1 flow with Q2 polarity, Q3/Q2 with Q3) x integrator x
# tolerance, each run's p and v at the final time compared at the mesh
# vertices it shares with a reference (level 6, Q3, IMEX BDF3; tolerance 1e-9
# for M1/M2, 1e-8 for the dish, whose start-up transient needs steps of 5e-5
# at 1e-9). Results in results/, summary and plot by summarize.py (M1 and M2:
# about 40 min each, the dish about 1 h). The dish sweep starts at level 4 in
# Q2 (level 3: v error 1.4, it resolves nothing) and level 3 in Q3.
# Usage: benchmarks/active_fluid/run.sh [build dir] [case ...]   (cases: M1 M2 dish; default all)
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
[ $# -gt 0 ] && shift
cases=${*:-M1 M2 dish}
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
    dish) scene="include $here/../../prm/ramaswamy2015_dish.prm"; physics=""; end=0.5 ;;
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
  if [ $case = dish ]; then run $case 6 3 "IMEX BDF3" 1e-8; else run $case 6 3 "IMEX BDF3" 1e-9; fi
  for degree in 2 3; do
    case $case/$degree in
      dish/2) levels="4 5 6" ;;
      dish/3) levels="3 4 5" ;;
      */2) levels="2 3 4 5" ;;
      */3) levels="2 3 4" ;;
    esac
    for level in $levels; do
      for tol in 1e-4 1e-6 1e-8; do
        run $case $level $degree "IMEX BDF2" $tol
        run $case $level $degree "IMEX BDF3" $tol
      done
      # Explicit ABM2 is stability-limited (dt ~ gamma h^2/K): on the dish's finest
      # meshes (Q2 level 6, Q3 level 5) that is ~10^4 steps, hours; it stops one level below.
      case $case/Q$degree/L$level in dish/Q2/L6 | dish/Q3/L5) continue ;; esac
      run $case $level $degree "explicit ABM2" 1e-5 PI
    done
  done
done
/usr/bin/python3 "$here/summarize.py" "$out"
