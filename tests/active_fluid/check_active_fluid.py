#!/usr/bin/env python3
"""Checks of active-fluid runs against linear theory (verification.md §A).

Every theoretical number is computed here from the run's own parameters.json,
so a scene's parameters can change without touching the check.

  growth-rate [--tolerance r] [--source mode|kinetic] [--theory bulk|channel|twist|slab]
      measured d ln(amplitude)/dt against sigma(k) (A1), the channel formula (A3), the twist
      rate, or (slab) the slowest even mode cos(k x) theta(z) between plates from the linearised
      eigenproblem of slab_linear_modes.py (Mode component 2: delta p_z, 1: delta p_y);
      --scheme bdf2|bdf3 (fixed steps): against the rate the fully implicit BDF scheme gives that
      mode, log(rho(sigma dt))/dt
  decays | grows            sign of the measured rate (A3 brackets, sign flips; --theory slab too)
  threshold OTHER_RUN       the threshold interpolated from this and another run (A3, 1%; --theory slab too)
  energy-balance --max r    the per-step energy residual (A5; with --skip from t >= skip * t_end)
  relaxation --tolerance r  Maxwell gel at rest (uniform Sigma(0), periodic): <Sigma_xy>, <Sigma_xx -
                            Sigma_yy> against Sigma(0) exp(-t/tau), relative to Sigma(0)
  elastic-energy --tolerance r
                            the same gel: its stored elastic energy and relaxation dissipation
                            against their closed forms (tests/maxwell_checks.py)
  relaxation-order OTHER_RUN --min q
                            the largest relaxation error of OTHER_RUN (a larger step, or a looser
                            tolerance) over this run's is at least q
  viscous-limit OTHER_RUN --min a --max b [--skip s]
                            tau -> 0 of a gel's growth rate: the distance of the measured rate from
                            the viscous fluid's (eta + eta_p) of OTHER_RUN (larger tau) over this
                            run's, divided by the ratio of their tau, lies in [a, b] (first order)
  power-identity --max r    -(h, d_t p_h) (the exact dF_h/dt) against the sum of the physical powers
                            (-elastic - viscous dissipation + active power, - wall friction
                            dissipation, + external and polarity source power where the scene has them) at every state, relative to the
                            largest term: an identity without strongly anchored boundaries
  stable --max r            E1: finite, |p| = 1 at the nodes, dt adapted by > 10x, residual <= r
  monotone-energy           passive runs: F never increases (A2, A5)
  same-as OTHER_RUN         identical statistics (A6): the same steps, rejections and cell counts;
                            F, kinetic energy, max |v| to --max
  velocity-error --max r    relative L2 velocity error against the exact velocity (A8)
  spiral-rotation --spiral-angle psi --core rc --radius R [--tolerance r]
                            A8 spiral in a disk or a cylinder with periodic ends (axis through the
                            origin along z): the first row's 'Angular velocity' (Postprocessors/
                            Rotation axis) against the least-squares rotation rate of the exact flow
                            v_theta = (A/2) r ln((r^2 + rc^2)/(R^2 + rc^2)) (rc = 0: A r ln(r/R)),
                            A = zeta_eff dmu sin(2 psi)/(2 eta_eff): int v_theta r^3 dr / int r^4 dr
  lid-deficit SHORTER_RUN --spiral-angle psi --core rc --radius R [--tolerance r]
                            the spiral between no-slip lids: the deficit d = 1 - Omega/Omega_A8 of
                            the first row's angular velocity is in (0, 1) in both runs and falls as
                            1/H (end layers of fixed thickness): d_short/d_this = H/H_short within r
  order OTHER_RUN --min q   ||v|| of this (finer) run against a coarser one (A8 aster)
  steps-order OTHER_RUN --reference REF --min q
                            adaptive runs: error of the final mode amplitude against REF, this run
                            (more steps) against OTHER_RUN; the order log(e_other/e)/log(N/N_other)
                            in the number N of accepted steps must reach q
  time-order OTHER_RUN --reference REF --min q [--column C]
                            error of the final mode amplitude (or of column C) against REF (same
                            mesh, smallest dt), this run (smaller dt) against OTHER_RUN (A10, time
                            order)
  space-rates COARSER... --expect COLUMN=q ... [--report COLUMN]
                            observed orders of final error columns from the coarser runs to this
                            one (h from the cell count); the finest pair must reach q (A10, space);
                            --report columns are printed only
  core-energy COARSER... --tolerance r
                            E4: successive differences of the final Frank energy (per unit height
                            in 3D) against pi K ln(h_coarse/h_fine); the finest within r, and
                            closer than the one before; every statistic finite
  escaped-radial --tolerance r
                            A9: the final Frank energy per unit height against 3 pi K, the escaped
                            radial structure of a cylinder with radial anchoring (one constant:
                            p = sin chi e_r + cos chi e_z, tan(chi/2) = r/R); F never increases until
                            within 1e-6 of its final value; the final state has |p| = 1 at every node
  snapshot-order OTHER_RUN --min q
                            initial p interpolated from TopoSPAM frames (Gd from the file names):
                            the t = 0 Polarity error of this (finer) frame against OTHER_RUN's; the
                            order log(e_other/e)/log(Gd/Gd_other) must reach q
  rejects-or-fixed          E5: finite, |p| = 1 at the nodes; an adaptive run must have rejected
                            steps and shrunk dt below its first step / --min (explicit stability
                            dt ~ h^2)
"""
import argparse
import json
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402
import slab_linear_modes  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
from maxwell_checks import elastic_energy_deviations, relaxation_error  # noqa: E402


