#!/usr/bin/python3
"""Draws error_vs_dofs.png and error_vs_time.png from a convergence.csv.

Usage: plot_convergence.py OUTPUT_DIRECTORY [more directories, drawn together]
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ERRORS = [("u L2 error", "velocity L2"), ("u H1 error", "velocity H1"), ("p L2 error", "pressure L2")]


def read(directory):
    with open(os.path.join(directory, "convergence.csv")) as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def main(directories):
    tables = [(d, read(d)) for d in directories]
    for x_key, x_label, file in [("DoFs", "degrees of freedom", "error_vs_dofs.png"),
                                 ("Wall time", "wall time [s] (cumulative)", "error_vs_time.png")]:
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for directory, table in tables:
            tag = "" if len(tables) == 1 else os.path.basename(os.path.normpath(directory)) + ": "
            for key, label in ERRORS:
                ax.loglog(table[x_key], table[key], "o-", label=tag + label)
        ax.set_xlabel(x_label)
        ax.set_ylabel("error")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(directories[0], file), dpi=120)
        plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1:])
