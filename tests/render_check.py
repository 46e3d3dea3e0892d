#!/usr/bin/env python3
"""Checks scripts/render_3d.py on a run's output: the rendered 3D view exists, has the asked
size, is not blank, and shows the colour-mapped field over a real part of the picture; a bad
call fails with a message and writes no picture.

  render_check.py RENDER_3D_PY OUTPUT_DIR OUT.png [render_3d.py options...]
"""
import os
import subprocess
import sys

import numpy as np
from PIL import Image


def fail(message):
    sys.exit(f"render_check.py: {message}")


def main():
    if len(sys.argv) < 4:
        fail(__doc__)
    script, run, out = sys.argv[1:4]
    options = sys.argv[4:]
    if os.path.exists(out):
        os.remove(out)
    width, height = 800, 600
    r = subprocess.run([sys.executable, script, run, out, "--size", str(width), str(height)] + options,
                       capture_output=True, text=True)
    print(r.stdout + r.stderr)
    if r.returncode != 0:
        fail(f"render_3d.py exited with {r.returncode}")
    if not os.path.exists(out):
        fail(f"render_3d.py wrote no {out}")
    image = np.asarray(Image.open(out).convert("RGB"), dtype=float)
    if image.shape[:2] != (height, width):
        fail(f"picture is {image.shape[1]} x {image.shape[0]}, asked {width} x {height}")
    drawn = (np.abs(image - 255).sum(axis=2) > 30).mean()
    colours = len(np.unique(image.reshape(-1, 3).astype(np.uint8), axis=0))
    # Saturated pixels left of the scalar bar (which render_3d.py puts at x > 0.88 W): the
    # colour-mapped field and the streamlines (the edges, the arrows and the text are grey or white).
    view = image[:, : int(0.85 * width)]
    mapped = (view.max(axis=2) - view.min(axis=2) > 40).mean()
    print(f"drawn fraction {drawn:.3f}, distinct colours {colours}, coloured fraction of the view {mapped:.3f}")
    if drawn < 0.05:
        fail(f"only {drawn:.3f} of the picture is drawn (blank render?)")
    if colours < 500:
        fail(f"only {colours} distinct colours (no shaded field?)")
    if mapped < 0.03:
        fail(f"only {mapped:.3f} of the view shows the colour-mapped field")

    # Bad calls: a missing run directory and an unknown field fail, and leave no picture.
    for bad, why in (([os.path.join(run, "no-such-run"), out + ".bad.png"], "is not a directory"),
                     ([run, out + ".bad.png", "--field", "no_such_field"], "no array 'no_such_field'")):
        r = subprocess.run([sys.executable, script] + bad, capture_output=True, text=True)
        if r.returncode == 0 or why not in r.stderr:
            fail(f"render_3d.py {' '.join(bad)}: exit {r.returncode}, stderr {r.stderr!r}; expected a failure "
                 f"saying '{why}'")
        if os.path.exists(out + ".bad.png"):
            fail("a failed render left a picture behind")
    print("render_check.py: all checks passed")


if __name__ == "__main__":
    main()