def parameters(run):
    raw = json.load(open(os.path.join(run, "parameters.json")))

    def get(path):
        node = raw
        for part in path.split("/"):
            node = node[part]
        return node["value"]

    physics = {k: float(get("Active fluid/Physics/" + k))
               for k in ("eta", "gamma", "nu", "zeta", "lambda", "Ks", "Kb", "Kt")}
    try:
        physics["dmu"] = float(get("Active fluid/Physics/dmu"))  # constant where linear theory is used
    except ValueError:
        physics["dmu"] = math.nan
    physics["zeta_eff_dmu"] = (physics["zeta"] + physics["nu"] * physics["gamma"] * physics["lambda"]) * physics["dmu"]
    physics["eta_p"] = float(get("Active fluid/Physics/Polymer viscosity"))
    physics["tau"] = float(get("Active fluid/Physics/Relaxation time"))
    physics["initial polymer stress"] = [float(v) for v in get("Active fluid/Physics/Initial polymer stress").split(";")
                                         if v.strip()]
    wave = get("Active fluid/Postprocessors/Mode wave vector")
    physics["k"] = [float(v) for v in wave.split(",")] if wave.strip() else None
    # Perpendicular anchoring: the base state p = e_y (initial angle pi/2 + ...).
    physics["perpendicular"] = get("Active fluid/Initial polarity/Angle").replace(" ", "").startswith("pi/2")
    physics["free_slip"] = get("Boundary conditions/Free-slip boundaries").strip() != ""
    physics["mode component"] = int(get("Active fluid/Postprocessors/Mode component"))
    # Channel height: the box's extent along the last coordinate (y in 2D, z in 3D).
    wall = int(raw["Dimension"]["value"]) - 1
    physics["height"] = [float(v) for v in get("Mesh/Box/Upper corner").split(",")][wall] - \
        [float(v) for v in get("Mesh/Box/Lower corner").split(",")][wall]
    physics["dim"] = wall + 1
    physics["cylinder height"] = float(get("Mesh/Cylinder/Height"))
    physics["fixed step"] = get("Active fluid/Time stepping/Fixed time step") == "true"
    physics["initial step"] = float(get("Active fluid/Time stepping/Initial time step"))
    return physics


