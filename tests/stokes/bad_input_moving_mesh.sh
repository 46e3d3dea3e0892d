#!/bin/bash
# Bad moving-mesh (ALE) input: each case must exit non-zero with a message
# naming the scene file, line and entry and what is allowed, and write nothing.
# Usage: bad_input_moving_mesh.sh TOPOFEM WORK_DIRECTORY
topofem=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../refused_scene.sh"
fresh_work_directory "$work"

# stokes NAME 'top-level lines' 'Stokes lines' 'Moving mesh lines' PATTERN...
stokes() {
  local name=$1 top=$2 inner=$3 moving=$4
  shift 4
  printf 'set Model = Stokes\nset Dimension = 2\nset Output directory = out_%s\nsubsection Mesh\n  set Source = disk\nend\n%b\nsubsection Stokes\n%b\n  subsection Moving mesh\n%b\n  end\nend\n' \
    "$name" "$top" "$inner" "$moving" > "$name.prm"
  refused "$name" "$@"
}
stokes free_and_no_slip "subsection Boundary conditions\n  set No-slip boundaries = 0\nend" "" "    set Free surfaces = 0" \
  "free_and_no_slip.prm:" "entry 'Stokes/Moving mesh/Free surfaces'" "boundary 0 also has a velocity or traction condition"
stokes free_and_prescribed "" "" "    set Prescribed boundaries = 0\n    set Free surfaces = 0" \
  "free_and_prescribed.prm:" "entry 'Stokes/Moving mesh/Free surfaces'" "boundary 0 is also a prescribed boundary"
stokes zero_step "" "" "    set Free surfaces = 0\n    set Time step = 0" \
  "zero_step.prm:" "entry 'Stokes/Moving mesh/Time step'" "must be positive"
stokes cycles "" "  subsection Mesh refinement\n    set Cycles = 2\n  end" "    set Free surfaces = 0" \
  "cycles.prm:" "entry 'Stokes/Mesh refinement/Cycles'" "a moving-mesh run has no cycles"
stokes bad_displacement "" "" "    set Prescribed boundaries = 0\n    set Boundary displacement = x +; 0" \
  "bad_displacement.prm:" "Stokes/Moving mesh/Boundary displacement"
stokes bad_id "" "" "    set Free surfaces = zero" \
  "bad_id.prm:" "entry 'Stokes/Moving mesh/Free surfaces'"

# 'Refine every' without a moving mesh (a steady run refines between its cycles).
printf 'set Model = Stokes\nset Dimension = 2\nset Output directory = out_refine_every\nsubsection Stokes\n  subsection Mesh refinement\n    set Refine every = 5\n  end\nend\n' > refine_every.prm
refused refine_every "refine_every.prm:" "entry 'Stokes/Mesh refinement/Refine every'" "is for moving-mesh runs"

# The active fluid: a periodic mesh cannot move.
printf 'set Model = active fluid\nset Dimension = 2\nset Output directory = out_periodic\nsubsection Mesh\n  set Source = box\n  set Periodic boundary pairs = 0 1 x\nend\nsubsection Active fluid\n  subsection Moving mesh\n    set Prescribed boundaries = 2\n  end\nend\n' > periodic.prm
refused periodic "periodic.prm:" "entry 'Active fluid/Moving mesh/Prescribed boundaries'" "periodic boundary pairs are not supported"
echo "$failures failure(s)"
[ $failures -eq 0 ]
