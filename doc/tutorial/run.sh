#!/usr/bin/env bash
# The 10-minute tutorial (doc/tutorial/README.md) end to end: builds if needed, runs the four
# tutorial scenes from the repository's top directory, draws their pictures into
# output/tutorial/*.png and checks each result against theory (a failed check stops it with a
# non-zero exit). About a minute on 2 cores.
# Usage: doc/tutorial/run.sh [build directory [work directory, default: the top directory]]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-}
mkdir -p "${2:-$top}" && cd "${2:-$top}"
if [ -z "$build" ]; then
  "$top/scripts/setup" > /dev/null
  "$top/scripts/build" > /dev/null
  build=${TOPOFEM_BUILD_DIR:-$top/build}
fi
python=/usr/bin/python3
start=$(date +%s)

step() { echo; echo "== $*"; }

step "1. an extensile active fluid: a +1 and a -1 defect (2D, Q2 polarity, Taylor-Hood flow)"
"$build/topofem" "$top"/doc/tutorial/active_defect_pair.prm | tail -2
step "2. the same with one parameter changed: dmu = 0 (passive)"
"$build/topofem" "$top"/doc/tutorial/passive_defect_pair.prm | tail -2
# Activity speeds up the annihilation: the active pair must annihilate before the passive one.
$python "$top/doc/tutorial/annihilation.py" --check output/tutorial/active_defect_pair output/tutorial/passive_defect_pair

step "3. a rotating organoid: vertex model on a sphere"
"$build/topofem" "$top"/doc/tutorial/organoid_rotation.prm | tail -2
# Omega_z against the torque balance (3/2)(Nc/Nv) F Phi/(xi R): Nc 200, Nv 396, F 0.02, xi 1, R.
(cd output/tutorial/organoid_rotation &&
  $python "$top/tests/vertex_model/check_statistics.py" rotation-rate 0.04 200 396 0.02 1 3.9894228)

step "4. a disk with radial cell elongation l_r = 1.25 relaxes into a cone: spring lattice"
"$build/topofem" "$top"/doc/tutorial/cone.prm | tail -2
(cd output/tutorial/cone && $python "$top/tests/spring_lattice/check_scene.py" cone 1.25 1 2)

step "pictures"
picture() { # run picture [plot_scene.py options]
  $python "$top/scripts/plot_scene.py" "output/tutorial/$1" "output/tutorial/$2.png" --title "doc/tutorial/$1.prm" "${@:3}"
  echo "   output/tutorial/$2.png"
}
# Frame 8 is t ~ 4 (a frame every 0.5): the defects approaching, with and without activity.
picture active_defect_pair active_defect_pair_t4 --frame 8
picture passive_defect_pair passive_defect_pair_t4 --frame 8
picture active_defect_pair active_defect_pair
picture organoid_rotation organoid_rotation
picture cone cone
echo
echo "tutorial done in $(( $(date +%s) - start )) s; open output/tutorial/*.png, or the .pvd files in ParaView"