def spiral_angular_velocity(P, psi, core, radius):
    """Least-squares rigid rotation rate of the A8 spiral flow: int r v_theta dA / int r^2 dA."""
    eta_eff = P["eta"] + P["gamma"] * P["nu"] ** 2 / 4 * math.sin(2 * psi) ** 2
    A = P["zeta_eff_dmu"] * math.sin(2 * psi) / (2 * eta_eff)
    x, w = np.polynomial.legendre.leggauss(200)
    r = 0.5 * radius * (x + 1)
    w = 0.5 * radius * w
    if core > 0:
        v = 0.5 * A * r * np.log((r ** 2 + core ** 2) / (radius ** 2 + core ** 2))
    else:
        v = A * r * np.log(np.maximum(r, 1e-300) / radius)
    # (r x v).e_z = r v_theta and |r|^2 = r^2, both weighted by the area element r dr.
    return np.sum(w * v * r * r) / np.sum(w * r ** 3)


def finite_and_unit(s):
    """Every statistic finite; |p| = 1 at the independent nodes away from defect cores."""
    finite = all(np.all(np.isfinite(v)) for v in s.values())
    return finite, s["Min nodal |p|"].min()


def final_per_mesh(runs, column):
    """(cells, final value of column) of each run."""
    out = []
    for run in runs:
        s = read_statistics(os.path.join(run, "statistics"))
        out.append((s["Cells"][-1], s[column][-1]))
    return out


def bulk_rate(P):
    """A1: sigma(k) for p0 = e_x, phi the angle between k and p0."""
    kx, ky = P["k"][0], P["k"][1]
    k2 = kx * kx + ky * ky
    phi = math.atan2(ky, kx)
    c2, s2 = math.cos(2 * phi), math.sin(2 * phi)
    K = P["Ks"] * math.sin(phi) ** 2 + P["Kb"] * math.cos(phi) ** 2
    eta_eff = P["eta"] + P["gamma"] * P["nu"] ** 2 / 4 * s2 ** 2
    return (-K * k2 * (1 / P["gamma"] + (1 - P["nu"] * c2) ** 2 / (4 * eta_eff))
            + P["zeta_eff_dmu"] * c2 * (1 - P["nu"] * c2) / (2 * eta_eff))


def channel(P):
    """A3: (rate of the slowest mode, threshold |zeta_eff dmu_c|, unstable sign)."""
    q = (math.pi if P["free_slip"] else 2 * math.pi) / P["height"]
    perpendicular = P["perpendicular"]
    eta, gamma, nu = P["eta"], P["gamma"], P["nu"]
    if perpendicular:  # p = e_y: the splay-free bend mode
        K, a = P["Kb"], 1 - nu
        rate = -K * q * q * (1 / gamma + a * a / (4 * eta)) + P["zeta_eff_dmu"] * a / (2 * eta)
    else:  # p = e_x
        K, a = P["Ks"], 1 + nu
        rate = -K * q * q * (1 / gamma + a * a / (4 * eta)) - P["zeta_eff_dmu"] * a / (2 * eta)
    threshold = K * q * q * (4 * eta + gamma * a * a) / (2 * gamma * abs(a)) if a != 0 else math.inf
    return rate, threshold


def slab(P):
    """Plates normal to z, p0 = e_x, lateral wave vector (k, 0, 0): (rate of the slowest even
    mode, threshold |zeta_eff dmu_c| of that mode family). The Fourier amplitude along x, summed
    over z, sees only modes even about the mid-plane."""
    k = P["k"]
    if P["dim"] != 3 or k[1] != 0 or k[2] != 0:
        raise SystemExit("slab theory: a 3D run with Mode wave vector = k, 0, 0")
    branch = {2: "out-of-plane", 1: "in-plane"}[P["mode component"]]
    walls = "free-slip" if P["free_slip"] else "no-slip"
    args = (P, k[0], P["height"], walls, True, branch)
    return slab_linear_modes.growth_rate(*args), slab_linear_modes.threshold(*args)


