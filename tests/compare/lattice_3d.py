#!/usr/bin/python3
"""Two OpenFPM CSV frames on the same 9 x 9 x 9 lattice of [0, 1]^3 (spacing 1/8, 729
particles) for the 3D maps test: a scalar 'density' and a vector 'velocity', the second frame
slightly perturbed. Usage: lattice_3d.py OUT_DIRECTORY (writes lattice_a.csv, lattice_b.csv)"""
import os
import sys

import numpy as np

g = np.linspace(0, 1, 9)
x, y, z = (a.ravel() for a in np.meshgrid(g, g, g, indexing="ij"))
for name, e in (("lattice_a.csv", 0.0), ("lattice_b.csv", 0.02)):
    density = np.sin(np.pi * x) * np.cos(np.pi * y) + z + e * x * y
    velocity = np.stack([-np.sin(np.pi * y), np.sin(np.pi * x), 0.3 * z + e * x], axis=1)
    table = np.column_stack([x, y, z, density, velocity])
    np.savetxt(os.path.join(sys.argv[1], name), table, delimiter=",", comments="", fmt="%.15e",
               header="x[0],x[1],x[2],density,velocity_[0],velocity_[1],velocity_[2]")
