#!/bin/bash
# A full disk, simulated by a file-size limit (ulimit -f 7000 KiB, SIGXFSZ ignored, so writes
# fail with EFBIG): prm/default.prm with 6 output subdivisions writes frames of 2.8, 5.2 and
# 9.8 MB, so the third fails. The run must stop with exit code 2 and a message naming the frame
# and the cause, and solution.pvd must index only the two complete frames (every file it names
# exists and ends with </VTKFile>). Nothing else is left half-written in the index.
# Usage: disk_full.sh TOPOFEM WORK_DIRECTORY SOURCE_DIRECTORY
topofem=$1
work=$2
top=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
printf 'include %s/prm/default.prm\nset Output directory = out\nsubsection Output\n  set Subdivisions = 6\nend\n' "$top" > full.prm
(trap '' XFSZ; ulimit -f 7000; "$topofem" full.prm > full.log 2>&1; echo $? > status)
status=$(cat status)
failures=0
if [ "$status" != 2 ]; then
  echo "FAIL: exit code $status, expected 2 (failure while running)"; tail -5 full.log; failures=$((failures + 1))
fi
grep -qF "writing output frame 2 (t = 2.000000)" full.log && grep -qF "the disk is full" full.log ||
  { echo "FAIL: the message does not name the frame and the cause"; tail -3 full.log; failures=$((failures + 1)); }
/usr/bin/python3 - <<'PY' || failures=$((failures + 1))
import os, re, xml.etree.ElementTree as ET
files = re.findall(r'file="([^"]+)"', open("out/solution.pvd").read())
assert len(files) == 2, f"the index names {len(files)} frames, 2 expected: {files}"
for f in files:
    record = os.path.join("out", f)
    for piece in ET.parse(record).getroot().iter("Piece"):
        path = os.path.join(os.path.dirname(record), piece.get("Source"))
        assert open(path, "rb").read().rstrip().endswith(b"</VTKFile>"), f"{path} is truncated"
print(f"ok   solution.pvd indexes {len(files)} complete frames: {', '.join(files)}")
PY
[ $failures -eq 0 ] && echo "ok   stopped with exit 2: $(grep -m1 'writing output frame' full.log | cut -c1-200)"
[ $failures -eq 0 ]
