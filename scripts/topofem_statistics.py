"""Reads a topofem `statistics` file ('# k: Column' header lines, then one row per
step or cycle) into {column name: numpy array}."""
import numpy as np


def read_statistics(path="statistics"):
    names, rows = [], []
    for line in open(path):
        if line.startswith("#"):
            names.append(line.split(":", 1)[1].strip())
        elif line.strip():
            rows.append([float(v) for v in line.split()])
    data = np.array(rows)
    return {n: data[:, i] for i, n in enumerate(names)}
