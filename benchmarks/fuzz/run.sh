#!/usr/bin/env bash
# Fuzzes TopoFEM's input readers for a bounded time each (libFuzzer with AddressSanitizer and
# UndefinedBehaviorSanitizer, Debian's clang): the scene-file front end and every file reader.
# Each harness is built from its fuzz_*.cc and only the sources of the reader it drives (those
# instrumented), linked against the installed libraries; seeds are the repository's real files
# (prm/, tests/, ../shared/reference/) and the hand-made ones of seeds/<target>/.
# Crashes (and hangs, out-of-memory inputs) land in results/artifacts/<target>/; a fixed crash is kept as a regression input in
# tests/core/fuzz_regressions/ (run by core_fuzz_regressions). Per target: results/<target>.log,
# and one line "target seconds inputs edges crashes" in results/summary.txt.
# Usage: benchmarks/fuzz/run.sh [seconds per target, default 300; 0: build, and run the corpus once]
#                               [build dir, default build]
#                               [target ...; default all: scene_file meshfree_text meshfree_vtk
#                                polarity_file vertex_tissue vertex_checkpoint spring_lattice fingerprint]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
seconds=${1:-300}
build=${2:-$top/build}
shift $(($# < 2 ? $# : 2))
targets=${*:-scene_file meshfree_text meshfree_vtk polarity_file vertex_tissue vertex_checkpoint spring_lattice fingerprint}
out=$here/results
reference=$top/../shared/reference/topospam
mkdir -p "$out"
"$top/scripts/setup" --benchmarks > /dev/null

mpi="-isystem /usr/lib/x86_64-linux-gnu/openmpi/include -isystem /usr/lib/x86_64-linux-gnu/openmpi/include/openmpi"
vtk="-isystem /usr/include/vtk-9.1 -lvtkIOXML-9.1 -lvtkIOXMLParser-9.1 -lvtkCommonExecutionModel-9.1 -lvtkCommonDataModel-9.1 -lvtkCommonCore-9.1 -lvtksys-9.1"
cgal="-frounding-math -DCGAL_USE_GMPXX=1 -lgmpxx -lmpfr -lgmp"

# harness NAME FILE... [-- FLAGS...]: results/NAME from the harness and reader sources FILE...
# (relative to the top directory), rebuilt when one of them or fuzz_reader.h is newer.
harness() {
  local name=$1 sources=() flags=()
  shift
  while [ $# -gt 0 ] && [ "$1" != -- ]; do sources+=("$top/$1"); shift; done
  [ $# -gt 0 ] && shift && flags=("$@")
  local binary=$out/$name stale=0
  for f in "${sources[@]}" "$here/fuzz_reader.h"; do [ -x "$binary" ] && [ ! "$f" -nt "$binary" ] || stale=1; done
  [ $stale = 0 ] && return
  echo "building $name" >&2
  # shellcheck disable=SC2086 # the flag groups are word lists
  clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -DBOOST_NO_AUTO_PTR -I"$top/include" $mpi -isystem /usr/include/trilinos \
    -DTOPOFEM_SOURCE_DIR=\"$top\" "${sources[@]}" -o "$binary" ${flags[@]+"${flags[@]}"} \
    -ldeal.ii -lmpi -ltrilinos_teuchoscomm -ltrilinos_teuchoscore
}

# seed NAME CHOICE FILE...: a corpus entry "#CHOICE" + the files' first 16 kB (a multi-part
# input if several files are given, cut as fuzz_reader.h describes); missing files are skipped
# (those written by the tests in the build directory).
seed() {
  local name=$1 choice=$2 key first=1
  shift 2
  for f in "$@"; do [ -f "$f" ] || return 0; done
  key=$(echo "$choice $*" | md5sum | cut -c1-12)
  { [ -z "$choice" ] || printf '#%s\n' "$choice"
    for f in "$@"; do [ $first = 1 ] || printf -- '----8<----\n'; first=0; head -c $((16384 / $#)) "$f"; done
  } > "$out/corpus/$name/seed_$key"
}

# fuzz NAME MAX_LEN [ENV=VALUE...]: runs results/NAME for $seconds on its corpus.
fuzz() {
  local name=$1 max_len=$2
  shift 2
  mkdir -p "$out/artifacts/$name"
  # The hand-made seeds, and the inputs kept from earlier crashes (now refused).
  for d in "$here/seeds/$name" "$top/tests/core/fuzz_regressions/$name"; do
    [ ! -d "$d" ] || find "$d" -maxdepth 1 -type f -exec cp {} "$out/corpus/$name/" \;
  done
  # Fork mode keeps fuzzing after a crash (each is saved), so that one defect does not end the run.
  local bound=-max_total_time=$seconds fork="-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1"
  [ "$seconds" != 0 ] || bound=-runs=0 fork=
  # shellcheck disable=SC2086 # $fork is a word list
  local start=$SECONDS marker=$out/artifacts/$name.start
  touch "$marker"
  (cd "$out" && env "$@" ASAN_OPTIONS=detect_leaks=0 "$out/$name" "$bound" -max_len="$max_len" \
     -timeout=10 -rss_limit_mb=3072 -artifact_prefix="$out/artifacts/$name/" $fork \
     "$out/corpus/$name" > "$out/$name.log" 2>&1) || true
  local runs time=$((SECONDS - start)) edges crashes
  runs=$(sed -n 's/^#\([0-9]*\).*/\1/p' "$out/$name.log" | tail -1 || true)
  edges=$(grep -o 'cov: [0-9]*' "$out/$name.log" | tail -1 | cut -d' ' -f2 || true)
  crashes=$(find "$out/artifacts/$name" -type f -newer "$marker" | wc -l) # this run's
  echo "$name ${time:-?} ${runs:-?} ${edges:-?} $crashes" | tee -a "$out/summary.txt"
  tail -3 "$out/$name.log"
}

for target in $targets; do
  mkdir -p "$out/corpus/$target"
  case $target in
    scene_file)
      # The declarations: parameters.json of a run (any scene writes one before it starts).
      decl=$out/parameters.json
      if [ ! -f "$decl" ] || [ "$build/topofem" -nt "$decl" ]; then
        tmp=$(mktemp -d)
        printf 'set Model = Stokes\nset Dimension = 2\nset Output directory = %s\nsubsection Stokes\n  subsection Mesh refinement\n    set Cycles = 1\n  end\nend\n' "$tmp/run" > "$tmp/scene.prm"
        "$build/topofem" "$tmp/scene.prm" > /dev/null 2>&1 || true
        cp "$tmp/run/parameters.json" "$decl"
        rm -rf "$tmp"
      fi
      harness scene_file benchmarks/fuzz/fuzz_scene_file.cc source/core/scene_file.cc source/core/input_file.cc
      for f in "$top"/prm/*.prm "$top"/tests/*/*.prm; do cp "$f" "$out/corpus/scene_file/$(basename "$(dirname "$f")")_$(basename "$f")"; done
      fuzz scene_file 4096 TOPOFEM_FUZZ_DECLARATIONS="$decl" ;;
    meshfree_text | meshfree_vtk)
      harness "$target" benchmarks/fuzz/fuzz_meshfree.cc source/compare/readers.cc -- \
        -DTOPOFEM_FUZZ_VTK=$([ $target = meshfree_vtk ] && echo 1 || echo 0) $vtk
      if [ $target = meshfree_text ]; then
        for f in "$top"/tests/compare/*.csv "$reference"/active_fluid_2d/M1_Gd36/active2d.csv; do seed $target csv "$f"; done
        for f in "$reference"/vertex_model/organoid_run/frame_{0,50}.json; do seed $target json "$f"; done
        fuzz $target 16384
      else
        seed $target vtp "$reference"/active_fluid_2d/M1_Gd36/Polar_Last_0.vtp
        seed $target pvtp "$reference"/active_fluid_2d/M1_Gd36/Polar_0.pvtp
        seed $target vtu "$build"/tests/active_fluid/active_fluid_roundtrip_first/solution/solution_00000.0.vtu
        fuzz $target 16384
      fi ;;
    polarity_file)
      harness polarity_file benchmarks/fuzz/fuzz_polarity_file.cc source/active_fluid/polarity_file.cc \
        source/compare/readers.cc source/compare/fem_snapshot.cc source/compare/meshfree_function.cc \
        source/core/input_file.cc -- $vtk
      for f in "$top"/tests/compare/openfpm_particles.csv; do seed polarity_file 2.csv "$f"; seed polarity_file 3.csv "$f"; done
      seed polarity_file 2.vtp "$reference"/active_fluid_2d/M1_Gd36/Polar_Last_0.vtp
      seed polarity_file 2.vtu "$build"/tests/active_fluid/active_fluid_roundtrip_first/solution/solution_00000.0.vtu
      fuzz polarity_file 16384 ;;
    vertex_tissue)
      harness vertex_tissue benchmarks/fuzz/fuzz_vertex_tissue.cc source/vertex_model/topospam_reader.cc \
        source/vertex_model/mesh_reader.cc source/vertex_model/tissue.cc source/vertex_model/voronoi_generator.cc \
        source/core/input_file.cc -- $cgal
      for f in "$reference"/vertex_model/input_files/thomson/thomson{20,30,40}.txt; do seed vertex_tissue txt "$f"; done
      fuzz vertex_tissue 16384 ;;
    vertex_checkpoint)
      harness vertex_checkpoint benchmarks/fuzz/fuzz_vertex_checkpoint.cc source/vertex_model/checkpoint.cc \
        source/vertex_model/tissue.cc source/core/atomic_file.cc -- $cgal
      seed vertex_checkpoint "" "$build"/tests/vertex_model/vertex_hexagon_relaxation/checkpoint.txt
      fuzz vertex_checkpoint 16384 ;;
    spring_lattice)
      harness spring_lattice benchmarks/fuzz/fuzz_spring_lattice.cc source/spring_lattice/topospam_lattice.cc \
        source/spring_lattice/surface_file.cc source/spring_lattice/gmsh_surface.cc source/core/input_file.cc -- $cgal
      d=$reference/spring_lattice_dome
      seed spring_lattice topospam "$d/nodes_initial.csv" "$d/springs.csv" "$d/nodes_final_topospam.csv"
      fuzz spring_lattice 16384 ;;
    fingerprint)
      harness fingerprint benchmarks/fuzz/fuzz_fingerprint.cc source/core/checkpoint.cc source/core/atomic_file.cc
      seed fingerprint "" "$build"/tests/active_fluid/sigkill_resume/out_full/checkpoint-16/parameters.txt
      fuzz fingerprint 4096 ;;
    *) echo "unknown target '$target'" >&2; exit 2 ;;
  esac
done
