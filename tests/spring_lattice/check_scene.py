"""Checks of spring-lattice scene runs (run in the output directory by CTest).

  check_scene.py cone L_R L_THETA TOL_DEG   half-angle sin(alpha) = l_theta/l_r
  check_scene.py sphere RADIUS REL_TOL      least-squares sphere radius of the mid-surface
  check_scene.py converged                  statistics: last stage converged; output files exist
"""
import csv, os, sys
import numpy as np

def mid_surface():
    d = np.genfromtxt("nodes_relaxed.csv", delimiter=",", names=True)
    n = int((d["layer"] == 0).sum())
    x = np.stack([d["x"], d["y"], d["z"]], 1)
    mid = 0.5 * (x[:n] + x[n:]) if n < len(d) else x
    return mid, d[:n]

def fail(msg):
    print("FAIL", msg); sys.exit(1)

def converged():
    for f in ["mid_surface.vtp", "lattice_relaxed.vtp", "lattice_reference.vtp", "relaxation.pvd",
              "convergence.csv", "statistics", "log.txt", "nodes_relaxed.csv"]:
        if not os.path.isfile(f):
            fail("missing output file " + f)
    rows = [l.split() for l in open("statistics") if not l.startswith("#") and l.strip()]
    header = [l for l in open("statistics") if l.startswith("#")]
    # the 'converged' column: find its index among the '# N: name' header lines
    names = [h.split(":", 1)[1].strip() for h in header if ":" in h]
    if "converged" in names and rows:
        if float(rows[-1][names.index("converged")]) != 1:
            fail("relaxation did not converge")
    print("ok   outputs present, converged")

what = sys.argv[1]
if what == "cone":
    l_r, l_t, tol = map(float, sys.argv[2:5])
    mid, d = mid_surface()
    r = np.hypot(d["x_ref"], d["y_ref"])
    apex = mid[np.argmin(r)]
    rim = mid[r > r.max() - 1e-9]
    c = rim.mean(0)
    alpha = np.degrees(np.arcsin(np.linalg.norm(rim - c, axis=1).mean() / np.linalg.norm(rim - apex, axis=1).mean()))
    expected = np.degrees(np.arcsin(l_t / l_r))
    print("half-angle %.3f deg, theory %.3f deg" % (alpha, expected))
    if abs(alpha - expected) > tol:
        fail("cone half-angle")
elif what == "sphere":
    R, tol = map(float, sys.argv[2:4])
    mid, d = mid_surface()
    A = np.c_[2 * mid, np.ones(len(mid))]
    s = np.linalg.lstsq(A, (mid ** 2).sum(1), rcond=None)[0]
    radius = np.sqrt(s[3] + (s[:3] ** 2).sum())
    print("sphere radius %.5f, theory %.5f" % (radius, R))
    if abs(radius / R - 1) > tol:
        fail("sphere radius")
converged()
