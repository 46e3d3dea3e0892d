#!/usr/bin/env python3
"""Splits the energy-balance residual of an active-fluid run into its parts: the
spatial one (-(h, R), R the Galerkin rate, against the physical powers: the
power of the anchoring reactions and the Stokes residual), the tangent
projection of the nodal rate ((h, R - R_T)), the renormalisation after the
step and the time discretisation (the rest). Usage: energy_balance_parts.py RUN/statistics"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402

s = read_statistics(sys.argv[1])
F, dt = s["Frank energy"], s["dt"]
E, V, A = s["Elastic dissipation"], s["Viscous dissipation"], s["Active power"]
physical = -E - V + A
P = s["Polarity power"]
T = s.get("Tangent projection power", np.zeros_like(P))  # runs before the projection: none
renormalisation = s["Renormalisation energy change"]
measured = np.diff(F) / dt[1:]
trapezoid = lambda a: 0.5 * (a[1:] + a[:-1])  # noqa: E731
scale = np.maximum.reduce([np.abs(trapezoid(physical)), E[1:], V[1:], np.abs(A[1:])])
parts = [
    ("total", measured - trapezoid(physical)),
    ("spatial (-(h, R) - physical powers)", trapezoid(P) - trapezoid(physical)),
    ("tangent projection ((h, R - R_T))", trapezoid(T)),
    ("renormalisation", renormalisation[1:] / dt[1:]),
    ("time discretisation", measured - trapezoid(P) - trapezoid(T) - renormalisation[1:] / dt[1:]),
]
residual = s["Energy balance residual"][1:]
worst = np.argmax(np.abs(parts[0][1] / scale))
print("steps", len(measured), "max residual", residual.max(), "at t", s["Time"][1:][np.argmax(residual)])
for name, a in parts:
    a = a / scale
    print(f"{name:45s} max|.| {np.abs(a).max():.3e}  at worst step {a[worst]:+.3e}  rms {np.sqrt((a**2).mean()):.3e}")
