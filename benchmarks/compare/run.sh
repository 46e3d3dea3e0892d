#!/bin/sh
# Cross-resolution study for TopoSPAM's periodic M1/M2 cases at t = 0.5 (issue 6):
# every TopoFEM run of benchmarks/active_fluid (mesh levels 2..5, IMEX BDF2 and
# explicit ABM2) and TopoSPAM's Gd = 36 and 54 frames, each against the finest
# TopoFEM run (level 6, IMEX, tolerance 1e-8), with `set Model = compare`: the
# reference is evaluated at the particles (TopoSPAM) or at the nodes of the
# coarser run (TopoFEM). Run times: TopoFEM's statistics, TopoSPAM's stdout.txt.
# Needs benchmarks/active_fluid/results (benchmarks/active_fluid/run.sh makes them).
# Usage: benchmarks/compare/run.sh [build dir]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
runs=$here/../active_fluid/results
ref=$here/../../../shared/reference/topospam/active_fluid_2d
out=$here/results
mkdir -p "$out"
[ -d "$runs/M1_L6_IMEX_BDF2_1e-8" ] || { echo "no $runs/M1_L6_IMEX_BDF2_1e-8: run benchmarks/active_fluid/run.sh first"; exit 1; }
compare() { # name meshfree-file time reference-run fields
  dir=$out/$1
  mkdir -p "$dir"
  cat > "$dir/run.prm" <<PRM
set Model = compare
set Dimension = 2
set Output directory = $dir
subsection Compare
  subsection Meshfree
    set File = $2
    set Time = $3
  end
  subsection FEM
    set Source = output
    set File = $4/solution.pvd
    set Periodic = true
  end
  set Fields = $5
  # A uniform velocity is a null mode on the periodic domain (TopoSPAM drifts).
  set Up to a constant = velocity
  set Maps = false
end
PRM
  "$build/topofem" "$dir/run.prm" > "$dir/stdout.txt" 2>&1
}
for case in M1 M2; do
  reference=$runs/${case}_L6_IMEX_BDF2_1e-8
  for gd in 36 54; do
    compare ${case}_TopoSPAM_Gd$gd "$ref/${case}_Gd$gd/Polar_Last.pvtp" 0.5 "$reference" \
      "polarity: 00-Polarization; velocity: 01-Velocity"
  done
  for run in "$runs/${case}"_L[2-5]_*; do
    last=$(ls "$run"/solution/*.pvtu | tail -n 1)
    compare "${case}_TopoFEM_$(basename "$run" | cut -d_ -f2-)" "$last" file "$reference" "polarity; velocity"
  done
done
/usr/bin/python3 "$here/summarize.py" "$out" "$runs" "$ref"
