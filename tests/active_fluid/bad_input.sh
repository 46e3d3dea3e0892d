#!/bin/bash
# Bad input of the initial polarity file: each case must exit non-zero with a
# message naming the scene file, line and entry, the data file and what is
# allowed, and write nothing. Usage: bad_input.sh TOPOFEM WORK_DIRECTORY
topofem=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
ref=$(cd "$here/../../../shared/reference/topospam/active_fluid_2d" && pwd)
. "$here/../refused_scene.sh"
fresh_work_directory "$work"

# expect NAME DIMENSION 'Initial polarity lines' 'Time stepping lines' 'pattern' ['pattern' ...]
expect() {
  local name=$1 dim=$2 initial=$3 time=$4
  shift 4
  printf 'set Model = active fluid\nset Dimension = %s\nset Output directory = out_%s\nsubsection Active fluid\n  subsection Initial polarity\n%b\n  end\n  subsection Time stepping\n%b\n  end\nend\n' \
    "$dim" "$name" "$initial" "$time" > "$name.prm"
  refused "$name" "$@"
}

expect missing_file 2 "    set File = no_such_frame.pvtp" "" \
  "missing_file.prm:6" "entry 'Active fluid/Initial polarity/File'" "no_such_frame.pvtp" "does not exist"
expect missing_field 2 "    set File = $ref/M1_Gd36/Polar_0.pvtp\n    set Field = 00-Polarisation" "" \
  "missing_field.prm:6" "Polar_0.pvtp" "no point field '00-Polarisation'" "00-Polarization, 01-Velocity"
expect scalar_field 2 "    set File = $ref/M1_Gd36/Polar_0.pvtp\n    set Field = 04-Pressure" "" \
  "scalar_field.prm:6" "the field '04-Pressure' has 1 component(s); a 2D polarity needs 2 (or 3 with z = 0)"
expect planar_data_3d 3 "    set File = $ref/M1_Gd36/Polar_0.pvtp" "" \
  "planar_data_3d.prm:6" "all points lie in the plane z = 0" "2D data, but the scene is 3D"
expect unknown_format 2 "    set File = $here/restart.prm" "" \
  "unknown_format.prm:6" "unknown format" ".vtu, .pvtu or .pvd" ".vtp, .pvtp or .csv"
expect file_and_vector 2 "    set File = $ref/M1_Gd36/Polar_0.pvtp\n    set Vector = 1; 0" "" \
  "file_and_vector.prm:6" "replaces 'Vector', 'Defects' and 'Random perturbation'"
expect field_without_file 2 "    set Field = polarity" "" \
  "field_without_file.prm:6" "entry 'Active fluid/Initial polarity/Field'" "no file is given"
expect no_time 2 "    set File = $ref/M1_Gd54/Polar_Last.pvtp" "    set Start time = file" \
  "no_time.prm:9" "entry 'Active fluid/Time stepping/Start time'" "carries no time" "as a number"
expect bad_start_time 2 "" "    set Start time = soon" \
  "bad_start_time.prm:9" "'soon' is neither a number nor 'file'"
expect bdf3_unstable_split 2 "" "    set Integrator = IMEX BDF3\n    set Backflow stabilisation = 2" \
  "bdf3_unstable_split.prm:9" "entry 'Active fluid/Time stepping/Integrator'" "stable only for a backflow stabilisation s <= 1" \
  "'Flow coupling = implicit'"
expect implicit_coupling_explicit 2 "" "    set Integrator = explicit ABM2\n    set Flow coupling = implicit" \
  "implicit_coupling_explicit.prm:10" "entry 'Active fluid/Time stepping/Flow coupling'" "belongs to the IMEX integrators"
# A viscoelastic gel (Physics/Polymer viscosity > 0) takes IMEX BDF2 steps on a fixed mesh.
gel="  end\n  subsection Physics\n    set Polymer viscosity = 1\n  end\n  subsection Initial polarity"
expect gel_abm2 2 "$gel" "    set Fixed time step = true\n    set Integrator = explicit ABM2" \
  "gel_abm2.prm:14" "entry 'Active fluid/Time stepping/Integrator'" "'explicit ABM2' is not supported with a Maxwell stress" "use 'IMEX BDF2'"
expect gel_stress_without_polymer 2 "  end\n  subsection Physics\n    set Initial polymer stress = 1; 0; 0\n  end\n  subsection Initial polarity" "" \
  "gel_stress_without_polymer.prm:8" "entry 'Active fluid/Physics/Initial polymer stress'" "needs 'Polymer viscosity' > 0"
echo "$failures failure(s)"
[ $failures -eq 0 ]
