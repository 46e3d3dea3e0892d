#!/usr/bin/env python3
"""Checks of active-nematic runs against theory (doc/active_nematic.md derives it).

Every theoretical number is computed here from the run's own parameters.json.

  equilibrium --tolerance r   the final mean order against S_eq of the Landau coefficients
                              (2D sqrt(-2A/C); 3D (-B + sqrt(B^2 - 24AC))/(4C)) and the final
                              free energy per volume against f(S_eq), relative
  growth-rate --tolerance r   channel (free-slip walls, strong planar anchoring, x periodic):
                              d ln|v|/dt against sigma = a zeta/(2 eta) - a^2 L q^2/(2 eta)
                              - Gamma L q^2, q = pi/h, a = xi - S (2D), xi (S + 2)/3 - S (3D),
                              L = L1 + L2/2
  decays | grows              the sign of the measured rate
  threshold OTHER_RUN         zeta at the interpolated zero of the rate of this and another run
                              against zeta_c = L q^2 (2 eta Gamma + a^2)/a, 1%
  energy-balance --max r [--skip t]
                              the per-step energy residual (from time t on)
  monotone-energy             F (a gel: F + F_p, its stored Maxwell energy) never increases
                              (passive runs)
  power-identity --max r      int H : (-(v.grad)Q + S(grad v, Q)) = viscous dissipation - active power
                              at every state (the momentum equation tested with v_h), relative
  second-order OTHER_RUN --min q [--skip t]
                              the largest energy residual (from time t on) of OTHER_RUN (twice the
                              step) over this run's is at least q (4 for a second-order scheme)
  annihilation RUN... --min-exponent a --max-exponent b --symmetry r
                              passive pairs without flow at separations d_i (this run and RUNs):
                              t_a/d^2 increases with d (the logarithmic drag), the local exponents
                              d ln t_a / d ln d lie in [a, b], and the two defects travel the same
                              distance to the annihilation point within r (equal mobilities)
  backflow OTHER_RUN          this pair with flow annihilates before OTHER_RUN (the same pair
                              without flow), and the +1/2 travels further than the -1/2
  activity PASSIVE_RUN --sign s
                              a pair with activity against the same pair passive: s = +1, the
                              annihilation is later (extensile +1/2 driven away from its partner),
                              s = -1 earlier
  adaptive-annihilation UNIFORM_RUN --tolerance r --level L
                              an adaptive pair run: the defect cells are at level L (the finest)
                              in the last row before annihilation, and t_a is within r of the
                              uniform run's
  same-as OTHER_RUN --max r   the same steps and defect counts; F, kinetic energy, mean order to r
  relaxation --tolerance r    Maxwell gel at rest: the mean polymer stress Sigma_xy(t) and normal
                              stress difference against Sigma(0) exp(-t/tau), relative to Sigma(0)
  elastic-energy --tolerance r
                              Maxwell gel at rest: the stored elastic energy against its closed form
                              G/2 (tr C - d - ln det C) x volume, C = I + Sigma(0) exp(-t/tau)/G,
                              G = eta_p/tau, and its relaxation dissipation against
                              G/(2 tau) tr(C + C^-1 - 2I) x volume, relative to the initial values
  relaxation-order OTHER_RUN --min q
                              the largest relaxation error of OTHER_RUN (a larger step, or a looser
                              tolerance) over this run's is at least q
  moduli --tolerance r        oscillatory shear (top plate velocity sin(w t)): G' and G'' from the
                              mean shear stress fitted over the last two periods (a sin + b cos,
                              against the fitted mean shear rate) against the Maxwell moduli with
                              solvent, G' = eta_p w^2 tau/(1 + w^2 tau^2), G'' = eta w + eta_p w/(1 + w^2 tau^2)
  viscous-limit OTHER_RUN --min a --max b
                              tau -> 0: the distance of the fitted complex modulus from the viscous
                              one, i w (eta + eta_p), of OTHER_RUN (larger tau) over this run's, divided
                              by the ratio of their tau, lies in [a, b] (first order in tau)
"""
import argparse
import csv
import json
import math
import re
from fractions import Fraction
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
from topofem_statistics import read_statistics  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
from maxwell_checks import elastic_energy_deviations, relaxation_error  # noqa: E402


