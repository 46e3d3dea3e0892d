#!/bin/bash
# Runs the Stokes benchmarks (Release build) and prints DoFs/s per phase.
# Usage: benchmarks/stokes/run.sh [NPROC]      results in output/benchmark_stokes_{2d,3d}/
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
"$top/scripts/setup" --benchmarks
"$top/scripts/build" > /dev/null
np=${1:-1}
cd "$top"
for d in 2d 3d; do
  mpirun --allow-run-as-root --oversubscribe -np "$np" build/topofem benchmarks/stokes/topofem_step56_$d.prm
  /usr/bin/python3 benchmarks/stokes/summarize.py output/benchmark_stokes_$d/convergence.csv
  cp output/benchmark_stokes_$d/convergence.csv benchmarks/stokes/results/topofem_$d.csv
  mpirun --allow-run-as-root --oversubscribe -np "$np" /usr/bin/python3 benchmarks/stokes/fenicsx_stokes.py --dim ${d%d}
done
/usr/bin/python3 benchmarks/stokes/plot_comparison.py
