#!/usr/bin/env bash
# Fuzzes the scene-file front end for a bounded time (libFuzzer with AddressSanitizer and
# UndefinedBehaviorSanitizer, Debian's clang), starting from every scene of prm/ and tests/.
# Crashes land in benchmarks/fuzz/results/crash-*; a fixed crash is kept as a regression test
# in tests/core/fuzz_regressions/ (run by core_fuzz_regressions).
# Usage: benchmarks/fuzz/run.sh [seconds, default 300] [build dir, default build]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
seconds=${1:-300}
build=${2:-$top/build}
out=$here/results
mkdir -p "$out/corpus"
"$top/scripts/setup" --benchmarks > /dev/null

# The declarations: parameters.json of a run (any scene writes one before it starts).
decl=$out/parameters.json
if [ ! -f "$decl" ] || [ "$build/topofem" -nt "$decl" ]; then
  tmp=$(mktemp -d)
  printf 'set Model = Stokes\nset Dimension = 2\nset Output directory = %s\nsubsection Stokes\n  subsection Mesh refinement\n    set Cycles = 1\n  end\nend\n' "$tmp/run" > "$tmp/scene.prm"
  "$build/topofem" "$tmp/scene.prm" > /dev/null 2>&1 || true
  cp "$tmp/run/parameters.json" "$decl"
  rm -rf "$tmp"
fi

# The harness, with only the core's scene reader instrumented.
binary=$out/fuzz_scene_file
if [ ! -x "$binary" ] || [ "$here/fuzz_scene_file.cc" -nt "$binary" ] || [ "$top/source/core/scene_file.cc" -nt "$binary" ] || [ "$top/source/core/input_file.cc" -nt "$binary" ]; then
  clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -DBOOST_NO_AUTO_PTR -I"$top/include" -isystem /usr/lib/x86_64-linux-gnu/openmpi/include \
    -isystem /usr/lib/x86_64-linux-gnu/openmpi/include/openmpi -isystem /usr/include/trilinos \
    -DTOPOFEM_SOURCE_DIR=\"$top\" "$here/fuzz_scene_file.cc" "$top/source/core/scene_file.cc" "$top/source/core/input_file.cc" -o "$binary" -ldeal.ii -lmpi -ltrilinos_teuchoscomm -ltrilinos_teuchoscore
fi

# Seeds: the scenes users run and the test scenes.
for f in "$top"/prm/*.prm "$top"/tests/*/*.prm; do cp "$f" "$out/corpus/$(basename "$(dirname "$f")")_$(basename "$f")"; done
cd "$out"
TOPOFEM_FUZZ_DECLARATIONS=$decl ASAN_OPTIONS=detect_leaks=0 \
  "$binary" -max_total_time="$seconds" -max_len=4096 -timeout=10 corpus 2>&1 | tail -25 | tee fuzz.log
