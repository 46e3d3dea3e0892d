#!/usr/bin/python3
"""Writes TopoSPAM's relaxed dome nodes moved by a known rigid motion (rotation
by 0.4 about (1, -2, 0.5), translation (0.3, -1.2, 2)) as moved.csv (x,y,z),
for the scene test of the rigid-motion removal. Usage: rigid_copy.py NODES.csv OUT.csv"""
import sys

import numpy as np

nodes = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)[:, 1:4]
axis = np.array([1.0, -2.0, 0.5]) / np.linalg.norm([1.0, -2.0, 0.5])
angle = 0.4
K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
R = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
moved = nodes @ R.T + np.array([0.3, -1.2, 2.0])
np.savetxt(sys.argv[2], moved, delimiter=",", header="x,y,z", comments="", fmt="%.15e")