def parameters(run):
    raw = json.load(open(os.path.join(run, "parameters.json")))

    def get(path):
        node = raw
        for part in path.split("/"):
            node = node[part]
        return node["value"]

    P = {k: float(get("Active nematic/Physics/" + k)) for k in ("eta", "Gamma", "xi", "zeta", "A", "B", "C", "L1", "L2")}
    P["eta_p"] = float(get("Active nematic/Physics/Polymer viscosity"))
    P["tau"] = float(get("Active nematic/Physics/Relaxation time"))
    P["initial polymer stress"] = [float(v) for v in get("Active nematic/Physics/Initial polymer stress").split(";")
                                   if v.strip()]
    match = re.fullmatch(r"sin\(([0-9.]+) \* t\); 0; 0", get("Boundary conditions/Prescribed velocity").strip())
    P["omega"] = float(match.group(1)) if match else None
    P["dim"] = int(raw["Dimension"]["value"])
    lower = [float(v) for v in get("Mesh/Box/Lower corner").split(",")][:P["dim"]]
    upper = [float(v) for v in get("Mesh/Box/Upper corner").split(",")][:P["dim"]]
    P["extent"] = [u - l for u, l in zip(upper, lower)]
    P["height"] = P["extent"][-1]
    P["defects"] = []
    for item in get("Active nematic/Initial order/Defects").split(";"):
        if item.strip():
            words = item.split()
            P["defects"].append((float(Fraction(words[0])), float(words[1]), float(words[2])))
    return P


def equilibrium_order(P):
    A, B, C = P["A"], P["B"], P["C"]
    if P["dim"] == 2:
        return math.sqrt(-2 * A / C)
    return (-B + math.sqrt(B * B - 24 * A * C)) / (4 * C)


def bulk_energy(P, S):
    A, B, C = P["A"], P["B"], P["C"]
    if P["dim"] == 2:  # tr Q^2 = S^2/2
        return A * S * S / 4 + C * S ** 4 / 16
    return A * S * S / 3 + 2 * B * S ** 3 / 27 + C * S ** 4 / 9  # tr Q^2 = 2S^2/3, tr Q^3 = 2S^3/9


def channel(P):
    """(rate of the slowest mode, threshold zeta_c) of the free-slip channel. A Maxwell stress
    (eta_p, tau) answers a mode growing as exp(sigma t) with the viscosity eta_p/(1 + sigma tau):
    the rate solves the formula with eta(sigma) = eta + eta_p/(1 + sigma tau) (fixed point), and the
    threshold (sigma = 0) is that of eta + eta_p."""
    S = equilibrium_order(P)
    q = math.pi / P["height"]
    # The director's flow alignment in the plane of the shear: xi (Qt_xx + Qt_zz) - S with
    # Qt = Q + I/d, i.e. xi - S in 2D and xi (S + 2)/3 - S in 3D.
    d = (P["xi"] if P["dim"] == 2 else P["xi"] * (S + 2) / 3) - S

    # The mode delta Q_xy(y) (delta Q_xz(z) in 3D) feels L2 |div Q|^2/2 through (div Q)_x = d_y Q_xy,
    # half of its |grad Q|^2 weight (|grad Q|^2 counts Q_xy and Q_yx): L = L1 + L2/2.
    L = P["L1"] + P["L2"] / 2

    def rate_at(eta):
        return d * P["zeta"] / (2 * eta) - d * d * L * q * q / (2 * eta) - P["Gamma"] * L * q * q

    rate = rate_at(P["eta"] + P["eta_p"])
    for _ in range(500 if P["eta_p"] > 0 else 0):
        rate = rate_at(P["eta"] + P["eta_p"] / (1 + rate * P["tau"]))
    eta = P["eta"] + P["eta_p"]
    threshold = L * q * q * (2 * eta * P["Gamma"] + d * d) / d
    return rate, threshold


def measured_rate(run, skip):
    skip = 0.2 if skip is None else skip
    s = read_statistics(os.path.join(run, "statistics"))
    t = s["Time"]
    keep = t >= skip * t[-1]
    return np.polyfit(t[keep], 0.5 * np.log(s["Kinetic energy"][keep]), 1)[0]


