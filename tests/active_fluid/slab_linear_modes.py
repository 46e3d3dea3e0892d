#!/usr/bin/env python3
"""Linear modes of the active slab (verification.md A1/A3 in a slab, no closed form for no-slip).

Base state p0 = e_x between plates at z = 0 and z = d, strong anchoring p = e_x at both,
periodic along x and y. A perturbation delta p = theta(z) cos(k x) e_z (out of the plates) with
the stream function psi(z) cos(k x) (v_x = d_z psi, v_z = -d_x psi) obeys, linearised from
physics.md §1 (Ericksen stress quadratic; D = d/dz, h = Ks D^2 theta - Kb k^2 theta):

  sigma theta = h/gamma - (1+nu)/2 D^2 psi + (1-nu)/2 k^2 psi                   (director)
  eta (D^2+k^2)^2 psi - (4 eta + gamma nu^2) k^2 D^2 psi
      = zeta_eff dmu (D^2+k^2) theta - (1+nu)/2 D^2 h - (nu-1)/2 k^2 h          (curl of force balance)

with theta = 0 and, on no-slip plates, psi = D psi = 0 (free-slip: psi = D^2 psi = 0, the
tangential traction of the sine modes). For a plane wave both reduce to sigma(k) of A1 (the
delta p_z branch lies in the plane of p0 and k, so it is the 2D splay-bend formula in the x-z
plane); with free-slip plates theta = sin(n pi z/d) is exact and sigma is A1 at
k = (k, 0, n pi/d). Between no-slip plates there is no closed form for k != 0: the eigenproblem
is solved here by Chebyshev collocation (psi eliminated, so no spurious eigenvalues). For z-only
modes (k = 0, A3) the odd mode theta = sin(2 pi z/d) is exact (A3 with q = 2 pi/h; its flow
carries a net flux), and the even mode (flux-free, the k -> 0 limit here) has the same threshold
but a smaller rate above it (even_mode_k0). The in-plane branch (branch = "in-plane",
delta p_y = phi(z) cos(k x), flow v_y; twist along z, bend along x) obeys
  sigma phi = h/gamma - (1-nu)/2 k^2 W,  eta (D^2 - k^2) W = zeta_eff dmu phi - (nu-1)/2 h,
with h = Kt D^2 phi - Kb k^2 phi, v_y = i k W e^{ikx}, W = 0 on no-slip plates.

Usage: slab_linear_modes.py  runs the self-checks against the closed forms (exit 1 on failure).
"""
import math

import numpy as np


def chebyshev(n):
    """Nodes s_j = cos(pi j/n) on [-1, 1] and the differentiation matrix (Trefethen)."""
    s = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.ones(n + 1)
    c[0] = c[-1] = 2
    c *= (-1) ** np.arange(n + 1)
    ds = s[:, None] - s[None, :]
    D = np.outer(c, 1 / c) / (ds + np.eye(n + 1))
    D -= np.diag(D.sum(axis=1))
    return s, D


def modes(P, k, d, walls="no-slip", branch="out-of-plane", n=48):
    """Eigenvalues (largest real part first) and the director perturbation on the nodes."""
    s, D1 = chebyshev(n)
    z = d * (1 + s) / 2
    D = 2 / d * D1
    D2 = D @ D
    I = np.eye(n + 1)
    eta, gamma, nu, Kb = P["eta"], P["gamma"], P["nu"], P["Kb"]
    zeta = P["zeta_eff_dmu"]
    k2 = k * k
    inner = slice(1, n)  # the director perturbation vanishes at the plates (strong anchoring)
    if branch == "out-of-plane":  # theta = delta p_z, stream function psi
        H = P["Ks"] * D2 - Kb * k2 * I  # theta -> h_z
        L = eta * (D2 + k2 * I) @ (D2 + k2 * I) - (4 * eta + gamma * nu ** 2) * k2 * D2
        R = zeta * (D2 + k2 * I) - (1 + nu) / 2 * D2 @ H - (nu - 1) / 2 * k2 * H
        # psi = 0 at both plates, and D psi = 0 (no slip) or D^2 psi = 0 (free slip).
        second = D if walls == "no-slip" else D2
        L[0], L[n] = I[0], I[n]
        L[1], L[n - 1] = second[0], second[n]
        R[[0, 1, n - 1, n]] = 0
        flow = -(1 + nu) / 2 * D2 + (1 - nu) / 2 * k2 * I
    else:  # in-plane: phi = delta p_y with v_y = i k W (twist along z, bend along x)
        H = P["Kt"] * D2 - Kb * k2 * I  # phi -> h_y
        L = eta * (D2 - k2 * I)
        R = zeta * I - (nu - 1) / 2 * H
        boundary = I if walls == "no-slip" else D  # W = 0, or D W = 0 (free slip)
        L[0], L[n] = boundary[0], boundary[n]
        R[[0, n]] = 0
        flow = -(1 - nu) / 2 * k2 * I
    field_of_director = np.linalg.solve(L, R[:, inner])
    A = (H / gamma)[inner, inner] + (flow @ field_of_director)[inner]
    values, vectors = np.linalg.eig(A)
    order = np.argsort(-values.real)
    director = np.zeros((n + 1, len(values)), dtype=complex)
    director[inner] = vectors[:, order]
    return values[order], z, director