def with_maxwell_viscosity(rate_of, P):
    """A linear mode ~ exp(sigma t) of a Maxwell gel: the linearised stress is
    Sigma = 2 eta_p D/(1 + sigma tau), so the rate solves sigma = rate_of(eta + eta_p/(1 + sigma tau))
    (fixed point from the viscous eta + eta_p; the viscous rate when eta_p = 0)."""
    if P["eta_p"] == 0:
        return rate_of(P)
    sigma = rate_of(dict(P, eta=P["eta"] + P["eta_p"]))
    for _ in range(200):
        new = rate_of(dict(P, eta=P["eta"] + P["eta_p"] / (1 + sigma * P["tau"])))
        if abs(new - sigma) <= 1e-14 * max(abs(new), 1e-300):
            return new
        sigma = new
    raise SystemExit("the viscoelastic growth rate did not converge")


def linear_theory(P, theory):
    """(rate, threshold) of the channel (A3) or of a slab mode."""
    return slab(P) if theory == "slab" else channel(P)


def discrete_rate(sigma, P, scheme):
    """The rate of a mode y' = sigma y under a fixed-step BDF scheme: log(rho)/dt, rho the
    principal root of its characteristic polynomial at z = sigma dt."""
    if not P["fixed step"]:
        raise SystemExit("--scheme needs a run with 'Fixed time step = true'")
    dt = P["initial step"]
    z = sigma * dt
    coefficients = {"bdf2": [1.5 - z, -2, 0.5], "bdf3": [11 / 6 - z, -3, 1.5, -1 / 3]}[scheme]
    rho = max(np.roots(coefficients), key=lambda r: abs(r))
    return math.log(rho.real) / dt