def annihilation(run):
    """(t_a, distance travelled by the +1/2, by the -1/2) of a pair run (defects.csv)."""
    s = read_statistics(os.path.join(run, "statistics"))
    zero = np.nonzero(s["Defects"] == 0)[0]
    if len(zero) == 0:
        sys.exit(f"{run}: the pair did not annihilate by t = {s['Time'][-1]}")
    rows = list(csv.DictReader(open(os.path.join(run, "defects.csv"))))
    first = {float(r["charge"]): (float(r["x"]), float(r["y"])) for r in rows if int(r["step"]) == 0}
    last_step = max(int(r["step"]) for r in rows)
    last = {float(r["charge"]): (float(r["x"]), float(r["y"])) for r in rows if int(r["step"]) == last_step}
    if sorted(first) != [-0.5, 0.5] or sorted(last) != [-0.5, 0.5]:
        sys.exit(f"{run}: expected one +1/2 and one -1/2 at the start and before annihilation: {first}, {last}")
    travel = {k: math.dist(first[k], last[k]) for k in first}
    # The last pair seen is a core spacing apart: add half of it to each side.
    gap = math.dist(last[0.5], last[-0.5])
    return s["Time"][zero[0]], travel[0.5] + gap / 2, travel[-0.5] + gap / 2


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("check")
    parser.add_argument("others", nargs="*")
    parser.add_argument("--run", default=".")
    parser.add_argument("--tolerance", type=float, default=0.005)
    parser.add_argument("--max", type=float)
    parser.add_argument("--min", type=float)
    parser.add_argument("--skip", type=float, default=None)
    parser.add_argument("--min-exponent", type=float)
    parser.add_argument("--max-exponent", type=float)
    parser.add_argument("--symmetry", type=float)
    parser.add_argument("--sign", type=int)
    parser.add_argument("--level", type=int)
    a = parser.parse_args()
    run = a.run
    if a.check in ("energy-balance", "second-order") and a.skip is None:
        a.skip = 0
    P = parameters(run)
    s = read_statistics(os.path.join(run, "statistics"))
    if not all(np.all(np.isfinite(v)) for v in s.values()):
        sys.exit(f"{run}: non-finite statistics")
    ok = True

    def report(text, good):
        nonlocal ok
        print(("ok   " if good else "FAIL ") + text)
        ok = ok and good

    if a.check == "equilibrium":
        S_eq = equilibrium_order(P)
        volume = float(np.prod(P["extent"]))
        S = s["Mean order"][-1]
        f = s["Free energy"][-1] / volume
        report(f"mean order {S:.10g} against S_eq {S_eq:.10g} (relative {abs(S / S_eq - 1):.2e} <= {a.tolerance})",
               abs(S / S_eq - 1) <= a.tolerance)
        f_eq = bulk_energy(P, S_eq)
        report(f"F/volume {f:.10g} against f(S_eq) {f_eq:.10g} (relative {abs(f / f_eq - 1):.2e} <= {a.tolerance})",
               abs(f / f_eq - 1) <= a.tolerance)
    elif a.check in ("growth-rate", "decays", "grows"):
        theory, threshold = channel(P)
        rate = measured_rate(run, a.skip)
        if a.check == "growth-rate":
            error = abs(rate / theory - 1)
            report(f"growth rate {rate:.6g} against {theory:.6g} (zeta/zeta_c = {P['zeta'] / threshold:.4f}): relative "
                   f"{error:.2e} <= {a.tolerance}", error <= a.tolerance)
        else:
            want = rate > 0 if a.check == "grows" else rate < 0
            report(f"rate {rate:.6g} {a.check[:-1]}s (theory {theory:.6g}, zeta/zeta_c = {P['zeta'] / threshold:.4f})",
                   want and (theory > 0) == (rate > 0))
    elif a.check == "threshold":
        other = a.others[0]
        Q = parameters(other)
        r1, r2 = measured_rate(run, a.skip), measured_rate(other, a.skip)
        z1, z2 = P["zeta"], Q["zeta"]
        zeta_star = z1 - r1 * (z2 - z1) / (r2 - r1)
        threshold = channel(P)[1]
        error = abs(zeta_star / threshold - 1)
        report(f"threshold {zeta_star:.6g} (rates {r1:.4g} at {z1:.6g}, {r2:.4g} at {z2:.6g}) against {threshold:.6g}: "
               f"relative {error:.2e} <= 0.01; bracketed {r1 * r2 < 0}", error <= 0.01 and r1 * r2 < 0)
    elif a.check == "energy-balance":
        worst = float(np.max(s["Energy balance residual"][s["Time"] >= a.skip]))
        report(f"largest energy-balance residual for t >= {a.skip}: {worst:.3e} <= {a.max}", worst <= a.max)
    elif a.check == "power-identity":
        worst = float(np.max(s["Power identity residual"]))
        report(f"largest power-identity residual {worst:.3e} <= {a.max}", worst <= a.max)
    elif a.check == "monotone-energy":
        gel = "Polymer elastic energy" in s
        F = s["Free energy"] + (s["Polymer elastic energy"] if gel else 0)
        rise = float(np.max(np.diff(F))) if len(F) > 1 else 0
        name = "F + F_p" if gel else "F"
        report(f"largest rise of {name} between steps {rise:.3e} <= 1e-12 |{name}|",
               rise <= 1e-12 * max(abs(F).max(), 1))
    elif a.check == "second-order":
        coarse = read_statistics(os.path.join(a.others[0], "statistics"))
        worst = [float(np.max(x["Energy balance residual"][x["Time"] >= a.skip])) for x in (coarse, s)]
        ratio = worst[0] / worst[1]
        report(f"largest energy residual for t >= {a.skip}: {worst[0]:.3e} -> {worst[1]:.3e} when dt halves: "
               f"falls by {ratio:.3f} (>= {a.min})", ratio >= a.min)
    elif a.check == "annihilation":
        runs = [run] + a.others
        data = []
        for r in runs:
            Pr = parameters(r)
            (k1, x1, y1), (k2, x2, y2) = Pr["defects"]
            d = math.hypot(x2 - x1, y2 - y1)
            t, plus, minus = annihilation(r)
            data.append((d, t, plus, minus, r))
        data.sort()
        for d, t, plus, minus, r in data:
            asym = abs(plus - minus) / (plus + minus) * 2
            print(f"     d = {d:g}: t_a = {t:g}, t_a/d^2 = {t / d ** 2:.5g}, travelled +1/2 {plus:.4g}, -1/2 {minus:.4g}")
            report(f"d = {d:g}: the defects travel equal distances, relative difference {asym:.3f} <= {a.symmetry}",
                   asym <= a.symmetry)
        for (d1, t1, *_), (d2, t2, *_) in zip(data, data[1:]):
            exponent = math.log(t2 / t1) / math.log(d2 / d1)
            report(f"d {d1:g} -> {d2:g}: t_a/d^2 rises ({t1 / d1 ** 2:.5g} -> {t2 / d2 ** 2:.5g}); local exponent "
                   f"{exponent:.3f} in [{a.min_exponent}, {a.max_exponent}]",
                   t2 / d2 ** 2 > t1 / d1 ** 2 and a.min_exponent <= exponent <= a.max_exponent)
    elif a.check == "backflow":
        t, plus, minus = annihilation(run)
        t_dry, *_ = annihilation(a.others[0])
        report(f"with flow t_a = {t:g} < {t_dry:g} without", t < t_dry)
        report(f"with flow the +1/2 travels further: {plus:.4g} > {minus:.4g}", plus > minus)
    elif a.check == "activity":
        t, *_ = annihilation(run)
        t_passive, *_ = annihilation(a.others[0])
        later = t > t_passive
        report(f"zeta = {P['zeta']:g}: t_a = {t:g}, passive {t_passive:g}: {'later' if later else 'earlier'} "
               f"(expected {'later' if a.sign > 0 else 'earlier'})", later == (a.sign > 0))
    elif a.check == "adaptive-annihilation":
        t, *_ = annihilation(run)
        t_uniform, *_ = annihilation(a.others[0])
        with_defects = np.nonzero(s["Defects"] > 0)[0]
        level = int(s["Min level at defects"][with_defects[-1]])
        report(f"defect cells at level {level} before annihilation (finest {a.level})", level == a.level)
        report(f"t_a = {t:g} against {t_uniform:g} on the uniform mesh: relative {abs(t / t_uniform - 1):.3f} <= "
               f"{a.tolerance}", abs(t / t_uniform - 1) <= a.tolerance)
    elif a.check == "same-as":
        o = read_statistics(os.path.join(a.others[0], "statistics"))
        report(f"same number of steps ({len(s['Time'])}, {len(o['Time'])})", len(s["Time"]) == len(o["Time"]))
        if len(s["Time"]) == len(o["Time"]):
            for column in ("Free energy", "Kinetic energy", "Mean order"):
                if column in s:
                    scale = max(np.max(np.abs(s[column])), 1e-300)
                    diff = float(np.max(np.abs(s[column] - o[column])) / scale)
                    report(f"{column}: relative difference {diff:.2e} <= {a.max}", diff <= a.max)
            if "Defects" in s:
                report("same defect counts", bool(np.all(s["Defects"] == o["Defects"])))
    elif a.check in ("relaxation", "relaxation-order"):
        def run_error(r, Pr):
            return relaxation_error(read_statistics(os.path.join(r, "statistics")), Pr["eta_p"], Pr["tau"],
                                    Pr["initial polymer stress"])
        error = run_error(run, P)
        if a.check == "relaxation":
            report(f"largest relative deviation from Sigma(0) exp(-t/tau): {error:.3e} <= {a.tolerance}",
                   error <= a.tolerance)
        else:
            coarse = run_error(a.others[0], parameters(a.others[0]))
            report(f"relaxation error {coarse:.3e} ({a.others[0]}) -> {error:.3e}: falls by {coarse / error:.3f} "
                   f"(>= {a.min})", coarse / error >= a.min)
    elif a.check == "elastic-energy":
        deviations = elastic_energy_deviations(s, P["eta_p"], P["tau"], P["initial polymer stress"],
                                               float(np.prod(P["extent"])))
        for column, (worst, initial) in deviations.items():
            report(f"{column} against its closed form: largest deviation {worst:.3e} of the initial "
                   f"{initial:.6g} <= {a.tolerance}", worst <= a.tolerance)
    elif a.check in ("moduli", "viscous-limit"):
        def moduli(r, Pr):
            sr = read_statistics(os.path.join(r, "statistics"))
            w, t = Pr["omega"], sr["Time"]
            keep = t >= t[-1] - 4 * math.pi / w
            basis = np.vstack([np.sin(w * t[keep]), np.cos(w * t[keep])]).T
            (a_s, b_s), *_ = np.linalg.lstsq(basis, sr["Mean shear stress"][keep], rcond=None)
            (a_r, b_r), *_ = np.linalg.lstsq(basis, sr["Mean shear rate"][keep], rcond=None)
            # rate = a_r sin + b_r cos (b_r ~ 0); stress = (G''/w) rate + G'/w * (phase-shifted rate)
            return -w * b_s / a_r, w * a_s / a_r
        w, eta, eta_p, tau = P["omega"], P["eta"], P["eta_p"], P["tau"]
        G1, G2 = moduli(run, P)
        if a.check == "moduli":
            T1 = eta_p * w * w * tau / (1 + (w * tau) ** 2)
            T2 = eta * w + eta_p * w / (1 + (w * tau) ** 2)
            for name, m, th in (("G'", G1, T1), ("G''", G2, T2)):
                report(f"w tau = {w * tau:g}: {name} = {m:.6g} against {th:.6g}: relative {abs(m / th - 1):.2e} <= "
                       f"{a.tolerance}", abs(m / th - 1) <= a.tolerance)
        else:
            Q = parameters(a.others[0])
            O1, O2 = moduli(a.others[0], Q)
            dev = math.hypot(G1, G2 - w * (eta + eta_p))
            dev_other = math.hypot(O1, O2 - w * (Q["eta"] + Q["eta_p"]))
            order = dev_other / dev / (Q["tau"] / tau)
            report(f"distance from the viscous modulus {dev_other:.4g} (tau {Q['tau']:g}) -> {dev:.4g} (tau {tau:g}): "
                   f"ratio / tau ratio = {order:.3f} in [{a.min}, {a.max}]", a.min <= order <= a.max)
    else:
        sys.exit(f"unknown check '{a.check}'")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
