#!/bin/sh
# E2 (verification.md §E): IMEX BDF2 against explicit ABM2 on the stiff case of
# tests/active_fluid/e2_small_rotational_viscosity.prm (gamma/eta = 1e-4, the
# oblique A1 mode decays at ~2e4), here to t = 1e-4 (two e-folds: the amplitude,
# 1e-4 at t = 0, stays well above the absolute tolerances, which at the test's
# t = 5e-4, amplitude 5e-9, it does not).
# Per mesh level (4: 16^2 Q2 cells, 5: 32^2) a sweep of tolerances per
# integrator; errors in stiff_e2.py:
#  - time error: the final mode amplitude against a reference run on the same
#    mesh (IMEX BDF3, tolerance 1e-13), and for each explicit run the IMEX wall
#    time at the same time error;
#  - total error: against the exact A1 solution 1e-4 exp(sigma t) (space and
#    time; below ~1e-4 the space error of level 5 dominates).
# Cost: each run's wall time from its statistics (start-up excluded).
# Usage: benchmarks/active_fluid/stiff_e2.sh [build dir]   (about 8 min)
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
out=$here/results/stiff_e2
mkdir -p "$out"
run() { # name level integrator tolerance [extra Time stepping line]
  dir=$out/$1
  mkdir -p "$dir"
  cat > "$dir/run.prm" <<PRM
include $here/../../tests/active_fluid/e2_small_rotational_viscosity.prm
set Output directory = $dir
subsection Mesh
  set Initial global refinement = $2
end
subsection Active fluid
  subsection Time stepping
    set Integrator = $3
    set Tolerance = $4
    set End time = 1e-4
    ${5:-}
  end
end
PRM
  "$build/topofem" "$dir/run.prm" > "$dir/stdout.txt" 2>&1
}
for level in 4 5; do
  run L${level}_reference_1e-13 $level "IMEX BDF3" 1e-13
  for tol in 1e-9 1e-10 1e-11; do
    run L${level}_bdf2_$tol $level "IMEX BDF2" $tol
  done
  for tol in 1e-9 1e-10 1e-11 1e-12; do
    run L${level}_bdf3_$tol $level "IMEX BDF3" $tol
  done
  run L${level}_explicit_1e-8 $level "explicit ABM2" 1e-8
  run L${level}_explicitPI_1e-8 $level "explicit ABM2" 1e-8 "set Step control = PI"
done
/usr/bin/python3 "$here/stiff_e2.py" "$out"