def measured_rate(run, source, skip):
    s = read_statistics(os.path.join(run, "statistics"))
    t = s["Time"]
    if source == "mode":
        y = np.log(s["Mode amplitude"])
    else:
        y = 0.5 * np.log(s["Kinetic energy"])
    keep = t >= skip * t[-1]
    return np.polyfit(t[keep], y[keep], 1)[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("check")
    parser.add_argument("other", nargs="?")
    parser.add_argument("--run", default=".")
    parser.add_argument("--tolerance", type=float, default=0.005)
    parser.add_argument("--source", default="mode", choices=["mode", "kinetic"])
    parser.add_argument("--theory", default="bulk", choices=["bulk", "channel", "twist", "slab"])
    parser.add_argument("--skip", type=float, default=0.0, help="fit only t >= skip * t_end")
    parser.add_argument("--scheme", choices=["bdf2", "bdf3"],
                        help="growth-rate: compare with the rate of the fixed-step scheme (fully implicit "
                             "BDF) applied to the theory's mode, log(rho(sigma dt))/dt")
    parser.add_argument("--max", type=float)
    parser.add_argument("--reference", help="time-order, steps-order: the most accurate run")
    parser.add_argument("--column", default="Mode amplitude", help="time-order, steps-order: the compared statistic")
    parser.add_argument("--min", type=float)
    parser.add_argument("--expect", action="append", default=[], help="space-rates: COLUMN=order")
    parser.add_argument("--report", action="append", default=[], help="space-rates: COLUMN, printed only")
    parser.add_argument("--spiral-angle", type=float)
    parser.add_argument("--core", type=float, default=0.0)
    parser.add_argument("--radius", type=float, default=1.0)
    a, extra = parser.parse_known_args()
    if extra and a.check not in ("space-rates", "core-energy"):
        parser.error("unexpected arguments " + " ".join(extra))
    coarser = ([a.other] if a.other else []) + extra
    P = parameters(a.run)
    ok = True
    if a.check == "growth-rate":
        sigma = measured_rate(a.run, a.source, a.skip)
        if a.theory == "twist":  # 3D: delta p_z with k normal to p0
            theory = -P["Kt"] * sum(k * k for k in P["k"]) / P["gamma"]
        else:
            theory = with_maxwell_viscosity(
                bulk_rate if a.theory == "bulk" else (lambda Q: linear_theory(Q, a.theory)[0]), P)
        if a.scheme:
            theory = discrete_rate(theory, P, a.scheme)
        error = abs(sigma / theory - 1)
        print(f"growth rate: measured {sigma:.6g}, theory {theory:.6g}, relative difference {error:.3g} "
              f"(allowed {a.tolerance})")
        ok = error <= a.tolerance
    elif a.check in ("decays", "grows"):
        sigma = measured_rate(a.run, a.source, a.skip)
        rate, threshold = linear_theory(P, a.theory)
        print(f"rate {sigma:.4g} (theory {rate:.4g}); |zeta_eff dmu| = {abs(P['zeta_eff_dmu']):.5g}, "
              f"threshold {threshold:.5g}")
        ok = sigma < 0 if a.check == "decays" else sigma > 0
    elif a.check == "threshold":
        # sigma is linear in the activity: interpolate its zero between the two runs.
        Q = parameters(a.other)
        s1, s2 = measured_rate(a.other, a.source, a.skip), measured_rate(a.run, a.source, a.skip)
        z1, z2 = abs(Q["zeta_eff_dmu"]), abs(P["zeta_eff_dmu"])
        measured = z1 + (z2 - z1) * s1 / (s1 - s2)
        theory = linear_theory(P, a.theory)[1]
        error = abs(measured / theory - 1)
        print(f"threshold |zeta_eff dmu_c|: bracketed by {z1:.5g} (rate {s1:.3g}) and {z2:.5g} (rate {s2:.3g}), "
              f"interpolated {measured:.6g}, theory {theory:.6g}, relative difference {error:.2g}")
        ok = error <= 0.01 and s1 * s2 < 0
    elif a.check == "energy-balance":
        s = read_statistics(os.path.join(a.run, "statistics"))
        kept = s["Energy balance residual"][1:][s["Time"][1:] >= a.skip * s["Time"][-1]]
        worst = kept.max()
        print(f"largest energy-balance residual over {len(kept)} steps (t >= {a.skip * s['Time'][-1]:g}): "
              f"{worst:.3g} (allowed {a.max})")
        ok = worst <= a.max
    elif a.check in ("relaxation", "relaxation-order", "elastic-energy"):
        s = read_statistics(os.path.join(a.run, "statistics"))
        if a.check == "relaxation":
            error = relaxation_error(s, P["eta_p"], P["tau"], P["initial polymer stress"])
            print(f"largest relative deviation from Sigma(0) exp(-t/tau): {error:.3e} (allowed {a.tolerance})")
            ok = error <= a.tolerance
        elif a.check == "relaxation-order":
            Q = parameters(a.other)
            error = relaxation_error(s, P["eta_p"], P["tau"], P["initial polymer stress"])
            coarse = relaxation_error(read_statistics(os.path.join(a.other, "statistics")), Q["eta_p"], Q["tau"],
                                      Q["initial polymer stress"])
            print(f"relaxation error {coarse:.3e} ({a.other}) -> {error:.3e}: falls by {coarse / error:.3f} "
                  f"(allowed >= {a.min})")
            ok = coarse / error >= a.min
        else:
            raw = json.load(open(os.path.join(a.run, "parameters.json")))["Mesh"]["Box"]
            volume = float(np.prod([float(u) - float(l) for u, l in zip(raw["Upper corner"]["value"].split(","),
                                                                        raw["Lower corner"]["value"].split(","))][:P["dim"]]))
            ok = True
            for column, (worst, initial) in elastic_energy_deviations(s, P["eta_p"], P["tau"],
                                                                      P["initial polymer stress"], volume).items():
                print(f"{column} against its closed form: largest deviation {worst:.3e} of the initial {initial:.6g} "
                      f"(allowed {a.tolerance})")
                ok = ok and worst <= a.tolerance
    elif a.check == "viscous-limit":
        Q = parameters(a.other)
        viscous = bulk_rate(dict(P, eta=P["eta"] + P["eta_p"]))
        near, far = measured_rate(a.run, a.source, a.skip), measured_rate(a.other, a.source, a.skip)
        ratio = (abs(far - viscous) / abs(near - viscous)) / (Q["tau"] / P["tau"])
        print(f"growth rates {far:.6g} (tau {Q['tau']:g}) and {near:.6g} (tau {P['tau']:g}) against the viscous "
              f"{viscous:.6g} (eta + eta_p): distance ratio / tau ratio = {ratio:.4f} (allowed [{a.min}, {a.max}])")
        ok = a.min <= ratio <= a.max
    elif a.check == "power-identity":
        s = read_statistics(os.path.join(a.run, "statistics"))
        supplied = [s[c] for c in ("External power", "Polarity source power") if c in s]
        friction = s["Wall friction dissipation"] if "Wall friction dissipation" in s else 0 * s["Active power"]
        terms = -s["Elastic dissipation"] - s["Viscous dissipation"] - friction + s["Active power"] + sum(supplied)
        scale = np.maximum.reduce([np.abs(terms), s["Elastic dissipation"], s["Viscous dissipation"], friction,
                                   np.abs(s["Active power"]), *map(np.abs, supplied), np.full(len(terms), 1e-300)])
        worst = np.max(np.abs(s["Polarity power"] - terms) / scale)
        print(f"largest |-(h, d_t p) - (physical powers)| / scale over {len(terms)} states: {worst:.3g} "
              f"(allowed {a.max})")
        ok = worst <= a.max
    elif a.check == "stable":
        s = read_statistics(os.path.join(a.run, "statistics"))
        finite, unit = finite_and_unit(s)
        dt = s["dt"][1:]
        worst = s["Energy balance residual"][2:].max()
        print(f"{len(dt)} steps, all finite: {finite}; min nodal |p| {unit:.12g}; dt from {dt.max():.3g} "
              f"down to {dt.min():.3g}; largest energy-balance residual {worst:.3g} (allowed {a.max})")
        ok = finite and unit >= 1 - 1e-9 and dt.min() < dt.max() / 10 and worst <= a.max
    elif a.check == "spiral-rotation":
        measured = read_statistics(os.path.join(a.run, "statistics"))["Angular velocity"][0]
        theory = spiral_angular_velocity(P, a.spiral_angle, a.core, a.radius)
        error = abs(measured / theory - 1)
        print(f"angular velocity of the flow: measured {measured:.6g}, A8 theory {theory:.6g}, relative "
              f"difference {error:.3g} (allowed {a.tolerance})")
        ok = error <= a.tolerance
    elif a.check == "lid-deficit":
        theory = spiral_angular_velocity(P, a.spiral_angle, a.core, a.radius)
        deficits = []
        for run in (a.other, a.run):
            omega = read_statistics(os.path.join(run, "statistics"))["Angular velocity"][0]
            deficits.append(1 - omega / theory)
            height = parameters(run)["cylinder height"]
            print(f"H = {height:g}: angular velocity {omega:.6g}, periodic A8 theory {theory:.6g}, "
                  f"deficit {deficits[-1]:.4g}")
        ratio = deficits[0] / deficits[1]
        expected = P["cylinder height"] / parameters(a.other)["cylinder height"]
        print(f"deficit ratio {ratio:.4g}, 1/H predicts {expected:g} (allowed relative difference {a.tolerance})")
        ok = all(0 < d < 1 for d in deficits) and abs(ratio / expected - 1) <= a.tolerance
    elif a.check == "monotone-energy":
        F = read_statistics(os.path.join(a.run, "statistics"))["Frank energy"]
        rise = np.max(np.diff(F) / F[:-1])
        print(f"largest relative rise of F per step: {rise:.3g}")
        ok = rise <= 1e-12
    elif a.check == "snapshot-order":
        def error_and_gd(run):
            raw = json.load(open(os.path.join(run, "parameters.json")))
            name = raw["Active fluid"]["Initial polarity"]["File"]["value"]
            gd = int(re.search(r"Gd(\d+)", name, re.IGNORECASE).group(1))
            return read_statistics(os.path.join(run, "statistics"))["Polarity error"][0], gd
        (e, gd), (e_other, gd_other) = error_and_gd(a.run), error_and_gd(a.other)
        order = math.log(e_other / e) / math.log(gd / gd_other)
        print(f"relative L2 error of the interpolated p: Gd = {gd_other}: {e_other:.4g}, Gd = {gd}: {e:.4g}; "
              f"order {order:.3f} (required {a.min})")
        ok = order >= a.min
    elif a.check == "same-as":
        s, o = read_statistics(os.path.join(a.run, "statistics")), read_statistics(os.path.join(a.other, "statistics"))
        worst = 0
        for column in ("Frank energy", "Kinetic energy", "Max velocity"):
            worst = max(worst, np.max(np.abs(s[column] - o[column]) / np.maximum(np.abs(o[column]), 1e-300)))
        print(f"largest relative difference of F, kinetic energy, max |v|: {worst:.3g} (allowed {a.max})")
        ok = len(s["Time"]) == len(o["Time"]) and worst <= a.max
        # The same steps on the same meshes: rejections and cell counts exactly.
        for column in ("Rejected steps", "Cells"):
            if ok and column in s and column in o:
                same = np.array_equal(s[column], o[column])
                print(f"{column}: {'identical' if same else 'different'} ({s[column][-1]:g} and {o[column][-1]:g} at the end)")
                ok = ok and same
    elif a.check == "velocity-error":
        e = read_statistics(os.path.join(a.run, "statistics"))["Velocity error"][-1]
        print(f"relative L2 velocity error {e:.3g} (allowed {a.max})")
        ok = e <= a.max
    elif a.check == "order":
        fine = read_statistics(os.path.join(a.run, "statistics"))
        coarse = read_statistics(os.path.join(a.other, "statistics"))
        vf, vc = math.sqrt(fine["Kinetic energy"][-1]), math.sqrt(coarse["Kinetic energy"][-1])
        hf, hc = fine["Cells"][-1] ** (-1 / P["dim"]), coarse["Cells"][-1] ** (-1 / P["dim"])
        order = math.log(vc / vf) / math.log(hc / hf)
        print(f"||v||: {vc:.3g} -> {vf:.3g}, observed order {order:.3g} (required {a.min})")
        ok = order >= a.min
    elif a.check in ("time-order", "steps-order"):
        # The step size: the fixed dt (time-order) or 1/N for N accepted steps (steps-order).
        def final(run):
            s = read_statistics(os.path.join(run, "statistics"))
            step = s["dt"][1] if a.check == "time-order" else 1 / (len(s["Time"]) - 1)
            return s[a.column][-1], step
        unit = (lambda h: f"dt {h:g}") if a.check == "time-order" else (lambda h: f"{round(1 / h)} steps")
        reference = final(a.reference)[0]
        (fine, h_fine), (coarse, h_coarse) = final(a.run), final(a.other)
        e_fine, e_coarse = abs(fine / reference - 1), abs(coarse / reference - 1)
        order = math.log(e_coarse / e_fine) / math.log(h_coarse / h_fine)
        print(f"relative error of the final '{a.column}' against {unit(final(a.reference)[1])}: {e_coarse:.3g} ({unit(h_coarse)}) "
              f"-> {e_fine:.3g} ({unit(h_fine)}): order {order:.3g} (required {a.min})")
        ok = order >= a.min
    elif a.check == "space-rates":
        runs = coarser + [a.run]
        d = P["dim"]
        for item in a.expect + [c + "=" for c in a.report]:
            column, required = item.rsplit("=", 1)
            values = final_per_mesh(runs, column)
            orders = [math.log(e0 / e1) / math.log((n1 / n0) ** (1 / d))
                      for (n0, e0), (n1, e1) in zip(values, values[1:])]
            print(f"{column}: " + ", ".join(f"{e:.3e} ({int(n)} cells)" for n, e in values) +
                  "; orders " + ", ".join(f"{q:.3f}" for q in orders) +
                  (f" (finest required >= {required})" if required else " (not asserted)"))
            ok = ok and (not required or orders[-1] >= float(required))
    elif a.check == "core-energy":
        runs = coarser + [a.run]
        d = P["dim"]
        K = P["Ks"]
        if not (P["Kb"] == K and (d == 2 or P["Kt"] == K)):
            parser.error("core-energy needs one Frank constant")
        length = P["cylinder height"] if d == 3 else 1
        values = final_per_mesh(runs, "Frank energy")
        deviations = []
        for (n0, F0), (n1, F1) in zip(values, values[1:]):
            theory = math.pi * K * math.log((n1 / n0) ** (1 / d))
            measured = (F1 - F0) / length
            deviations.append(abs(measured / theory - 1))
            print(f"F{' per unit height' if d == 3 else ''}: {F0 / length:.6g} ({int(n0)} cells) -> "
                  f"{F1 / length:.6g} ({int(n1)} cells): difference {measured:.6g}, "
                  f"pi K ln(h/h') = {theory:.6g}, relative deviation {deviations[-1]:.3g}")
        for run in runs:
            finite, unit = finite_and_unit(read_statistics(os.path.join(run, "statistics")))
            ok = ok and finite
        print(f"all statistics finite: {ok}; allowed deviation {a.tolerance}, decreasing under refinement")
        ok = ok and deviations[-1] <= a.tolerance and all(b < c for b, c in zip(deviations[1:], deviations))
    elif a.check == "escaped-radial":
        K = P["Ks"]
        if not (P["Kb"] == K and P["Kt"] == K and P["dim"] == 3):
            parser.error("escaped-radial needs 3D and one Frank constant")
        s = read_statistics(os.path.join(a.run, "statistics"))
        finite, unit = finite_and_unit(s)
        F = s["Frank energy"]
        per_height = F[-1] / P["cylinder height"]
        deviation = abs(per_height / (3 * math.pi * K) - 1)
        # Descent, except on the converged floor (within 1e-6 of the final F), where the
        # nodal renormalisation moves F by ~1e-8 either way.
        rises = np.diff(F) / F[:-1]
        away = (F[:-1] - F[-1]) / F[-1] > 1e-6
        rise = np.max(rises[away], initial=0)
        floor = np.max(rises[~away], initial=0)
        print(f"F per unit height {F[0] / P['cylinder height']:.8g} -> {per_height:.8g}, 3 pi K = "
              f"{3 * math.pi * K:.8g}: relative deviation {deviation:.3g} (allowed {a.tolerance}); "
              f"largest relative rise of F per step {rise:.3g} before the final 1e-6, {floor:.3g} after; "
              f"final min nodal |p| {s['Min nodal |p|'][-1]:.12g}, core nodes {int(s['Core nodes'][-1])}; "
              f"all finite: {finite}")
        ok = finite and deviation <= a.tolerance and rise <= 1e-12 and s["Min nodal |p|"][-1] >= 1 - 1e-9
    elif a.check == "rejects-or-fixed":
        s = read_statistics(os.path.join(a.run, "statistics"))
        finite, unit = finite_and_unit(s)
        dt = s["dt"][1:]
        print(f"{len(dt)} steps, all finite: {finite}; min nodal |p| {unit:.12g}; dt {P['initial step']:.3g} "
              f"initially, {dt.min():.3g} smallest; {int(s['Rejected steps'][-1])} rejected")
        ok = finite and unit >= 1 - 1e-9
        if not P["fixed step"]:
            ok = ok and s["Rejected steps"][-1] > 0 and dt.min() <= P["initial step"] / a.min
    else:
        parser.error("unknown check " + a.check)
    print("PASS" if ok else "FAIL")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
