#!/usr/bin/python3
"""Writes OpenFPM-style CSV particle files (x[0],x[1],polarity_[0],polarity_[1]) of
TopoSPAM's M1 initial condition p = (sin Phi, cos Phi), Phi = (pi/2)[cos(2 pi x/10) -
sin(2 pi y/10)], on the Gd x Gd grid (i h, j h), h = 10/Gd, for each Gd given.

  write_particles_csv.py DIRECTORY GD...   ->  DIRECTORY/m1_gd<GD>.csv
"""
import math
import os
import sys

directory = sys.argv[1]
for gd in map(int, sys.argv[2:]):
    h = 10 / gd
    with open(os.path.join(directory, f"m1_gd{gd}.csv"), "w") as f:
        f.write("x[0],x[1],polarity_[0],polarity_[1]\n")
        for i in range(gd):
            for j in range(gd):
                x, y = i * h, j * h
                phi = math.pi / 2 * (math.cos(2 * math.pi * x / 10) - math.sin(2 * math.pi * y / 10))
                f.write(f"{x:.17g},{y:.17g},{math.sin(phi):.17g},{math.cos(phi):.17g}\n")
