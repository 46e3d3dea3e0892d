#!/usr/bin/python3
"""Writes a point set moved by a known rigid motion (rotation by 0.4 about (1, -2, 0.5),
translation (0.3, -1.2, 2)), for the scene tests of the rigid-motion removal:
- NODES.csv (TopoSPAM's dome nodes: ID, x, y, z, ...) -> OUT.csv (x,y,z);
- FRAME.json (a TopoSPAM vertex-model frame) -> OUT.json, the same frame with its junctions
  (vertex_pos_a, vertex_pos_b, vertex_prev_pos_a) moved and its cell polarities rotated.
Usage: rigid_copy.py IN OUT"""
import json
import sys

import numpy as np

axis = np.array([1.0, -2.0, 0.5]) / np.linalg.norm([1.0, -2.0, 0.5])
angle = 0.4
K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
R = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
t = np.array([0.3, -1.2, 2.0])

if sys.argv[1].endswith(".json"):
    frame = json.load(open(sys.argv[1]))

    def move(values, translate):
        x = np.array(values, dtype=float).reshape(-1, 3) @ R.T + (t if translate else 0)
        return x.reshape(np.shape(values)).tolist()

    for key in ("vertex_pos_a", "vertex_pos_b", "vertex_prev_pos_a"):
        if key in frame:
            frame[key] = move(frame[key], True)
    frame["cells_polarity"] = move(frame["cells_polarity"], False)
    with open(sys.argv[2], "w") as f:
        json.dump(frame, f)
else:
    nodes = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)[:, 1:4]
    np.savetxt(sys.argv[2], nodes @ R.T + t, delimiter=",", header="x,y,z", comments="", fmt="%.15e")
