#!/bin/sh
# E2 (verification.md §E): IMEX BDF2 against explicit ABM2 on the stiff case of
# tests/active_fluid/e2_small_rotational_viscosity.prm (gamma/eta = 1e-4, the
# oblique A1 mode decays at ~2e4), here to t = 1e-4 (two e-folds: the amplitude,
# 1e-4 at t = 0, stays well above the absolute tolerances, which at the test's
# t = 5e-4, amplitude 5e-9, it does not), a sweep of tolerances per integrator.
# Error: the final mode amplitude against a reference run on the same mesh
# (IMEX, tolerance 1e-12), i.e. the time error only; cost: the run's
# wall time from its statistics (start-up excluded). stiff_e2.py interpolates
# the IMEX time at the error of each explicit run.
# Usage: benchmarks/active_fluid/stiff_e2.sh [build dir]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
out=$here/results/stiff_e2
mkdir -p "$out"
run() { # name integrator tolerance
  dir=$out/$1
  mkdir -p "$dir"
  cat > "$dir/run.prm" <<PRM
include $here/../../tests/active_fluid/e2_small_rotational_viscosity.prm
set Output directory = $dir
subsection Active fluid
  subsection Time stepping
    set Integrator = $2
    set Tolerance = $3
    set End time = 1e-4
  end
end
PRM
  "$build/topofem" "$dir/run.prm" > "$dir/stdout.txt" 2>&1
}
run reference "IMEX BDF2" 1e-12
for tol in 1e-8 1e-9 1e-10; do
  run imex_$tol "IMEX BDF2" $tol
done
for tol in 1e-8 1e-10; do
  run explicit_$tol "explicit ABM2" $tol
done
/usr/bin/python3 "$here/stiff_e2.py" "$out"
