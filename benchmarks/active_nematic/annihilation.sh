#!/bin/sh
# Passive +-1/2 annihilation without flow at separations d = 4 ... 16 (box 4d,
# mesh size 0.5, the scenes of tests/active_nematic/pair.prm), against the
# logarithmic-drag estimate t_a = d^2 [ln(d/a) - 1/2] / (8 L1 Gamma): the slope of
# t_a/d^2 against ln d tends to 1/(8 L1 Gamma) = 0.125 as d grows.
#   benchmarks/active_nematic/annihilation.sh [build dir] [work dir]   (about 15 minutes)
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../../build}" && pwd)
work=${2:-/tmp/topofem_annihilation}
mkdir -p "$work"
cd "$work"
# d, box, subdivisions, level (mesh size 0.5)
for spec in "4 16 1 5" "6 24 3 4" "8 32 1 6" "12 48 3 5" "16 64 1 7"; do
  set -- $spec
  x1=$(/usr/bin/python3 -c "print($2/2 - $1/2 + 0.013)")
  x2=$(/usr/bin/python3 -c "print($2/2 + $1/2 + 0.013)")
  y=$(/usr/bin/python3 -c "print($2/2 + 0.017)")
  cat > d$1.prm <<EOS
include $here/../../tests/active_nematic/pair.prm
set Output directory = d$1
subsection Mesh
  set Initial global refinement = $4
  subsection Box
    set Upper corner = $2, $2
    set Subdivisions = $3, $3
  end
end
subsection Active nematic
  subsection Physics
    set Flow = false
  end
  subsection Initial order
    set Defects = +1/2 $x1 $y; -1/2 $x2 $y
  end
end
EOS
  "$build/topofem" d$1.prm > d$1.log
done
/usr/bin/python3 - <<'EOS'
import math, sys
import numpy as np
rows = []
for d in (4, 6, 8, 12, 16):
    names, data = [], []
    for line in open(f"d{d}/statistics"):
        if line.startswith("#"):
            names.append(line.split(":", 1)[1].strip())
        else:
            data.append([float(v) for v in line.split()])
    a = np.array(data)
    t = a[:, names.index("Time")][np.argmax(a[:, names.index("Defects")] == 0)]
    rows.append((d, t, a[-1, names.index("Wall time")]))
print("| d | t_a | t_a/d^2 | slope of t_a/d^2 in ln d (theory 0.125) | wall s |")
print("|---|---|---|---|---|")
for i, (d, t, w) in enumerate(rows):
    slope = "" if i == 0 else "%.4f" % ((t / d**2 - rows[i-1][1] / rows[i-1][0]**2) / math.log(d / rows[i-1][0]))
    print(f"| {d} | {t:g} | {t / d**2:.5f} | {slope} | {w:.0f} |")
EOS
