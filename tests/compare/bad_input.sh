#!/bin/bash
# Bad comparison input: each case must exit non-zero with a message naming the
# scene file, line and entry (and the data file where the problem is in it),
# and write nothing. Usage: bad_input.sh TOPOFEM WORK_DIRECTORY [PART]
# PART 1 runs the first four cases, 2 the others (two tests of a few seconds each).
topofem=$1
work=$2
part=${3:-all}
n=0
. "$(cd "$(dirname "$0")" && pwd)/../refused_scene.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
ref=$(cd "$(dirname "$0")/../../../shared/reference/topospam/active_fluid_2d" && pwd)
here=$(cd "$(dirname "$0")" && pwd)

# expect NAME 'Compare section text' 'pattern' ['pattern' ...]
expect() {
  local name=$1 text=$2
  shift 2
  n=$((n + 1))
  case $part in
    1) [ $n -le 4 ] || return 0 ;;
    2) [ $n -gt 4 ] || return 0 ;;
  esac
  printf 'set Model = compare\nset Output directory = out_%s\nsubsection Compare\n%b\nend\n' "$name" "$text" > "$name.prm"
  refused "$name" "$@"
}

frame="  subsection Meshfree\n    set File = $ref/M1_Gd36/Polar_3.pvtp\n  end"
fem="  subsection FEM\n    set Source = particles\n    set File = $ref/M1_Gd36/Polar_2.pvtp\n  end"

expect missing_meshfree "  subsection Meshfree\n    set File = no_such_frame.pvtp\n  end\n$fem" \
  "missing_meshfree.prm:5" "entry 'Compare/Meshfree/File'" "no_such_frame.pvtp" "does not exist"
expect no_time "  subsection Meshfree\n    set File = $ref/M1_Gd54/Polar_Last.pvtp\n  end\n$fem" \
  "entry 'Compare/Meshfree/Time'" "Polar_Last.pvtp carries no time"
expect bad_time "  subsection Meshfree\n    set File = $ref/M1_Gd54/Polar_Last.pvtp\n    set Time = half\n  end\n$fem" \
  "bad_time.prm:6" "'half' is neither 'file' nor a number"
expect unknown_field "$frame\n$fem\n  set Fields = polarity: 00-Polarisation" \
  "unknown_field.prm:11" "entry 'Compare/Fields'" "no point field '00-Polarisation'" "00-Polarization, 01-Velocity"
expect constant_not_compared "$frame\n$fem\n  set Fields = velocity: 01-Velocity\n  set Up to a constant = presure" \
  "constant_not_compared.prm:12" "'presure' is not one of the compared fields"
expect bad_csv "  subsection Meshfree\n    set File = $here/openfpm_bad_value.csv\n    set Time = 0\n  end\n$fem\n  set Fields = density" \
  "bad_csv.prm:5" "openfpm_bad_value.csv:3" "column 'density'"
expect fem_not_a_frame "$frame\n  subsection FEM\n    set Source = output\n    set File = $ref/M1_Gd36/Polar_3.pvtp\n  end" \
  "fem_not_a_frame.prm:9" "entry 'Compare/FEM/File'" "a TopoFEM frame is a .vtu, .pvtu or .pvd file"
printf 'set Model = active fluid\nset Output directory = out_sub\nsubsection Active fluid\n  subsection Physics\n    set etta = 1\n  end\nend\n' > bad_sub_scene.prm
expect bad_scene "$frame\n  subsection FEM\n    set Source = scene\n    set File = bad_sub_scene.prm\n  end" \
  "bad_scene.prm:9" "entry 'Compare/FEM/File'" "in the scene it names" "bad_sub_scene.prm, line 5" "'etta'"
[ ! -e out_sub ] || { echo "FAIL bad_scene: the sub-scene wrote its output"; failures=$((failures + 1)); }
expect cells_no_polygons "  set Mode = cell statistics\n$frame\n$fem" \
  "cells_no_polygons.prm:6" "entry 'Compare/Meshfree/File'" "Polar_3.pvtp: the frame has no cells (polygons)"
expect map_thickness "$frame\n$fem\n  set Fields = polarity: 00-Polarization\n  set Map slice thickness = -1" \
  "map_thickness.prm:12" "entry 'Compare/Map slice thickness'" "'-1' is neither 'auto' nor a positive number"

echo "$failures failure(s)"
[ $failures -eq 0 ]
