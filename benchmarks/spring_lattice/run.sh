#!/bin/bash
# Spring-lattice performance: the TopoSPAM dome per relaxer to TopoSPAM's residual, and the cost
# per evaluation and per L-BFGS iteration from 1e3 to 1.2e6 springs (about 2 minutes, 1 core).
# Usage: benchmarks/spring_lattice/run.sh [--quick]   report in output/benchmark_spring_lattice/
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${TOPOFEM_BUILD_DIR:-$top/build}
"$top/scripts/build" > /dev/null
mkdir -p "$top/output/benchmark_spring_lattice"
cd "$top/output/benchmark_spring_lattice"
"$build/tests/spring_lattice/test_lattice_benchmark" "$@"
echo "report: $PWD/lattice_benchmark.md"