def growth_rate(P, k, d, walls="no-slip", symmetric=None, branch="out-of-plane"):
    """Largest real growth rate; symmetric = True/False restricts to perturbations even/odd about z = d/2."""
    values, z, theta = modes(P, k, d, walls, branch)
    for value, t in zip(values, theta.T):
        if symmetric is None or (abs(t.sum()) > 1e-8 * np.abs(t).sum()) == symmetric:
            return value.real
    raise ValueError("no mode of that parity")


def threshold(P, k, d, walls="no-slip", symmetric=None, branch="out-of-plane"):
    """|zeta_eff dmu| where the largest rate crosses zero (activity of the sign of P's)."""
    sign = 1 if P["zeta_eff_dmu"] >= 0 else -1

    def rate(a):
        return growth_rate(dict(P, zeta_eff_dmu=sign * a), k, d, walls, symmetric, branch)

    lo, hi = 0.0, 1.0
    while rate(hi) < 0:
        lo, hi = hi, 2 * hi
        if hi > 1e8:
            return math.inf
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if rate(mid) < 0 else (lo, mid)
    return (lo + hi) / 2


def bulk_rate(P, kx, kz):
    """A1 sigma(k) for p0 = e_x, k = (kx, kz), the delta p_z branch."""
    k2 = kx * kx + kz * kz
    phi = math.atan2(kz, kx)
    c2, s2 = math.cos(2 * phi), math.sin(2 * phi)
    K = P["Ks"] * math.sin(phi) ** 2 + P["Kb"] * math.cos(phi) ** 2
    eta_eff = P["eta"] + P["gamma"] * P["nu"] ** 2 / 4 * s2 ** 2
    return (-K * k2 * (1 / P["gamma"] + (1 - P["nu"] * c2) ** 2 / (4 * eta_eff))
            + P["zeta_eff_dmu"] * c2 * (1 - P["nu"] * c2) / (2 * eta_eff))


def even_mode_k0(P, d):
    """No-slip plates, k -> 0, theta even about z = d/2: theta = 1 - cos(m (z - d/2))/cos(m d/2)
    with m^2 = -(B + sigma)/(Ks alpha) solves the director equation with the flux-free flow;
    the mean of the stress then fixes sigma = -T(m) [B + (1+nu)^2 Ks m^2/(4 eta)],
    T = tan(m d/2)/(m d/2), B = zeta_eff dmu (1+nu)/(2 eta), alpha = 1/gamma + (1+nu)^2/(4 eta).
    The largest sigma over the roots with m d/2 in (0, 3 pi/2) (threshold at m d/2 = pi)."""
    eta, gamma, nu, Ks = P["eta"], P["gamma"], P["nu"], P["Ks"]
    B = P["zeta_eff_dmu"] * (1 + nu) / (2 * eta)
    alpha = 1 / gamma + (1 + nu) ** 2 / (4 * eta)

    def sigma(half):  # half = m d/2
        return -B - Ks * alpha * (2 * half / d) ** 2

    def residual(half):
        return sigma(half) + math.tan(half) / half * (B + (1 + nu) ** 2 * Ks * (2 * half / d) ** 2 / (4 * eta))

    grid = np.linspace(1e-3, 1.5 * math.pi - 1e-3, 3001)
    roots = []
    for lo, hi in zip(grid, grid[1:]):
        if residual(lo) * residual(hi) < 0 and abs(math.cos(lo)) > 1e-2 and math.cos(lo) * math.cos(hi) > 0:
            for _ in range(100):
                mid = (lo + hi) / 2
                lo, hi = (mid, hi) if residual(mid) * residual(lo) > 0 else (lo, mid)
            roots.append(sigma(lo))
    return max(roots)


if __name__ == "__main__":
    # Self-checks against the closed forms; exit status 1 if one is off by more than 1e-6.
    P = dict(eta=1.3, gamma=0.7, nu=-0.5, Ks=0.1, Kb=0.05, Kt=0.3, zeta_eff_dmu=3.0)
    d = 1.2
    checks = []
    for k in (2.0, 2 * math.pi, 9.0):
        checks.append((f"free slip, k = {k:.4g}: A1 at (k, 0, pi/d)",
                       growth_rate(P, k, d, "free-slip"), bulk_rate(P, k, math.pi / d)))
    Q = dict(P, zeta_eff_dmu=-30.0)
    checks.append(("no slip, k -> 0, even mode: 1D relation (even_mode_k0)",
                   growth_rate(Q, 1e-5, d, symmetric=True), even_mode_k0(Q, d)))
    q, a = 2 * math.pi / d, 1 + Q["nu"]
    checks.append(("no slip, k -> 0: threshold against A3 with q = 2 pi/h",
                   threshold(Q, 1e-5, d), Q["Ks"] * q * q * (4 * Q["eta"] + Q["gamma"] * a * a) / (2 * Q["gamma"] * abs(a))))
    checks.append(("in-plane, k -> 0: pure twist -Kt (pi/d)^2/gamma",
                   growth_rate(Q, 1e-5, d, branch="in-plane"), -P["Kt"] * (math.pi / d) ** 2 / P["gamma"]))
    ok = True
    for name, value, exact in checks:
        error = abs(value / exact - 1)
        ok = ok and error <= 1e-6
        print(f"{name}: collocation {value:.10g}, closed form {exact:.10g}, relative difference {error:.2g}")
    print("PASS" if ok else "FAIL")
    raise SystemExit(0 if ok else 1)
