#!/bin/bash
# Bad input: each case must exit non-zero, print a message naming the file, line
# and entry with what is allowed, and write nothing to the output directory.
# Usage: bad_input.sh TOPOFEM WORK_DIRECTORY
topofem=$1
work=$2
. "$(cd "$(dirname "$0")" && pwd)/../refused_scene.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0

# expect NAME 'scene text' 'pattern' ['pattern' ...]
expect() {
  local name=$1 text=$2
  shift 2
  printf '%b' "$text" > "$name.prm"
  refused "$name" "$@"
}

expect unknown_entry "set Output directory = out_unknown_entry\nset Modle = Stokes\n" \
  "unknown_entry.prm:2" "unknown entry 'Modle'" "Did you mean 'Model'"
expect misplaced_entry "set Output directory = out_misplaced_entry\nset Initial global refinement = 2\n" \
  "misplaced_entry.prm:2" "exists as 'Mesh/Initial global refinement'"
expect unknown_subsection "set Output directory = out_unknown_subsection\nsubsection Mehs\nend\n" \
  "unknown_subsection.prm:2" "unknown subsection 'Mehs'" "Did you mean 'Mesh'"
expect bad_value "set Output directory = out_bad_value\nset Dimension = 4\n" \
  "bad_value.prm:2" "'Dimension'" "the value '4' is not allowed" "Allowed: [Integer range 2...3"
expect bad_selection "set Output directory = out_bad_selection\nset Model = Stoks\n" \
  "bad_selection.prm:2" "Stokes"
expect missing_mesh "set Output directory = out_missing_mesh\nsubsection Mesh\n  set Source = gmsh\n  subsection Gmsh\n    set File name = no_such_mesh.msh\n  end\nend\n" \
  "missing_mesh.prm:5" "no_such_mesh.msh" "does not exist"
expect missing_include "set Output directory = out_missing_include\ninclude no_such_file.prm\n" \
  "missing_include.prm:2" "no_such_file.prm" "does not exist"
expect bad_expression "set Output directory = out_bad_expression\nsubsection Stokes\n  set Viscosity = 1 + foo\nend\n" \
  "bad_expression.prm:3" "Stokes/Viscosity" "1 + foo"
expect unclosed_subsection "set Output directory = out_unclosed_subsection\nsubsection Mesh\n" \
  "not closed"
expect bad_boundary_id "set Output directory = out_bad_boundary_id\nsubsection Boundary conditions\n  set No-slip boundaries = 0, x\nend\n" \
  "bad_boundary_id.prm:3" "'x' is not a boundary id"
expect duplicate_boundary "set Output directory = out_duplicate_boundary\nsubsection Boundary conditions\n  set No-slip boundaries = 0\n  set Free-slip boundaries = 0\nend\n" \
  "boundary 0 is also listed"
expect unknown_field "set Output directory = out_unknown_field\nsubsection Output\n  set Fields = velocity, temperature\nend\n" \
  "unknown field 'temperature'"

expect unwritable_output "set Output directory = /proc/topofem_no_such_dir/out\n" \
  "unwritable_output.prm:1" "cannot create the output directory"
# Found by benchmarks/fuzz (both aborted the program before): a value the Double pattern accepts
# but double precision cannot hold, and a file name the system rejects as too long.
expect double_out_of_range "set Output directory = out_double_out_of_range\nsubsection Stokes\n  subsection Moving mesh\n    set Surface tension = 1e-400\n  end\nend\n" \
  "double_out_of_range.prm:4" "'Stokes/Moving mesh/Surface tension'" "1e-400" "is not allowed"
expect long_file_name "set Output directory = out_long_file_name\nsubsection Mesh\n  set Source = gmsh\n  subsection Gmsh\n    set File name = $(printf '1%.0s' $(seq 400)).msh\n  end\nend\n" \
  "long_file_name.prm:5" "Gmsh/File name" "does not exist"

# A good scene validates without running and without creating its output directory.
printf 'set Output directory = out_valid\n' > valid.prm
if "$topofem" --validate valid.prm > valid.out 2>&1 && grep -q valid valid.out && [ ! -e out_valid ]; then
  echo "ok   validate"
else
  echo "FAIL validate"; cat valid.out; failures=$((failures + 1))
fi
# Every parameter is printed with its documentation; one section can be asked for.
if "$topofem" --print-parameters > all.out && grep -q "set Exact solution" all.out && grep -q "# Allowed: \[Selection" all.out &&
   "$topofem" --print-parameters Mesh/Box > box.out && grep -q "Lower corner" box.out && ! grep -q "Exact solution" box.out; then
  echo "ok   print-parameters"
else
  echo "FAIL print-parameters"; failures=$((failures + 1))
fi

# Under MPI the error is printed once, by rank 0, and the run still fails.
if mpirun --allow-run-as-root --oversubscribe -np 2 "$topofem" unknown_entry.prm > mpi.out 2>&1; then
  echo "FAIL mpi: exit code 0"; failures=$((failures + 1))
elif [ "$(grep -c 'topofem: error' mpi.out)" -ne 1 ]; then
  echo "FAIL mpi: the error was printed $(grep -c 'topofem: error' mpi.out) times"; failures=$((failures + 1))
else
  echo "ok   mpi: error printed once"
fi

echo "$((18 - failures)) passed, $failures failed"
[ $failures -eq 0 ]
