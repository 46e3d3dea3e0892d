"""Closed forms of a Maxwell gel at rest, shared by the models' check scripts.

A uniform initial polymer stress Sigma(0) (2D: xx, yy, xy) in a periodic box drives no flow
(div Sigma = 0), so Sigma(t) = Sigma(0) exp(-t/tau); with the conformation C = I + Sigma/G,
G = eta_p/tau, the stored elastic energy is G/2 (tr C - 2 - ln det C) x volume and its
relaxation dissipation G/(2 tau) tr(C + C^-1 - 2I) x volume.
"""
import math

import numpy as np


def relaxation_error(s, eta_p, tau, initial):
    """Largest deviation of <Sigma_xy> and <Sigma_xx - Sigma_yy> from Sigma(0) exp(-t/tau),
    relative to their initial values."""
    xx, yy, xy = initial
    decay = np.exp(-s["Time"] / tau)
    return max(np.max(np.abs(s["Mean polymer stress xy"] - xy * decay)) / abs(xy),
               np.max(np.abs(s["Mean normal stress difference"] - (xx - yy) * decay)) / abs(xx - yy))


def elastic_energy_deviations(s, eta_p, tau, initial, volume):
    """{column: (largest deviation from the closed form relative to its initial value, initial value)}
    for 'Polymer elastic energy' and 'Polymer relaxation dissipation'."""
    G = eta_p / tau
    xx, yy, xy = initial
    result = {}
    for column in ("Polymer elastic energy", "Polymer relaxation dissipation"):
        theory = []
        for t in s["Time"]:
            C = np.eye(2) + np.array([[xx, xy], [xy, yy]]) * math.exp(-t / tau) / G
            if column == "Polymer elastic energy":
                theory.append(G / 2 * (np.trace(C) - 2 - math.log(np.linalg.det(C))) * volume)
            else:
                theory.append(G / (2 * tau) * (np.trace(C + np.linalg.inv(C)) - 4) * volume)
        theory = np.array(theory)
        result[column] = (float(np.max(np.abs(s[column] - theory)) / abs(theory[0])), float(theory[0]))
    return result
