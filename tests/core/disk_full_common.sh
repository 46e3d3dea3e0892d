# Sourced by the disk-full tests (disk_full_checkpoint.sh, disk_full_frames.sh); they set
# topofem and define fail().
#
# fill_disk_after FILE LIMIT: runs "$topofem" filling.prm (log filling.log) with SIGXFSZ
#   ignored, so that writes past the limit fail with EFBIG; once FILE exists, lowers the run's
#   file-size limit to LIMIT bytes (MPI needs more than a few MB at start-up, so it cannot be set
#   before), waits for the run and sets status to its exit code.
# indexed_frames_complete INDEX: every frame the .pvd INDEX names, and every piece a .pvtu
#   record of it names, is complete XML; at least one frame.
fill_disk_after() {
  (trap '' XFSZ; exec "$topofem" filling.prm > filling.log 2>&1) &
  local pid=$!
  while kill -0 $pid 2>/dev/null && [ ! -e "$1" ]; do sleep 0.005; done
  prlimit --pid $pid --fsize=$2:$2 || fail "prlimit (did the run end before writing $1?)"
  wait $pid
  status=$?
}
indexed_frames_complete() {
  /usr/bin/python3 - "$1" <<'PY' || fail "indexed frames"
import pathlib, sys, xml.etree.ElementTree as ET
index = pathlib.Path(sys.argv[1])
files = [d.get("file") for d in ET.parse(index).getroot().iter("DataSet")]
assert files, "the index names no frame"
for f in files:
    record = index.parent / f
    for piece in ET.parse(record).getroot().iter("Piece"):
        if piece.get("Source"):  # a .pvtu record's pieces; a .vtp holds its own
            ET.parse(record.parent / piece.get("Source"))
print(f"ok   {index} names {len(files)} complete frame(s)")
PY
}
